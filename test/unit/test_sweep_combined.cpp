// Stages 1 and 2 combined (17 cells open in stage 1 instead of 11, the study's example) against
// separate stages: the larger first opening loads the lines more, and in the default scenario it
// is the drop's highest load.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/simulator.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"
#include "pds_sweep/sweep_summary.hpp"

using namespace pds;
using namespace pds::sweep;

namespace {
const std::string kSource = PDS_SOURCE_DIR;
}

TEST(SweepCombined, CombiningStagesOneAndTwoRaisesTheStageOneLineLoadAtEveryPoint) {
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/combined.yaml", sc);
  ASSERT_EQ(st.variantCount(), 2);
  std::vector<RunResult> results;
  for (long i = 0; i < st.runCount(); ++i) results.push_back(executeRun(sc, st, runSpec(st, i)));
  for (std::size_t i = 0; i + 1 < results.size(); i += 2) {
    const RunResult& separate = results[i];
    const RunResult& combined = results[i + 1];
    SCOPED_TRACE("initial pitch " + std::to_string(runSpec(st, separate.index).values[0]) + " deg");
    ASSERT_EQ(separate.status, RunStatus::kOk) << separate.reason;
    ASSERT_EQ(combined.status, RunStatus::kOk) << combined.reason;
    EXPECT_GT(combined.peak_line_load_stage1_n, 1.1 * separate.peak_line_load_stage1_n);
    EXPECT_GE(combined.peak_line_load_n, combined.peak_line_load_stage1_n);
  }
  const nlohmann::json cmp = sweepSummary(st, sc, results)["combined_comparison"];
  const nlohmann::json& stage1 = cmp["peaks"]["peak_line_load_stage1_n"];
  EXPECT_EQ(stage1["points_combined_higher"], stage1["points"]);
  EXPECT_GT(stage1["ratio_combined_over_base"]["min"].get<double>(), 1.1);
}

TEST(SweepCombined, CombiningStagesOneAndTwoRaisesThePeakLineLoadOfTheDefaultDrop) {
  dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/combined.yaml", sc);
  long point = -1;  // the grid point at the scenario's own initial pitch
  for (long i = 0; i < st.runCount(); i += 2)
    if (std::abs(runSpec(st, i).values[0] * M_PI / 180.0 - sc.initial.pitch_rad) < 1e-9) point = i;
  ASSERT_GE(point, 0) << "test/sweep/combined.yaml lost the default initial pitch";
  const RunResult separate = executeRun(sc, st, runSpec(st, point));
  const RunResult combined = executeRun(sc, st, runSpec(st, point + 1));
  ASSERT_EQ(combined.status, RunStatus::kOk) << combined.reason;
  // Separate, the highest load comes with the stage-2 opening; combined, with the one opening,
  // earlier and at a higher dynamic pressure.
  EXPECT_EQ(separate.peak_line_load_stage, 2);
  EXPECT_GT(combined.peak_line_load_n, 1.05 * separate.peak_line_load_n);
  EXPECT_LT(combined.peak_line_load_t_s, separate.peak_line_load_t_s);
  // Summing the two inflation times instead spreads the opening as slowly as stage 2's own ramp.
  sc.schedule.combined_inflation = staging::CombinedInflation::kSumOfTimes;
  const RunResult slow = executeRun(sc, st, runSpec(st, point + 1));
  ASSERT_EQ(slow.status, RunStatus::kOk) << slow.reason;
  EXPECT_LT(slow.peak_line_load_n, combined.peak_line_load_n);
}

TEST(SweepCombined, TheCombinedVariantFliesFourStagesTheBaseFive) {
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/combined.yaml", sc);
  const dynamics::Scenario base = scenarioForRun(sc, st, runSpec(st, 0));
  const dynamics::Scenario combined = scenarioForRun(sc, st, runSpec(st, 1));
  EXPECT_EQ(dynamics::Simulator(base).run().summary.stage_events.size(), 5u);
  const auto events = dynamics::Simulator(combined).run().summary.stage_events;
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(combined.schedule.stages[0].area_m2, sc.schedule.stages[1].area_m2);  // 17 cells' area at once
}
