// pds_diagnose --refit-aero on flights whose table is not the prior (real flights never match it):
// the table refitted alone is the base, each candidate is fitted jointly with the table, and the
// hidden effect still ranks first with its parameter recovered, the refitted entries move toward
// the truth, and the leader reports which entries it is confounded with.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "table_test_support.hpp"

using namespace pds;

namespace {
using pds::test::entryNamed;
constexpr double kTrueTau_s = 0.8;
const std::vector<std::pair<std::string, double>> kTableChanges = {{"CL@10deg", 1.08}, {"CD@10deg", 1.08}};

}  // namespace

TEST(DiagnosisRefitAero, FindsTheHiddenEffectWithTheTableRefittedJointly) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  aero::AeroTable truth = base.aero;
  for (const auto& [name, factor] : kTableChanges) truth.setValue(entryNamed(truth, name), factor * truth.value(entryNamed(truth, name)));
  analysis::DiagnosisOptions opt;
  std::vector<analysis::DiagnosisFlight> flights;
  std::uint64_t seed = 300;
  for (const char* v : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"}) {
    dynamics::Scenario s = test::configScenario(v);
    s.aero = truth;
    flights.push_back(analysis::prepareDiagnosisFlight(
        base, test::syntheticFlight(s, {{"inflation_lag", {{"tau_s", kTrueTau_s}}}}, seed++), opt.compare));
  }
  opt.refit_aero = true;
  for (const auto& c : kTableChanges) opt.refit_coefficients.push_back(c.first);
  opt.only_effects = {"inflation_lag", "pitch_damping"};
  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);

  ASSERT_TRUE(r.aero_refit.done);
  EXPECT_EQ(r.aero_refit.coefficients.size(), kTableChanges.size());
  EXPECT_LT(r.aero_refit.cost_refitted, r.aero_refit.cost_prior_table);
  EXPECT_NEAR(r.cost_before, r.aero_refit.cost_refitted, 1e-6 * r.cost_before);  // the base is the refitted table
  ASSERT_EQ(r.verdict, analysis::Verdict::kEffectFound) << r.explanation;
  const analysis::CandidateVerdict& lead = r.ranking.front();
  EXPECT_EQ(lead.candidate.effect, "inflation_lag");
  EXPECT_TRUE(lead.significant);
  EXPECT_TRUE(lead.aero_refitted);
  ASSERT_EQ(lead.params.size(), 1u);
  const analysis::ParameterEstimate& tau = lead.params[0];
  EXPECT_NEAR(tau.value, kTrueTau_s, std::max(3.0 * tau.std_error, 0.05)) << "std error " << tau.std_error;
  EXPECT_GE(lead.cost_reduction_pct, 50.0);
  // The leader's joint table: the changed entries closer to the truth than the prior.
  for (const auto& [name, factor] : kTableChanges) {
    const aero::TableEntry e = entryNamed(truth, name);
    EXPECT_LT(std::abs(lead.table.value(e) - truth.value(e)), std::abs(base.aero.value(e) - truth.value(e))) << name;
  }
  // Confounding from the joint fit's correlation: the refitted entries, each with |corr| in [0, 1].
  ASSERT_EQ(lead.confounded.size(), kTableChanges.size());
  for (const auto& [entry, corr] : lead.confounded) {
    EXPECT_TRUE(entry == "CL@10deg" || entry == "CD@10deg") << entry;
    EXPECT_GE(corr, 0.0);
    EXPECT_LE(corr, 1.0);
  }
}
