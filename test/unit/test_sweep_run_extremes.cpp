// A sweep run's extremes, against the model's samples: the line load is tension (where the rigid
// lines push, before the canopy pulls and only the vehicle's drag brakes the fall, the compression
// is slack time and minimum tension, never load), and the lowest alpha after deployment start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pds_dynamics/line_tension.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"

using namespace pds;
using namespace pds::sweep;

namespace {
const std::string kSource = PDS_SOURCE_DIR;
}

TEST(SweepRunExtremes, CompressionIsSlackTimeNotLoad) {
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/stage1_delay.yaml", sc);
  ASSERT_EQ(st.runCount(), 2);
  const RunResult at_release = executeRun(sc, st, runSpec(st, 0));
  const RunResult delayed = executeRun(sc, st, runSpec(st, 1));
  ASSERT_EQ(at_release.status, RunStatus::kOk) << at_release.reason;
  ASSERT_EQ(delayed.status, RunStatus::kOk) << delayed.reason;
  // A second more of braking by the vehicle alone: a second more of compression.
  EXPECT_LT(delayed.min_line_tension_n, 0.0);
  EXPECT_GT(delayed.line_slack_s, at_release.line_slack_s + 0.9);
  // The peak is the largest tension of the drop, sample for sample as the model gives it.
  const dynamics::Scenario delayed_sc = scenarioForRun(sc, st, runSpec(st, 1));
  ASSERT_EQ(delayed_sc.schedule.stages[0].start_s, 1.0);
  double peak = 0.0, least = 0.0;
  for (const dynamics::ModelSnapshot& s : dynamics::Simulator(delayed_sc).run().samples) {
    peak = std::max(peak, dynamics::lineTension_n(s));
    least = std::min(least, dynamics::lineTension_n(s));
  }
  EXPECT_DOUBLE_EQ(delayed.peak_line_load_n, peak);
  EXPECT_DOUBLE_EQ(delayed.min_line_tension_n, least);
}

TEST(SweepRunExtremes, LowestAlphaIsTheModelsLowestAfterDeploymentStart) {
  // The study's P3D3 path: the lowest alpha of a run that settles high shows its swing below the
  // low trim; samples before deployment start (none here) would not count.
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/p3d3_study.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/own_pitch.yaml", sc);
  const RunResult r = executeRun(sc, st, runSpec(st, 0));
  ASSERT_EQ(r.status, RunStatus::kOk) << r.reason;
  const dynamics::Scenario same = scenarioForRun(sc, st, runSpec(st, 0));
  double lowest = INFINITY, at_s = NAN;
  for (const dynamics::ModelSnapshot& s : dynamics::Simulator(same).run().samples)
    if (s.t_s >= sc.release_time_s && s.alpha_rad < lowest) {
      lowest = s.alpha_rad;
      at_s = s.t_s - sc.release_time_s;
    }
  EXPECT_DOUBLE_EQ(r.min_alpha_deg, lowest * 180.0 / M_PI);
  EXPECT_DOUBLE_EQ(r.min_alpha_t_s, at_s);
  EXPECT_LT(r.min_alpha_deg, 9.0);  // down past the low trim in stage 1
}
