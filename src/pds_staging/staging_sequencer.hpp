// The staging sequencer: an explicit state machine that fires each stage on its trigger. Time is
// passed in; the sequencer never reads a clock. The batch simulator and the sequencer node both
// drive this class, so both fire the same stages at the same times.
#pragma once

#include <optional>
#include <vector>

#include "pds_staging/stage_schedule.hpp"

namespace pds::staging {

enum class SequencerState {
  kAwaitingDeployment,  // before the first stage has fired
  kInflating,           // the current stage's area is ramping
  kHolding,             // the current stage is fully inflated, the next has not fired
  kComplete,            // the last stage is fully inflated
};
const char* sequencerStateName(SequencerState s);

struct StageEvent {
  int stage_index;  // 0-based index into the (possibly combined) schedule
  double fired_s;   // sim time at which the stage starts inflating
};

// What a trigger may look at besides time.
struct FlightCondition {
  double dynamic_pressure_pa = 0.0;
};

class StagingSequencer {
 public:
  explicit StagingSequencer(StageSchedule planned);

  // Advances to t_s (non-decreasing) and returns the stages fired at or before t_s since the
  // last call. A time trigger fires at exactly its start_s; a condition trigger fires at t_s.
  std::vector<StageEvent> update(double t_s, const FlightCondition& condition = {});

  // Sim time of the next time-triggered stage, if the next stage is time-triggered: the dynamics
  // stops its integrator there so the area kink is met exactly.
  std::optional<double> nextTimedStart() const;
  // End of the current inflation ramp, if one is running (a second kink the integrator meets).
  std::optional<double> currentInflationEnd() const;

  SequencerState state() const { return state_; }
  int currentStage() const { return static_cast<int>(fired_.size()) - 1; }
  // The schedule as actually realised: fired stages carry their fire time as start_s.
  const StageSchedule& realised() const { return realised_; }
  const StageSchedule& planned() const { return planned_; }
  double areaAt(double t_s) const;  // S' of the realised schedule (stages not yet fired do not count)

 private:
  void refreshState(double t_s);
  StageSchedule planned_;
  StageSchedule realised_;  // stages: only the fired ones
  std::vector<StageEvent> fired_;
  SequencerState state_ = SequencerState::kAwaitingDeployment;
  double last_t_s_ = -1e300;
};

}  // namespace pds::staging
