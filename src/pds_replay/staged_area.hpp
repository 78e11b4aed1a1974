// The study's S' from a record's measured stages, computed locally so that replay does not wait on
// the staging library: before stages[0] the initial area; during stage i's inflation a linear ramp
// from the previous stage's area (the initial area for stage 0) to stages[i].area_m2 over
// stages[i].inflate_s; then hold. (Spec drop-record.md, "stages".)
#pragma once

#include <vector>

#include "pds_staging/stage_schedule.hpp"

namespace pds::replay {

// Index (0-based) of the latest stage with start_s <= t_s, or -1 before the first stage.
int stageIndexAt(const std::vector<staging::Stage>& stages, double t_s);

// S'(t_s) in m^2. Stages must be in order of start_s (readDropRecordMeta guarantees it).
double stagedArea_m2(const std::vector<staging::Stage>& stages, double initial_area_m2, double t_s);

}  // namespace pds::replay
