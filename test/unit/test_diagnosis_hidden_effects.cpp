// Every built-in effect, hidden in two flights (noise on, parameters not the defaults), is found
// by the diagnosis of the base model: it ranks first, is significant, its parameter comes back,
// and adding it cuts the weighted error by at least half.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/diagnosis_rounds.hpp"

using namespace pds;

namespace {
struct HiddenCase {
  std::string name;
  dynamics::EffectSpec hidden;
  std::string checked_parameter;
  std::vector<std::string> variants = test::kBothTrims;
};

std::ostream& operator<<(std::ostream& o, const HiddenCase& c) { return o << c.name; }

class HiddenEffect : public ::testing::TestWithParam<HiddenCase> {};

// The parameter must come back within 3 reported standard errors (they include the start state's
// noise, which a floor of 2 % stood in for before).
constexpr double kSigmas = 3.0;
}  // namespace

TEST_P(HiddenEffect, RanksFirstIsSignificantAndHalvesTheError) {
  const HiddenCase& c = GetParam();
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  analysis::DiagnosisOptions opt;
  const auto flights = test::hiddenEffectFlights({c.hidden}, base, opt.compare, c.variants);
  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  ASSERT_FALSE(r.ranking.empty());
  const analysis::CandidateVerdict& lead = r.ranking.front();
  EXPECT_EQ(r.verdict, analysis::Verdict::kEffectFound) << r.explanation;
  EXPECT_EQ(lead.candidate.effect, c.hidden.id) << "leader " << lead.candidate.label;
  EXPECT_TRUE(lead.significant);
  EXPECT_LE(lead.cost_after, 0.5 * lead.cost_before);
  for (const auto& [name, value] : lead.candidate.settings)  // the stage, where the effect has one
    if (name == "stage" && c.hidden.given(name)) {
      EXPECT_EQ(value, *c.hidden.given(name));
    }
  const double truth = c.hidden.given(c.checked_parameter).value_or(NAN);
  const double est = test::estimateOf(lead, c.checked_parameter);
  EXPECT_NEAR(est, truth, kSigmas * test::stdErrorOf(lead, c.checked_parameter)) << c.checked_parameter;
  std::printf("%s: %s = %.5g +- %.3g (truth %.5g, %.2f sigma)\n", c.name.c_str(), c.checked_parameter.c_str(), est,
              test::stdErrorOf(lead, c.checked_parameter), truth, std::abs(est - truth) / test::stdErrorOf(lead, c.checked_parameter));
}

INSTANTIATE_TEST_SUITE_P(
    BuiltIns, HiddenEffect,
    ::testing::Values(
        HiddenCase{"stage_lift_loss", test::effect("stage_lift_loss", {{"stage", 1}, {"factor", 0.8}}), "factor"},
        HiddenCase{"stage_drag_spike", test::effect("stage_drag_spike", {{"stage", 2}, {"delta_CD", 0.15}, {"duration_s", 3.0}}),
                   "delta_CD"},
        HiddenCase{"apparent_mass", test::effect("apparent_mass", {{"k", 1.3}}), "k"},
        HiddenCase{"inflation_lag", test::effect("inflation_lag", {{"tau_s", 0.6}}), "tau_s"},
        // The P3D3-like drop starts near 70 deg of vehicle alpha, where the bias hardly acts, and a
        // flight that does not see an effect cannot confirm it held out: two P3D5-like drops.
        HiddenCase{"wind_estimate_error",
                   test::effect("wind_estimate_error", {{"bias_n_mps", 4.0}, {"bias_e_mps", -2.5}}), "bias_n_mps",
                   {"p3d5_like.yaml", "p3d5_like.yaml"}},
        HiddenCase{"pitch_damping", test::effect("pitch_damping", {{"delta_Cm_q", -4.0}}), "delta_Cm_q"}),
    [](const ::testing::TestParamInfo<HiddenCase>& i) { return i.param.name; });

TEST(Diagnosis, NoHiddenEffectGivesNoMissingEffect) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  analysis::DiagnosisOptions opt;
  const auto flights = test::hiddenEffectFlights({}, base, opt.compare);
  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  EXPECT_EQ(r.verdict, analysis::Verdict::kNoMissingEffect) << r.explanation;
  EXPECT_GT(r.noise_cost, 0.0);
  EXPECT_LE(r.cost_before, opt.noise_factor * r.noise_cost);
}

TEST(Diagnosis, TwoHiddenEffectsAreFoundInRoundsAndTheErrorFallsOnEveryFlight) {
  const std::vector<dynamics::EffectSpec> hidden = {
      test::effect("inflation_lag", {{"tau_s", 0.7}}), test::effect("pitch_damping", {{"delta_Cm_q", -3.0}})};
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  const analysis::DiagnosisOptions opt;
  const analysis::DiagnosisRounds r = analysis::diagnoseInRounds(base, test::hiddenEffectFlights(hidden, base, opt.compare), opt, 4);
  std::vector<std::string> found;
  for (const analysis::CandidateVerdict& v : r.found) found.push_back(v.candidate.effect);
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::string>{"inflation_lag", "pitch_damping"}));
  // A third round finds nothing more, and stops there.
  EXPECT_EQ(r.rounds.size(), 3u);
  EXPECT_EQ(r.stop, analysis::RoundsStop::kNothingSignificant);
  EXPECT_NE(r.last().verdict, analysis::Verdict::kEffectFound);
  // Each round starts where the previous leader left each flight: the error falls on every flight.
  for (std::size_t i = 0; i < r.finalFlights().size(); ++i) {
    for (std::size_t k = 1; k < r.rounds.size(); ++k)
      EXPECT_LT(r.rounds[k].flights[i].cost_before, r.rounds[k - 1].flights[i].cost_before) << "flight " << i << ", round " << k + 1;
    EXPECT_DOUBLE_EQ(r.finalFlights()[i].cost_before, r.rounds.back().flights[i].cost_before);
    // With both effects found each simulated drop settles where its flight does.
    EXPECT_TRUE(r.finalFlights()[i].inOwnTrim()) << "flight " << i;
  }
  // A leader may bring a drop into its flight's trim (the base model can miss it), never out of it.
  for (const analysis::BasinChange& c : r.basin_changes)
    EXPECT_TRUE(c.intoFlightTrim()) << "round " << c.round << ", flight " << c.flight << ": " << c.leader;
}

TEST(Diagnosis, RoundsStopAtTheLimitWithTheFinalCostAfterTheLastLeader) {
  const std::vector<dynamics::EffectSpec> hidden = {test::effect("inflation_lag", {{"tau_s", 0.7}})};
  analysis::DiagnosisOptions opt;
  opt.only_effects = {"inflation_lag", "pitch_damping"};
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  const analysis::DiagnosisRounds r = analysis::diagnoseInRounds(base, test::hiddenEffectFlights(hidden, base, opt.compare), opt, 1);
  ASSERT_EQ(r.rounds.size(), 1u);
  ASSERT_EQ(r.found.size(), 1u);
  EXPECT_EQ(r.found[0].candidate.effect, "inflation_lag");
  EXPECT_EQ(r.stop, analysis::RoundsStop::kRoundLimit);
  for (std::size_t i = 0; i < r.finalFlights().size(); ++i)
    EXPECT_LT(r.finalFlights()[i].cost_before, 0.5 * r.rounds[0].flights[i].cost_before) << "flight " << i;
  const dynamics::Scenario with = r.withFound(base);
  ASSERT_EQ(with.effects.size(), 1u);
  EXPECT_EQ(with.effects[0].id, "inflation_lag");
}
