// Held-out fits see only their training flights. Two P3D5-like drops carry a stage-5 drag spike; one
// record ends before stage 5 opens, so only the other flight sees the candidate. In sample the
// candidate takes most of the cost, held out it must take nothing: fitted on the short flight it has
// no value (that flight cannot see it), fitted on the long one it cannot act on the short one. A fit
// that started from the joint fit (which has seen both) would keep the long flight's value and
// report its in-sample gain as held out. The candidate names the short flight as one it cannot act
// on, and the explanation says so.
//
// With the table refitted (--refit-aero), an effect the flights do not carry gains nothing. Both
// drops fly a table whose trim entries lie 15 % off the prior, beyond the refit's bounds (5 %), so
// the refitted table leaves a mismatch, and the candidate is an early drag spike, which cannot mimic
// a trim entry. Its joint fit must keep the table within the bounds the base had (before, bounds
// around the refitted table let every candidate carry the table further and "gain"), and its
// held-out score must use nothing fitted to the held-out drop (before, the candidate's joint table,
// fitted to both drops, scored it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "diagnosis_test_support.hpp"
#include "table_test_support.hpp"

using namespace pds;

namespace {
// The P3D5-like drop's stage 5 opens 20.8 s after release (config/p3d5_like.yaml).
constexpr double kBeforeStage5_s = 18.0;
// The entries refitted: those around the P3D5-like drop's trim, few enough for a unit test; the
// truth's factor on them and the refit's relative bounds.
const std::vector<std::string> kTrimEntries = {"CL@10deg", "CD@10deg"};
constexpr double kTableFactor = 1.15;
constexpr double kRefitRelative = 0.05;
// An absent effect's gain: a few percent are what one more parameter takes from noise and mismatch.
constexpr double kAbsentGain_pct = 5.0;
}  // namespace

TEST(HeldOutFits, AnEffectOnlyOneFlightSeesGainsNothingHeldOut) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  const std::vector<dynamics::EffectSpec> hidden{
      test::effect("stage_drag_spike", {{"stage", 5}, {"delta_CD", 0.3}, {"duration_s", 3.0}})};
  analysis::DiagnosisOptions opt;
  dynamics::Scenario short_drop = test::configScenario("p3d5_like.yaml");
  short_drop.duration_s = kBeforeStage5_s;
  std::vector<analysis::DiagnosisFlight> flights;
  flights.push_back(analysis::prepareDiagnosisFlight(base, test::syntheticFlight(test::configScenario("p3d5_like.yaml"), hidden, 300), opt.compare));
  flights.push_back(analysis::prepareDiagnosisFlight(base, test::syntheticFlight(short_drop, hidden, 301), opt.compare));
  opt.candidates = test::onlyCandidate("stage_drag_spike", "stage_drag_spike(stage=5)");
  ASSERT_EQ(opt.candidates.size(), 1u);

  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  ASSERT_EQ(r.ranking.size(), 1u);
  const analysis::CandidateVerdict& v = r.ranking.front();
  ASSERT_FALSE(v.failed) << v.failure;
  EXPECT_GT(v.cost_reduction_pct, 50.0) << "in sample, the spike the long flight carries";
  EXPECT_LT(std::abs(v.held_out_reduction_pct), 1.0) << "held out, neither flight can confirm the other";
  EXPECT_FALSE(v.significant);
  EXPECT_EQ(v.blind_flights, std::vector<std::size_t>{1}) << "the short flight cannot see it";
  ASSERT_EQ(r.flight_names.size(), 2u);
  EXPECT_EQ(r.verdict, analysis::Verdict::kUnexplained);
  EXPECT_NE(r.explanation.find("cannot act on " + r.flight_names[1]), std::string::npos) << r.explanation;
  std::printf("in sample %.1f %%, held out %.3g %%, delta_CD %.3g\n", v.cost_reduction_pct, v.held_out_reduction_pct,
              test::estimateOf(v, "delta_CD"));
}

TEST(HeldOutFits, WithTheTableRefittedAnAbsentEffectGainsNothing) {
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  aero::AeroTable truth = base.aero;
  for (const std::string& name : kTrimEntries) truth.setValue(test::entryNamed(truth, name), kTableFactor * truth.value(test::entryNamed(truth, name)));
  analysis::DiagnosisOptions opt;
  opt.refit_aero = true;
  opt.refit_coefficients = kTrimEntries;
  opt.refit_relative = kRefitRelative;
  opt.refit_absolute_min = 0.0;
  std::vector<analysis::DiagnosisFlight> flights;
  std::uint64_t seed = 310;
  for (const std::string& v : test::kBothTrims) {
    dynamics::Scenario s = test::configScenario(v);
    s.aero = truth;
    flights.push_back(analysis::prepareDiagnosisFlight(base, test::syntheticFlight(s, {}, seed++), opt.compare));
  }
  opt.candidates = test::onlyCandidate("stage_drag_spike", "stage_drag_spike(stage=1)");
  ASSERT_EQ(opt.candidates.size(), 1u);

  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  ASSERT_TRUE(r.aero_refit.done);
  EXPECT_GT(r.cost_before, 2.0 * r.noise_cost) << "the table the refit cannot reach leaves a mismatch to explain";
  ASSERT_EQ(r.ranking.size(), 1u);
  const analysis::CandidateVerdict& v = r.ranking.front();
  ASSERT_FALSE(v.failed) << v.failure;
  ASSERT_TRUE(v.aero_refitted);
  EXPECT_LT(std::abs(v.cost_reduction_pct), kAbsentGain_pct) << "in sample, with the table inside the base's bounds";
  EXPECT_LT(v.held_out_reduction_pct, kAbsentGain_pct) << "held out, with tables fitted without the held-out flight";
  EXPECT_FALSE(v.significant);
  EXPECT_EQ(r.explanation.find("overstate"), std::string::npos) << "two flights: the held-out score is honest";
  std::printf("refit: in sample %.3g %%, held out %.3g %%\n", v.cost_reduction_pct, v.held_out_reduction_pct);
}
