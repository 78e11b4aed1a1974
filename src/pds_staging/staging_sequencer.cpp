#include "pds_staging/staging_sequencer.hpp"

#include <stdexcept>

namespace pds::staging {

const char* sequencerStateName(SequencerState s) {
  switch (s) {
    case SequencerState::kAwaitingDeployment: return "awaiting_deployment";
    case SequencerState::kInflating: return "inflating";
    case SequencerState::kHolding: return "holding";
    case SequencerState::kComplete: return "complete";
  }
  return "?";
}

StagingSequencer::StagingSequencer(StageSchedule planned) : planned_(std::move(planned)) {
  realised_.initial_area_m2 = planned_.initial_area_m2;
}

std::optional<double> StagingSequencer::nextTimedStart() const {
  const std::size_t next = fired_.size();
  if (next >= planned_.stages.size()) return std::nullopt;
  if (!planned_.triggers.empty() && planned_.triggers[next].kind != TriggerKind::kTime) return std::nullopt;
  return planned_.stages[next].start_s;
}

std::optional<double> StagingSequencer::currentInflationEnd() const {
  if (state_ != SequencerState::kInflating) return std::nullopt;
  const Stage& s = realised_.stages.back();
  return s.start_s + s.inflate_s;
}

std::vector<StageEvent> StagingSequencer::update(double t_s, const FlightCondition& condition) {
  if (t_s < last_t_s_) throw std::logic_error("StagingSequencer::update: time went backwards");
  last_t_s_ = t_s;
  std::vector<StageEvent> events;
  while (fired_.size() < planned_.stages.size()) {
    const std::size_t next = fired_.size();
    const Stage& s = planned_.stages[next];
    const TriggerKind kind = planned_.triggers.empty() ? TriggerKind::kTime : planned_.triggers[next].kind;
    // A stage may not start before the previous one has finished inflating.
    const double earliest_s =
        realised_.stages.empty() ? s.start_s
                                 : std::max(s.start_s, realised_.stages.back().start_s + realised_.stages.back().inflate_s);
    double fire_s = 0.0;
    if (kind == TriggerKind::kTime) {
      if (t_s < earliest_s) break;
      fire_s = earliest_s;
    } else {
      if (t_s < earliest_s || condition.dynamic_pressure_pa > planned_.triggers[next].q_threshold_pa) break;
      fire_s = t_s;
    }
    Stage fired = s;
    fired.start_s = fire_s;
    realised_.stages.push_back(fired);
    fired_.push_back({static_cast<int>(next), fire_s});
    events.push_back(fired_.back());
  }
  refreshState(t_s);
  return events;
}

void StagingSequencer::refreshState(double t_s) {
  if (fired_.empty()) {
    state_ = SequencerState::kAwaitingDeployment;
    return;
  }
  const Stage& cur = realised_.stages.back();
  if (t_s < cur.start_s + cur.inflate_s)
    state_ = SequencerState::kInflating;
  else
    state_ = fired_.size() == planned_.stages.size() ? SequencerState::kComplete : SequencerState::kHolding;
}

double StagingSequencer::areaAt(double t_s) const { return staging::areaAt(realised_, t_s); }

}  // namespace pds::staging
