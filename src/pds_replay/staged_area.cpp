#include "pds_replay/staged_area.hpp"

#include <algorithm>

namespace pds::replay {

int stageIndexAt(const std::vector<staging::Stage>& stages, double t_s) {
  int index = -1;
  for (std::size_t i = 0; i < stages.size() && stages[i].start_s <= t_s; ++i) index = static_cast<int>(i);
  return index;
}

double stagedArea_m2(const std::vector<staging::Stage>& stages, double initial_area_m2, double t_s) {
  const int index = stageIndexAt(stages, t_s);
  if (index < 0) return initial_area_m2;
  const auto& stage = stages[static_cast<std::size_t>(index)];
  const double from_m2 = index == 0 ? initial_area_m2 : stages[static_cast<std::size_t>(index) - 1].area_m2;
  if (stage.inflate_s <= 0.0) return stage.area_m2;
  const double fraction = std::clamp((t_s - stage.start_s) / stage.inflate_s, 0.0, 1.0);
  return from_m2 + fraction * (stage.area_m2 - from_m2);
}

}  // namespace pds::replay
