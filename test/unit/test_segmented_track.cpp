// The segmented view (segmented_track.hpp): its windows score every sample once, a window as long
// as the flight is the free flight, and the restarts' hidden relative pitch is recovered from the
// record of a drop whose states are known.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/segmented_track.hpp"
#include "pds_common/angles.hpp"

namespace pds {
namespace {

TEST(SegmentWindows, EverySampleIsScoredByOneWindowThatHasRunHalfAWindow) {
  const analysis::SegmentWindows w{8.0, {}};
  const double duration_s = 61.3;
  const std::vector<double> starts = analysis::segmentStarts(w, duration_s);
  ASSERT_GE(starts.size(), 2u);
  EXPECT_EQ(starts.front(), 0.0);
  for (double t = 0.0; t <= duration_s; t += 0.02) {
    const std::size_t k = analysis::segmentOf(w, t, starts.size());
    ASSERT_LT(k, starts.size());
    EXPECT_LE(starts[k], t + 1e-9) << "t " << t;
    EXPECT_LT(t - starts[k], w.window_s + 1e-9) << "t " << t << ": past its window's run";
    if (k > 0) {
      EXPECT_GE(t - starts[k], w.step_s() - 1e-9) << "t " << t << ": scored inside its window's first half";
    }
  }
}

TEST(SegmentedTrack, OneWindowAsLongAsTheFlightIsTheFreeFlight) {
  const dynamics::Scenario base = test::configScenario("p3d5_like.yaml");
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  const analysis::FlightTarget target = analysis::prepareFlight(test::syntheticFlight(base, {}, 7), o);
  const dynamics::Scenario s = analysis::scenarioForRecord(base, target.record, target.reduction);
  const analysis::ModelTrack free = analysis::simulateTrack(s, {}, target, o);
  const analysis::ModelTrack seg = analysis::segmentedTrack(s, {}, target, o, {4.0 * s.duration_s, {}});
  std::size_t compared = 0;
  for (std::size_t c = 0; c < analysis::kChannelCount; ++c)
    for (std::size_t i = 0; i < target.t_rel_s.size(); ++i) {
      ASSERT_EQ(std::isfinite(free.values[c][i]), std::isfinite(seg.values[c][i])) << "channel " << c << " sample " << i;
      if (!std::isfinite(free.values[c][i])) continue;
      EXPECT_NEAR(seg.values[c][i], free.values[c][i], 1e-9 * (1.0 + std::abs(free.values[c][i])));
      ++compared;
    }
  EXPECT_GT(compared, target.t_rel_s.size());
}

// The model's own noiseless drop: at each restart the vehicle's true pitch off the line axis is in
// the simulation's state; the estimate from the record alone must find it once the fast first
// stages are over (while a stage inflates in a few seconds the relative pitch rate, which the
// restart does not estimate, aliases into it: 7 deg off at 4 s).
TEST(SegmentedTrack, RecoversTheHiddenRelativePitchAtEachRestart) {
  dynamics::Scenario truth = test::configScenario("p3d5_like.yaml");
  truth.duration_s = 40.0;
  truth.joint.pitch_stiffness_nm_per_rad /= 10.0;  // risers soft enough that the vehicle swings off the lines
  const dynamics::SimulationResult run = dynamics::Simulator(truth).run();
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  const analysis::FlightTarget target = analysis::prepareFlight(analysis::recordFromSimulation(truth, run), o);
  const dynamics::Scenario s = analysis::scenarioForRecord(truth, target.record, target.reduction);
  const double window_s = 8.0;
  const std::vector<double> est = analysis::estimateRestartRelPitch(s, target, o, window_s, 2);
  const std::vector<double> starts = analysis::segmentStarts({window_s, {}}, s.duration_s);
  ASSERT_EQ(est.size(), starts.size());
  double max_true = 0.0;
  const double settled_from_s = 10.0;  // past stage 2's inflation in p3d5_like
  for (std::size_t k = 1; k < starts.size(); ++k) {
    if (starts[k] < settled_from_s) continue;
    const double t_abs = truth.release_time_s + starts[k];
    const dynamics::ModelSnapshot* at = nullptr;
    for (const dynamics::ModelSnapshot& snap : run.samples)
      if (std::abs(snap.t_s - t_abs) < 1e-6) at = &snap;
    ASSERT_NE(at, nullptr) << "no sample at the restart " << t_abs;
    max_true = std::max(max_true, std::abs(at->rel_pitch_rad));
    // Half a degree: a fifth of the largest swing the vehicle makes about the lines.
    EXPECT_NEAR(est[k] * kRadToDeg, at->rel_pitch_rad * kRadToDeg, 0.5) << "restart at " << starts[k] << " s";
  }
  EXPECT_GT(max_true * kRadToDeg, 0.5) << "the drop never swings: the test would not see a wrong estimate";
}

}  // namespace
}  // namespace pds
