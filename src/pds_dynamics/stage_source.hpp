// Where the dynamics learns which stages have fired. The batch simulator asks a local
// StagingSequencer; the dynamics node asks the sequencer node through topics. Both answer the
// same questions at the same sim times, so both runs are the same.
#pragma once

#include <optional>
#include <vector>

#include "pds_staging/staging_sequencer.hpp"

namespace pds::dynamics {

class StageSource {
 public:
  virtual ~StageSource() = default;
  // Advances the sequencer to t_s; returns the stages fired at or before t_s since the last call.
  virtual std::vector<staging::StageEvent> update(double t_s, const staging::FlightCondition& condition) = 0;
  // The next time-triggered stage start, so the integrator can stop exactly there.
  virtual std::optional<double> nextTimedStart() const = 0;
  // Stages fired so far, with their fire times.
  virtual const staging::StageSchedule& realised() const = 0;
};

class LocalStageSource : public StageSource {
 public:
  explicit LocalStageSource(staging::StageSchedule planned) : sequencer_(std::move(planned)) {}
  std::vector<staging::StageEvent> update(double t_s, const staging::FlightCondition& c) override {
    return sequencer_.update(t_s, c);
  }
  std::optional<double> nextTimedStart() const override { return sequencer_.nextTimedStart(); }
  const staging::StageSchedule& realised() const override { return sequencer_.realised(); }

 private:
  staging::StagingSequencer sequencer_;
};

}  // namespace pds::dynamics
