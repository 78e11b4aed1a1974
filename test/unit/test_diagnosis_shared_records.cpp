// The two shared records (test/data/shared_records, copied from ../shared/data: an independent model: its README names the two effects,
// C_L x 0.55 in stage 1 and C_D + 0.20 for the first 4 s of stage 2) diagnosed in the
// equation-error view with the table refitted: the two effects come back in two rounds, each
// significant, with its parameters near the README's values, and the error falls with each.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "equation_error_test_support.hpp"

using namespace pds;
namespace fs = std::filesystem;

namespace {
constexpr double kTrueLiftFactor = 0.55, kTrueDeltaCD = 0.20, kTrueDuration_s = 4.0;
// A window edge is resolved to the reduction's smoothing, not to the sample interval.
constexpr double kDurationTolerance_s = 0.3;

std::vector<analysis::DiagnosisFlight> sharedFlights(const dynamics::Scenario& base, const analysis::CompareOptions& o) {
  std::vector<analysis::DiagnosisFlight> out;
  for (const char* name : {"p3d5_like", "p3d3_like"})
    out.push_back(analysis::prepareDiagnosisFlight(base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / name), o));
  return out;
}


}  // namespace

TEST(DiagnosisSharedRecords, GiveTheirTwoEffectsInTwoRoundsInTheEquationErrorView) {
  dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  const analysis::DiagnosisOptions opt = test::equationErrorOptions();

  const analysis::DiagnosisResult first = analysis::diagnose(sharedFlights(base, opt.compare), opt);
  ASSERT_EQ(first.verdict, "effect_found") << first.explanation;
  const analysis::CandidateVerdict& a = first.ranking.front();
  const std::vector<std::string> named = {"stage_lift_loss(stage=1)", "stage_drag_spike(stage=2)"};
  ASSERT_NE(std::find(named.begin(), named.end(), a.candidate.label), named.end()) << a.candidate.label;
  EXPECT_TRUE(a.significant);

  base.effects.push_back(analysis::fittedSpec(a));
  const analysis::DiagnosisResult second = analysis::diagnose(sharedFlights(base, opt.compare), opt);
  ASSERT_EQ(second.verdict, "effect_found") << second.explanation;
  const analysis::CandidateVerdict& b = second.ranking.front();
  EXPECT_NE(b.candidate.label, a.candidate.label);
  ASSERT_NE(std::find(named.begin(), named.end(), b.candidate.label), named.end()) << b.candidate.label;
  EXPECT_TRUE(b.significant);

  const analysis::CandidateVerdict& lift = a.candidate.effect == "stage_lift_loss" ? a : b;
  const analysis::CandidateVerdict& drag = a.candidate.effect == "stage_drag_spike" ? a : b;
  test::expectRecoveredInTheView(lift, "factor", kTrueLiftFactor, 1.0);
  test::expectRecoveredInTheView(drag, "delta_CD", kTrueDeltaCD, 0.0);
  EXPECT_NEAR(test::estimateOf(drag, "duration_s"), kTrueDuration_s, kDurationTolerance_s);
  // The error falls with each: the second round starts where the first one's leader left it.
  EXPECT_LT(a.cost_after, 0.9 * first.cost_before);
  EXPECT_LT(second.cost_before, first.cost_before);
  EXPECT_LT(b.cost_after, 0.9 * second.cost_before);
}
