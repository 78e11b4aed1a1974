// Segmented output error (multiple shooting; Bock 1981; Jategaonkar, Flight Vehicle System
// Identification, 2nd ed., ch. 5): the model is restarted from the record's measured state every
// half window and run one window; each flight sample is scored against the window that has run at
// least half a window before it (samples of the first half window against the run from deployment start).
// A model that would settle in the other trim over a whole free flight is then judged on how it
// moves over a few seconds from where the flight really is, so one basin flip cannot swamp the
// evidence of the whole drop.
#pragma once

#include <Eigen/Core>

#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

// An error added to the state every run starts from (each restart's, and the first run's from
// deployment start): what the record's noise at a start does to the state a run takes from it.
struct StartStateOffset {
  double pitch_rad = 0.0;                                 // vehicle pitch
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();  // vehicle velocity
  void applyTo(dynamics::InitialConditions& ic) const {
    ic.pitch_rad += pitch_rad;
    ic.vel_ned_mps += vel_ned_mps;
  }
};

struct SegmentWindows {
  double window_s = 8.0;  // each restart runs this long (plus the reduction's smoothing window)
  // The hidden state at each restart (index: segmentStarts): the vehicle's pitch off the line axis,
  // which the record does not measure (empty: 0, the lines straight).
  std::vector<double> restart_rel_pitch_rad;
  double step_s() const { return 0.5 * window_s; }
};

// Throws std::invalid_argument unless window_s is finite and at least 2 output periods of `scenario`.
void validateSegmentWindows(const SegmentWindows& w, const dynamics::Scenario& scenario);

// The restart times (s since deployment start; 0 first) for a flight of `duration_s`.
std::vector<double> segmentStarts(const SegmentWindows& w, double duration_s);
// The window (index into segmentStarts) that scores a sample at `t_rel_s` s since deployment start.
std::size_t segmentOf(const SegmentWindows& w, double t_rel_s, std::size_t window_count);

// The scenario restarted at `t_rel_s` s after deployment start from the record's state there: the vehicle's
// measured position, velocity, attitude and rates, the relative yaw the reduction estimates (vehicle
// yaw - track heading, 0 where unknown) and the given relative pitch. Stages whose start is past
// keep their recorded starts (time triggers fire at their planned time). At t_rel_s <= 0: the
// scenario's own start. `offset` is added to the start state either way.
dynamics::Scenario restartedScenario(const dynamics::Scenario& scenario, const FlightTarget& target, double t_rel_s,
                                     double run_s, double rel_pitch_rad = 0.0, const StartStateOffset& offset = {});

// The hidden relative pitch at each restart, estimated for `scenario` (with its effects) by least
// squares of each window's run against the flight over the run; bounded to +-kMaxRestartRelPitch.
// The diagnosis estimates it once per model under judgement and holds it for every candidate.
inline constexpr double kMaxRestartRelPitch_rad = 0.5;
std::vector<double> estimateRestartRelPitch(const dynamics::Scenario& scenario, const FlightTarget& target,
                                            const CompareOptions& o, double window_s, int threads);

// How long each window's run is: the window plus the reduction's smoothing window, so the
// reduction of the run's record is not one-sided where it is scored.
double segmentRunSpan_s(const SegmentWindows& w, const CompareOptions& o);
// Whether any of `effects` may act in the run `run` (a restartedScenario): Effect::mayActWithin
// over the run's time.
bool mayActInRun(const dynamics::EffectList& effects, const dynamics::Scenario& run);

// Windows taken from a track already run instead of being run.
struct SegmentReuse {
  const ModelTrack* base = nullptr;
  // With `changed` non-empty, base is the segmented track of the same target, options, windows and
  // offset for the scenario without those effects: a window in whose run none of them may act
  // (Effect::mayActWithin) takes base's values, which its run would give to the bit. A stage's
  // effect is then simulated only in the windows that hold its stage.
  dynamics::EffectList changed;
  // Windows marked 0 (index: segmentStarts) take base's values although they are not their run: for
  // a caller that reads none of them (base keeps which samples each channel's cost counts).
  const std::vector<char>* needed = nullptr;
};

// The stitched model track: every sample from the window that scores it. Throws
// dynamics::SimulationError when a window's run diverges.
// Every run starts from the record's state plus `offset`.
ModelTrack segmentedTrack(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                          const FlightTarget& target, const CompareOptions& o, const SegmentWindows& w,
                          std::string label = "model (segmented)", const StartStateOffset& offset = {},
                          const SegmentReuse* reuse = nullptr);

}  // namespace pds::analysis
