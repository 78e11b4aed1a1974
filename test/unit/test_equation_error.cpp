// The equation-error view: the model evaluated along a measured flight predicts what the study's
// reduction reports; two hidden deployment effects come back in two rounds without simulating the
// drops, and the model's own data shows no missing effect.
#include <gtest/gtest.h>

#include <cmath>

#include "equation_error_test_support.hpp"
#include "pds_analysis/comparison/equation_error.hpp"
#include "pds_dynamics/effect_registry.hpp"

#include <algorithm>

using namespace pds;

namespace {

struct ForceError {
  double rms_lift = 0.0, rms_drag = 0.0;  // over the weight
  std::size_t n = 0;
};

ForceError settledForceError(const analysis::EquationErrorFlight& f, const analysis::EquationErrorPrediction& p,
                             double after_t_rel_s) {
  ForceError e;
  for (std::size_t k = 0; k < f.used.size(); ++k) {
    if (f.t_rel_s[f.used[k]] < after_t_rel_s) continue;
    const double dl = (p.CL_flight[k] - p.CL[k]) * p.q_area_n[k] / f.weight_n;
    const double dd = (p.CD_flight[k] - p.CD[k]) * p.q_area_n[k] / f.weight_n;
    e.rms_lift += dl * dl;
    e.rms_drag += dd * dd;
    ++e.n;
  }
  e.rms_lift = std::sqrt(e.rms_lift / static_cast<double>(e.n));
  e.rms_drag = std::sqrt(e.rms_drag / static_cast<double>(e.n));
  return e;
}

}  // namespace

TEST(EquationError, TheModelAlongItsOwnCleanDropPredictsItsReducedForcesAtTrim) {
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  for (const char* variant : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"}) {
    SCOPED_TRACE(variant);
    const dynamics::Scenario s = test::configScenario(variant);
    const replay::DropRecord rec =
        analysis::recordFromSimulation(s, dynamics::Simulator(s).run());
    const analysis::DiagnosisFlight d = analysis::prepareDiagnosisFlight(s, rec, o);
    const analysis::EquationErrorFlight f = analysis::prepareEquationErrorFlight(rec, d.scenario, o);
    const analysis::EquationErrorPrediction p = analysis::predictEquationError(f, d.scenario.aero, {});
    const ForceError e = settledForceError(f, p, 30.0);
    ASSERT_GT(e.n, 100u);
    // Settled on its trim the drop is quasi-steady: the reduced forces are the table's within 2 %
    // of the weight (what is left: the canopy's own velocity in the swing, the lines' angle).
    EXPECT_LT(e.rms_lift, 0.02);
    EXPECT_LT(e.rms_drag, 0.02);
    // A table 10 % off in C_D shows there.
    aero::AeroTable off = d.scenario.aero;
    for (const aero::TableEntry& en : off.entries())
      if (en.coefficient == aero::Coefficient::kCD) off.setValue(en, 1.1 * off.value(en));
    const ForceError e_off = settledForceError(f, analysis::predictEquationError(f, off, {}), 30.0);
    EXPECT_GT(e_off.rms_drag, 2.0 * e.rms_drag);
  }
}

// The apparent-mass tensor in the view (its masses along and across the air velocity) is the
// simulator's: on a drop flown with k = 1 the view with the effect predicts the deployment's
// reduced forces better than without it.
TEST(EquationError, TheApparentMassTensorInTheViewIsTheSimulators) {
  const analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  dynamics::Scenario s = test::configScenario("p3d5_like.yaml");
  const std::vector<dynamics::EffectSpec> am = {test::effect("apparent_mass", {{"k", 1.0}})};
  s.effects = am;
  const replay::DropRecord rec = analysis::recordFromSimulation(s, dynamics::Simulator(s).run());
  s.effects.clear();
  const analysis::DiagnosisFlight d = analysis::prepareDiagnosisFlight(s, rec, o);
  const analysis::EquationErrorFlight f = analysis::prepareEquationErrorFlight(rec, d.scenario, o);
  const dynamics::EffectList with = dynamics::createEffects(am, "test");
  const ForceError without_it = settledForceError(f, analysis::predictEquationError(f, d.scenario.aero, {}), 0.0);
  const ForceError with_it = settledForceError(f, analysis::predictEquationError(f, d.scenario.aero, with), 0.0);
  ASSERT_GT(with_it.n, 100u);
  // Measured: lift 0.101 -> 0.083, drag 0.0548 -> 0.0524 of the weight; with the masses along and
  // across swapped, lift 0.100 and drag 0.0536 (what is left: the rotation terms the view omits).
  EXPECT_LT(with_it.rms_lift, 0.9 * without_it.rms_lift);
  EXPECT_LT(with_it.rms_drag, without_it.rms_drag);
}

TEST(EquationErrorDiagnosis, FindsTwoHiddenDeploymentEffectsInTwoRounds) {
  const std::vector<dynamics::EffectSpec> hidden = {test::effect("stage_lift_loss", {{"stage", 1}, {"factor", 0.6}}),
                                                    test::effect("stage_drag_spike", {{"stage", 2}, {"delta_CD", 0.25}, {"duration_s", 3.0}})};
  dynamics::Scenario base = test::configScenario("v132.yaml");
  const analysis::DiagnosisOptions opt = test::equationErrorOptions();
  const analysis::DiagnosisResult first = analysis::diagnose(test::hiddenEffectFlights(hidden, base, opt.compare), opt);
  ASSERT_EQ(first.verdict, analysis::Verdict::kEffectFound) << first.explanation;
  const analysis::CandidateVerdict& a = first.ranking.front();
  base.effects.push_back(analysis::fittedSpec(a));
  const analysis::DiagnosisResult second = analysis::diagnose(test::hiddenEffectFlights(hidden, base, opt.compare), opt);
  ASSERT_EQ(second.verdict, analysis::Verdict::kEffectFound) << second.explanation;
  const analysis::CandidateVerdict& b = second.ranking.front();
  std::vector<std::string> found = {a.candidate.label, b.candidate.label};
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::string>{"stage_drag_spike(stage=2)", "stage_lift_loss(stage=1)"}));
  for (const analysis::CandidateVerdict* v : {&a, &b}) EXPECT_TRUE(v->significant) << v->candidate.label;
  const analysis::CandidateVerdict& lift = a.candidate.effect == "stage_lift_loss" ? a : b;
  const analysis::CandidateVerdict& drag = a.candidate.effect == "stage_drag_spike" ? a : b;
  test::expectRecoveredInTheView(lift, "factor", 0.6, 1.0);
  test::expectRecoveredInTheView(drag, "delta_CD", 0.25, 0.0);
  EXPECT_NEAR(test::estimateOf(drag, "duration_s"), 3.0, 0.3);
  // Adding both removes most of the error the view sees.
  EXPECT_LT(b.cost_after, 0.5 * first.cost_before);
}

TEST(EquationErrorDiagnosis, FindsNoMissingEffectInTheModelsOwnData) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  const analysis::DiagnosisOptions opt = test::equationErrorOptions();
  const analysis::DiagnosisResult r = analysis::diagnose(test::hiddenEffectFlights({}, base, opt.compare), opt);
  EXPECT_EQ(r.verdict, analysis::Verdict::kNoMissingEffect) << r.explanation;
  for (const analysis::CandidateVerdict& v : r.ranking) EXPECT_FALSE(v.significant) << v.candidate.label;
}
