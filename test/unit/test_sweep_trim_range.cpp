// A grid over the initial pitch of the default scenario: it crosses from the high to the low trim,
// and the acceptable range the summary reports holds when its edge values are simulated directly.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/simulator.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"
#include "pds_sweep/sweep_summary.hpp"

using namespace pds;
using namespace pds::sweep;

namespace {
constexpr double kDeg = M_PI / 180.0;
const std::string kSource = PDS_SOURCE_DIR;

std::vector<RunResult> runAll(const dynamics::Scenario& sc, const Study& st) {
  std::vector<long> todo;
  for (long i = 0; i < st.runCount(); ++i) todo.push_back(i);
  std::vector<RunResult> out(todo.size());
  runParallel(sc, st, todo, 2, {}, [&](const RunResult& r) { out[static_cast<std::size_t>(r.index)] = r; });
  return out;
}

// Straight from the dynamics, without the sweep's parameter paths.
dynamics::TrimOutcome directTrim(double pitch_deg, double duration_s) {
  dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  sc.initial.pitch_rad = pitch_deg * kDeg;
  sc.duration_s = duration_s;
  return dynamics::Simulator(sc).run().summary.trim;
}
}  // namespace

TEST(SweepTrimRange, PitchGridCrossesFromHighToLowAndTheReportedEdgesHold) {
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = loadStudy(kSource + "/test/sweep/pitch_grid.yaml", sc);
  const std::vector<RunResult> results = runAll(sc, st);
  const nlohmann::json summary = sweepSummary(st, sc, results);

  const nlohmann::json& counts = summary["counts"]["base"];
  EXPECT_GT(counts["low"].get<long>(), 0);
  EXPECT_GT(counts["high"].get<long>(), 0);
  EXPECT_EQ(counts["diverged"].get<long>() + counts["invalid"].get<long>(), 0);

  const nlohmann::json& axis = summary["axes"]["base"][0];
  ASSERT_EQ(axis["parameter"], "initial.pitch_deg");
  ASSERT_FALSE(axis["transitions"].empty());
  const nlohmann::json& range = axis["acceptable_range"];
  ASSERT_TRUE(range.is_object()) << summary.dump(1);
  ASSERT_TRUE(range["below"].is_object()) << "the low-trim range should end inside the grid";
  EXPECT_EQ(range["below"]["outcome"], "high");
  const double first_low = range["from"].get<double>();
  const double last_high = range["below"]["value"].get<double>();
  EXPECT_LT(last_high, first_low);
  EXPECT_EQ(first_low - last_high, 2.0) << "the edge lies between neighbouring grid values";

  // The reported edge, simulated directly: low at the range's first value, high just below it.
  const dynamics::TrimOutcome at_edge = directTrim(first_low, *st.duration_s);
  const dynamics::TrimOutcome beyond = directTrim(last_high, *st.duration_s);
  EXPECT_FALSE(at_edge.high_trim) << "alpha " << at_edge.settled_alpha_rad / kDeg;
  EXPECT_LT(at_edge.settled_alpha_rad, sc.trim_split_alpha_rad);
  EXPECT_TRUE(beyond.high_trim) << "alpha " << beyond.settled_alpha_rad / kDeg;
  // The scenario's own point (pitch 2.5 deg, between grid values 2 and 4): low like the run at 2,
  // with the boundary below it halfway across the reported edge.
  const nlohmann::json& own = summary["scenario_point"]["base"];
  ASSERT_TRUE(own.is_object()) << summary.dump(1);
  EXPECT_EQ(own["values"]["initial.pitch_deg"].get<double>(), sc.initial.pitch_rad / kDeg);
  EXPECT_TRUE(own["inside_grid"].get<bool>());
  const double nearest = own["nearest_point"]["initial.pitch_deg"].get<double>();
  EXPECT_LE(std::abs(nearest - sc.initial.pitch_rad / kDeg), 1.0);
  EXPECT_EQ(own["outcome"], directTrim(nearest, *st.duration_s).high_trim ? "high" : "low");
  if (first_low <= nearest && own["outcome"] == "low") {
    const nlohmann::json& below = own["boundaries"]["initial.pitch_deg"]["below"];
    ASSERT_TRUE(below.is_object()) << own.dump(1);
    EXPECT_EQ(below["outcome"], "high");
    EXPECT_EQ(below["boundary"].get<double>(), 0.5 * (first_low + last_high));
    EXPECT_DOUBLE_EQ(below["distance"].get<double>(), sc.initial.pitch_rad / kDeg - 0.5 * (first_low + last_high));
  } else {
    ADD_FAILURE() << "the default scenario was expected to settle low inside the low range: " << own.dump(1);
  }
  // And every grid value inside the range is low: the range is contiguous.
  for (const RunResult& r : results) {
    const double pitch = runSpec(st, r.index).values[0];
    if (pitch >= first_low && pitch <= range["to"].get<double>()) {
      EXPECT_FALSE(r.high_trim) << "pitch " << pitch;
    }
  }
}

TEST(SweepTrimRange, ARunGivesWhatTheSimulatorGivesForTheSameScenario) {
  const dynamics::Scenario sc = dynamics::loadScenario(kSource + "/config/v132.yaml");
  const Study st = parseStudy("format: pds-study/1\nduration_s: 40\ngrid: {initial.pitch_deg: {values: [-7]}}\n", "t.yaml", sc);
  const RunResult r = executeRun(sc, st, runSpec(st, 0));
  const dynamics::TrimOutcome direct = directTrim(-7.0, 40.0);
  ASSERT_EQ(r.status, RunStatus::kOk) << r.reason;
  EXPECT_EQ(r.settled_alpha_deg, direct.settled_alpha_rad * (180.0 / M_PI));
  EXPECT_EQ(r.high_trim, direct.high_trim);
}
