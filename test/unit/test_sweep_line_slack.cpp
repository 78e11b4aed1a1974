// The sweep's line load is tension: where the model's rigid lines push (before the canopy pulls,
// only the vehicle's drag brakes the fall), the compression is reported as slack time and minimum
// tension and never counted as load.
#include <gtest/gtest.h>

#include <algorithm>

#include "pds_dynamics/line_tension.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"

using namespace pds;
using namespace pds::sweep;

namespace {
const std::string kSource = PDS_SOURCE_DIR;
}

TEST(SweepLineSlack, CompressionIsSlackTimeNotLoad) {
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
  dynamics::Scenario delayed_sc = sc;
  delayed_sc.duration_s = 20.0;
  delayed_sc.schedule.stages[0].start_s = 1.0;
  double peak = 0.0, least = 0.0;
  for (const dynamics::ModelSnapshot& s : dynamics::Simulator(delayed_sc).run().samples) {
    peak = std::max(peak, dynamics::lineTension_n(s));
    least = std::min(least, dynamics::lineTension_n(s));
  }
  EXPECT_DOUBLE_EQ(delayed.peak_line_load_n, peak);
  EXPECT_DOUBLE_EQ(delayed.min_line_tension_n, least);
}
