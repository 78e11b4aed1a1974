// The two sample records in test/data/shared_records (an independent model; its README names the two effects,
// C_L x 0.55 in stage 1 and C_D + 0.20 for the first 4 s of stage 2) diagnosed in the
// equation-error view with the table refitted: the two effects come back in two rounds, each
// significant, with its parameters near the README's values, and the error falls with each. That
// is with the study's literal alpha (--parafoil-pitch vehicle_pitch): with the default true-pitch
// correction the lift loss does not show in this view on these records (doc/tools.md, "Reduction").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "equation_error_test_support.hpp"
#include "pds_analysis/identification/diagnosis_rounds.hpp"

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
  analysis::DiagnosisOptions opt = test::equationErrorOptions();
  opt.compare.parafoil_pitch = replay::ParafoilPitchSource::kVehiclePitch;

  const analysis::DiagnosisResult first = analysis::diagnose(sharedFlights(base, opt.compare), opt);
  ASSERT_EQ(first.verdict, analysis::Verdict::kEffectFound) << first.explanation;
  const analysis::CandidateVerdict& a = first.ranking.front();
  const std::vector<std::string> named = {"stage_lift_loss(stage=1)", "stage_drag_spike(stage=2)"};
  ASSERT_NE(std::find(named.begin(), named.end(), a.candidate.label), named.end()) << a.candidate.label;
  EXPECT_TRUE(a.significant);

  base.effects.push_back(analysis::fittedSpec(a));
  const analysis::DiagnosisResult second = analysis::diagnose(sharedFlights(base, opt.compare), opt);
  ASSERT_EQ(second.verdict, analysis::Verdict::kEffectFound) << second.explanation;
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

// The trajectory view's trouble with this pair (README): the lift loss that mends p3d3 sends p3d5's
// simulated drop to the high trim, while the flight settles low. A round that adds it reports that
// as a change of basin, whatever the cost does.
TEST(DiagnosisSharedRecords, AnEffectThatFlipsAFlightsTrimIsReportedAsABasinChange) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  const analysis::DiagnosisFlight as_given =
      analysis::prepareDiagnosisFlight(base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like"), o);
  EXPECT_FALSE(as_given.flight_trim.high_trim) << as_given.flight_trim.settled_alpha_rad;
  EXPECT_FALSE(as_given.model_trim.high_trim) << as_given.model_trim.settled_alpha_rad;

  dynamics::Scenario with = base;
  with.effects.push_back({"stage_lift_loss", {{"stage", 1}, {"factor", kTrueLiftFactor}}});
  const analysis::DiagnosisFlight lifted = analysis::rebaseDiagnosisFlight(as_given, with, o);
  const std::vector<analysis::BasinChange> changes = analysis::basinChanges({as_given}, {lifted}, 1, "stage_lift_loss(stage=1)");
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].before.high_trim);
  EXPECT_TRUE(changes[0].after.high_trim);
  EXPECT_FALSE(changes[0].flight_trim.high_trim);
  EXPECT_FALSE(changes[0].intoFlightTrim());
  EXPECT_GT(lifted.cost_before, as_given.cost_before);
  // The flight's own trim does not depend on the model; the same model again moves nothing.
  EXPECT_DOUBLE_EQ(lifted.flight_trim.settled_alpha_rad, as_given.flight_trim.settled_alpha_rad);
  EXPECT_TRUE(analysis::basinChanges({as_given}, {analysis::rebaseDiagnosisFlight(as_given, base, o)}, 1, "none").empty());
}

// What a diagnosis ends with: every flight whose simulated drop, with everything found, settles
// outside the flight's trim, whether a found effect moved it there or the model as given already
// flew it there.
TEST(DiagnosisSharedRecords, FlightsLeftOutsideTheirTrimAreListed) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  const analysis::DiagnosisFlight as_given =
      analysis::prepareDiagnosisFlight(base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like"), o);
  dynamics::Scenario with = base;
  with.effects.push_back({"stage_lift_loss", {{"stage", 1}, {"factor", kTrueLiftFactor}}});
  const analysis::DiagnosisFlight lifted = analysis::rebaseDiagnosisFlight(as_given, with, o);
  ASSERT_TRUE(as_given.inOwnTrim());
  ASSERT_FALSE(lifted.inOwnTrim());

  analysis::DiagnosisRounds found_flips_it;
  found_flips_it.rounds = {{{}, {as_given}}, {{}, {lifted}}};
  EXPECT_EQ(found_flips_it.outsideOwnTrim(), std::vector<std::size_t>{0});

  analysis::DiagnosisRounds nothing_found;
  nothing_found.rounds = {{{}, {as_given}}};
  EXPECT_TRUE(nothing_found.outsideOwnTrim().empty());

  analysis::DiagnosisRounds already_outside;  // a model that flies the drop high from the start
  already_outside.rounds = {{{}, {lifted}}};
  EXPECT_EQ(already_outside.outsideOwnTrim(), std::vector<std::size_t>{0});
}
