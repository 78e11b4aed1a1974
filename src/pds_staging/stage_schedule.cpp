#include "pds_staging/stage_schedule.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pds_common/input_error.hpp"

namespace pds::staging {

namespace {
[[noreturn]] void fail(const std::string& source, const std::string& prefix, std::size_t i, const std::string& field,
                       const std::string& what) {
  throw InputError(source, "key " + prefix + "stages[" + std::to_string(i) + "]." + field, what);
}
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void validateSchedule(const StageSchedule& schedule, const std::string& source, const std::string& key_prefix) {
  const std::string& pre = key_prefix;
  if (schedule.stages.empty()) throw InputError(source, "key " + pre + "stages", "expected at least one stage");
  if (!std::isfinite(schedule.initial_area_m2) || schedule.initial_area_m2 < 0.0)
    throw InputError(source, "key " + pre + "initial_area_m2",
                     "expected a finite area >= 0, got " + num(schedule.initial_area_m2));
  if (!schedule.triggers.empty() && schedule.triggers.size() != schedule.stages.size())
    throw InputError(source, "key " + pre + "stages", "expected one trigger per stage");
  double prev_area = schedule.initial_area_m2;
  for (std::size_t i = 0; i < schedule.stages.size(); ++i) {
    const Stage& s = schedule.stages[i];
    if (!std::isfinite(s.start_s)) fail(source, pre, i, "start_s", "expected a finite time");
    if (!std::isfinite(s.inflate_s) || s.inflate_s < 0.0)
      fail(source, pre, i, "inflate_s", "expected a duration >= 0, got " + num(s.inflate_s));
    if (!std::isfinite(s.area_m2) || !(s.area_m2 > prev_area))
      fail(source, pre, i, "area_m2",
           "expected an area larger than the previous stage's " + num(prev_area) + " m^2, got " + num(s.area_m2));
    if (i > 0) {
      const Stage& p = schedule.stages[i - 1];
      if (!(s.start_s > p.start_s))
        fail(source, pre, i, "start_s",
             "stage starts must strictly increase, got " + num(s.start_s) + " after " + num(p.start_s));
      if (s.start_s < p.start_s + p.inflate_s)
        fail(source, pre, i, "start_s",
             "expected a start at or after the previous stage finished inflating (" + num(p.start_s + p.inflate_s) +
                 " s), got " + num(s.start_s));
    }
    prev_area = s.area_m2;
  }
}

StageSchedule combineStages(const StageSchedule& schedule, std::size_t first) {
  if (first + 1 >= schedule.stages.size())
    throw std::invalid_argument("cannot combine stage " + std::to_string(first + 1) + " with the next: it is the last");
  StageSchedule out = schedule;
  Stage& a = out.stages[first];
  const Stage& b = schedule.stages[first + 1];
  const double prev_area_m2 = first == 0 ? schedule.initial_area_m2 : schedule.stages[first - 1].area_m2;
  if (schedule.combined_inflation == CombinedInflation::kSumOfTimes)
    a.inflate_s = a.inflate_s + b.inflate_s;
  else
    a.inflate_s *= (std::sqrt(b.area_m2) - std::sqrt(prev_area_m2)) / (std::sqrt(a.area_m2) - std::sqrt(prev_area_m2));
  a.area_m2 = b.area_m2;
  out.stages.erase(out.stages.begin() + static_cast<std::ptrdiff_t>(first) + 1);
  if (!out.triggers.empty()) out.triggers.erase(out.triggers.begin() + static_cast<std::ptrdiff_t>(first) + 1);
  return out;
}

AreaNow areaNow(const StageSchedule& s, double t_s) {
  const int k = stageIndexAt(s, t_s);
  if (k < 0) return {s.initial_area_m2, 0.0, -1, 0.0};
  const Stage& st = s.stages[static_cast<std::size_t>(k)];
  const double prev = k == 0 ? s.initial_area_m2 : s.stages[static_cast<std::size_t>(k) - 1].area_m2;
  const bool ramping = st.inflate_s > 0.0 && t_s < st.start_s + st.inflate_s;
  return {areaAt(s, t_s), ramping ? (st.area_m2 - prev) / st.inflate_s : 0.0, k, st.start_s};
}

bool allTimeTriggered(const StageSchedule& schedule) {
  for (const Trigger& t : schedule.triggers)
    if (t.kind != TriggerKind::kTime) return false;
  return true;
}

StageSpan stageSpan(const StageSchedule& schedule, std::size_t index) {
  const double start = schedule.stages.at(index).start_s;
  const double end = index + 1 < schedule.stages.size() ? schedule.stages[index + 1].start_s : INFINITY;
  return {start, end};
}

int stageIndexAt(const StageSchedule& schedule, double t_s) {
  int k = -1;
  for (std::size_t i = 0; i < schedule.stages.size(); ++i)
    if (t_s >= schedule.stages[i].start_s) k = static_cast<int>(i);
  return k;
}

double areaAt(const StageSchedule& schedule, double t_s) {
  const int k = stageIndexAt(schedule, t_s);
  if (k < 0) return schedule.initial_area_m2;
  const Stage& s = schedule.stages[static_cast<std::size_t>(k)];
  const double prev = k == 0 ? schedule.initial_area_m2 : schedule.stages[static_cast<std::size_t>(k) - 1].area_m2;
  if (s.inflate_s <= 0.0 || t_s >= s.start_s + s.inflate_s) return s.area_m2;
  return prev + (s.area_m2 - prev) * (t_s - s.start_s) / s.inflate_s;  // the study's linear S' ramp
}

}  // namespace pds::staging
