// The segmented view (segmented_track.hpp): its windows score every sample once, a window as long
// as the flight is the free flight, the restarts' hidden relative pitch is recovered from the
// record of a drop whose states are known, and the windows a stage's effect cannot act in, taken
// from the track without it, are that track's to the bit.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/segmented_track.hpp"
#include "pds_common/angles.hpp"
#include "pds_dynamics/effect_registry.hpp"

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

TEST(StageEffects, SayWhenTheyCannotAct) {
  staging::StageSchedule sch;
  sch.stages = {{10.0, 50.0, 2.0}, {20.0, 100.0, 2.0}, {30.0, 200.0, 2.0}};
  const auto lift = dynamics::createEffects({{"stage_lift_loss", {{"stage", 2.0}, {"factor", 0.8}}}}, "test").front();
  EXPECT_FALSE(lift->mayActWithin(sch, 0.0, 19.9));
  EXPECT_TRUE(lift->mayActWithin(sch, 15.0, 20.0));
  EXPECT_TRUE(lift->mayActWithin(sch, 29.0, 40.0));
  EXPECT_FALSE(lift->mayActWithin(sch, 30.1, 40.0));
  const auto spike =
      dynamics::createEffects({{"stage_drag_spike", {{"stage", 3.0}, {"delta_CD", 0.2}, {"duration_s", 4.0}}}}, "test").front();
  EXPECT_TRUE(spike->mayActWithin(sch, 33.0, 40.0));   // its switch time, 34 s
  EXPECT_FALSE(spike->mayActWithin(sch, 34.1, 60.0));  // the last stage runs on; the spike does not
  EXPECT_FALSE(spike->mayActWithin(sch, 0.0, 29.9));
  sch.triggers = {{}, {}, {staging::TriggerKind::kDynamicPressureBelow, 500.0}};
  EXPECT_TRUE(spike->mayActWithin(sch, 0.0, 29.9)) << "a stage started by dynamic pressure may start anywhere";
}

TEST(SegmentedTrack, WindowsAStageEffectCannotActInAreTheTrackWithoutItToTheBit) {
  const dynamics::Scenario base = test::configScenario("p3d5_like.yaml");
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  const analysis::FlightTarget target = analysis::prepareFlight(test::syntheticFlight(base, {}, 11), o);
  const dynamics::Scenario s = analysis::scenarioForRecord(base, target.record, target.reduction);
  const analysis::SegmentWindows w{8.0, {}};
  const analysis::ModelTrack without = analysis::segmentedTrack(s, {}, target, o, w);
  for (const dynamics::EffectSpec& e :
       {dynamics::EffectSpec{"stage_lift_loss", {{"stage", 3.0}, {"factor", 0.8}}},
        dynamics::EffectSpec{"stage_drag_spike", {{"stage", 2.0}, {"delta_CD", 0.3}, {"duration_s", 2.0}}}}) {
    dynamics::Scenario with = s;
    with.effects.push_back(e);
    const analysis::ModelTrack full = analysis::segmentedTrack(with, {}, target, o, w);
    analysis::SegmentReuse reuse;
    reuse.base = &without;
    reuse.changed = dynamics::createEffects({e}, "test");
    const analysis::ModelTrack reused = analysis::segmentedTrack(with, {}, target, o, w, "reused", {}, &reuse);
    std::size_t changed = 0, unchanged = 0;
    for (std::size_t c = 0; c < analysis::kChannelCount; ++c)
      for (std::size_t i = 0; i < target.t_rel_s.size(); ++i) {
        const double a = full.values[c][i], b = reused.values[c][i];
        ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << e.id << " channel " << c << " sample " << i;
        if (std::isnan(a)) continue;
        (a == without.values[c][i] ? unchanged : changed)++;
      }
    EXPECT_GT(changed, 0u) << e.id << " changes nothing: the test would not see a wrong reuse";
    EXPECT_GT(unchanged, changed) << e.id << ": most windows hold no stage of it";
  }
}

}  // namespace
}  // namespace pds
