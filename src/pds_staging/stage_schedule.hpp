// The staged opening of the canopy: the study's S', an area that grows linearly during each
// stage's inflation from the previous stage's area to this stage's, then holds.
#pragma once

#include <string>
#include <vector>

namespace pds::staging {

struct Stage {
  double start_s = 0.0;    // absolute time (s since vehicle release) the stage begins to inflate
  double area_m2 = 0.0;    // area reached at the end of this stage's inflation
  double inflate_s = 0.0;  // duration of the linear area ramp
};

// How a stage is started. Time triggers fire at start_s; a dynamic-pressure trigger fires at the
// first evaluation at or after start_s where q_pa <= threshold (the canopy has slowed enough).
enum class TriggerKind { kTime, kDynamicPressureBelow };

struct Trigger {
  TriggerKind kind = TriggerKind::kTime;
  double q_threshold_pa = 0.0;
};

// How long a merged stage (staging.combine) inflates.
enum class CombinedInflation {
  // The canopy fills over a fixed distance per unit of diameter grown (Knacke 1992, Parachute
  // Recovery Systems Design Manual, ch. 5: filling time t_f = n D_0 / v): the first stage's time
  // scaled by the diameters grown, (sqrt(A_2) - sqrt(A_0)) / (sqrt(A_1) - sqrt(A_0)).
  kFillDistance,
  kSumOfTimes,  // the two stages' inflation times added
};

struct StageSchedule {
  double initial_area_m2 = 0.0;  // area before stage 1 begins (canopy extracted, not inflated)
  CombinedInflation combined_inflation = CombinedInflation::kFillDistance;
  std::vector<Stage> stages;
  std::vector<Trigger> triggers;  // one per stage (empty means all time triggers)
};

// Throws pds::InputError naming `source` and the key <key_prefix>stages[i].<field> when the
// schedule is not usable: no stage, negative or non-finite values, starts not increasing, areas not
// increasing, or a stage starting before the previous one finished inflating. A scenario passes
// key_prefix "staging." so the key is the one written in its file.
void validateSchedule(const StageSchedule& schedule, const std::string& source, const std::string& key_prefix = "");

// Merges stage `first` (0-based) with the stage after it: one stage that starts when `first`
// starts, reaches the later stage's area, and inflates as schedule.combined_inflation says.
// Throws std::invalid_argument when there is no stage after `first`.
StageSchedule combineStages(const StageSchedule& schedule, std::size_t first);

// S'(t) for a schedule whose stages all started at their start_s.
double areaAt(const StageSchedule& schedule, double t_s);
// The schedule at t_s: S', dS'/dt (the ramp's slope while a stage inflates, else 0), the stage in
// progress (0-based, -1 before stage 1) and when it started.
struct AreaNow {
  double area_m2, rate_m2ps;
  int stage;
  double stage_start_s;
};
AreaNow areaNow(const StageSchedule& schedule, double t_s);

// Every stage starts at its start_s (time triggers only): the realised schedule is the planned one.
bool allTimeTriggered(const StageSchedule& schedule);
// When stage `index` (0-based) is in progress under such a schedule: [start, next start), the
// last stage to +infinity.
struct StageSpan {
  double start_s, end_s;
};
StageSpan stageSpan(const StageSchedule& schedule, std::size_t index);

// Index of the stage whose start is the latest one <= t_s, or -1 before stage 1.
int stageIndexAt(const StageSchedule& schedule, double t_s);

}  // namespace pds::staging
