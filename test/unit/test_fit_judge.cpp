// pds_fit --judge (fit_judge.hpp): a bounds file's effects judged by the diagnosis' judge. On two
// drops with an inflation lag hidden in them, the lag is significant held out and a stage-4 drag
// spike (absent) is not; pds_fit's effect and the diagnosis' candidate convert into each other; a
// bounds file without effects has nothing to judge.
#include <gtest/gtest.h>

#include <stdexcept>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/fit_judge.hpp"
#include "pds_analysis/identification/fit_problem.hpp"

namespace pds {
namespace {

analysis::FitBounds boundsWith(const aero::AeroTable& prior, const std::vector<analysis::FittedEffect>& effects) {
  analysis::FitBounds b = analysis::relativeFitBounds(prior, 0.3, 0.05);
  analysis::restrictFitBounds(b, prior, {"CL@10deg", "CD@10deg", "CL@50deg", "CD@50deg"});
  b.effects = effects;
  return b;
}

TEST(FitJudge, TheHiddenEffectHoldsOutAndTheAbsentOneDoesNot) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  const std::vector<dynamics::EffectSpec> hidden{test::effect("inflation_lag", {{"tau_s", 0.8}})};
  analysis::AeroFitOptions fit;
  fit.lm.threads = 2;
  std::vector<analysis::FitFlight> flights;
  std::uint64_t seed = 900;
  for (const char* drop : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"})
    flights.push_back(analysis::prepareFitFlight(base, test::syntheticFlight(test::configScenario(drop), hidden, seed++),
                                                 fit.compare));
  const analysis::FitBounds b =
      boundsWith(base.aero, {{"inflation_lag", {}, {{"tau_s", 0.05, 3.0, 1.0}}},
                             {"stage_drag_spike", {{"stage", 4.0}}, {{"delta_CD", 0.0, 1.0, 0.2}}}});
  const analysis::DiagnosisResult r = analysis::judgeFittedEffects(base, flights, b, fit);
  ASSERT_EQ(r.ranking.size(), 2u);
  EXPECT_EQ(r.ranking[0].candidate.label, "inflation_lag");
  EXPECT_TRUE(r.ranking[0].significant) << r.explanation;
  EXPECT_GT(r.ranking[0].held_out_reduction_pct, 50.0);
  EXPECT_TRUE(r.ranking[0].aero_refitted) << "judged with the table refitted";
  EXPECT_EQ(r.ranking[1].candidate.label, "stage_drag_spike(stage=4)");
  EXPECT_FALSE(r.ranking[1].significant);
  EXPECT_TRUE(r.aero_refit.done);
  EXPECT_EQ(r.aero_refit.coefficients.size(), 4u) << "the bounds' entries, not the diagnosis' default ones";
}

TEST(FitJudge, EffectAndCandidateConvertIntoEachOther) {
  const analysis::FittedEffect e{"stage_drag_spike", {{"stage", 2.0}}, {{"delta_CD", 0.0, 0.5, 0.1}, {"duration_s", 0.5, 6.0, 2.0}}};
  const analysis::EffectCandidate c = analysis::candidateOf(e);
  EXPECT_EQ(c.label, "stage_drag_spike(stage=2)");
  ASSERT_EQ(c.fitted.size(), 2u);
  EXPECT_EQ(c.fitted[0].lower, 0.0);
  EXPECT_EQ(c.fitted[0].upper, 0.5);
  EXPECT_EQ(c.fitted[0].start, 0.1);
  EXPECT_TRUE(c.fitted[0].tests_presence);
  EXPECT_FALSE(c.fitted[1].tests_presence) << "a duration says nothing about presence";
  const analysis::FittedEffect back = analysis::fittedEffectOf(c);
  EXPECT_EQ(back.id, e.id);
  EXPECT_EQ(back.fixed, e.fixed);
  ASSERT_EQ(back.fitted.size(), e.fitted.size());
  for (std::size_t i = 0; i < e.fitted.size(); ++i) {
    EXPECT_EQ(back.fitted[i].name, e.fitted[i].name);
    EXPECT_EQ(back.fitted[i].lower, e.fitted[i].lower);
    EXPECT_EQ(back.fitted[i].upper, e.fitted[i].upper);
    EXPECT_EQ(back.fitted[i].start, e.fitted[i].start);
  }
}

TEST(FitJudge, NothingToJudgeIsRefused) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  EXPECT_THROW(analysis::judgeFittedEffects(base, {}, boundsWith(base.aero, {}), {}), std::invalid_argument);
}

}  // namespace
}  // namespace pds
