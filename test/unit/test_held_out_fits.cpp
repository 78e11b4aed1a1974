// Held-out fits see only their training flights. Two P3D5-like drops carry a stage-5 drag spike; one
// record ends before stage 5 opens, so only the other flight sees the candidate. In sample the
// candidate takes most of the cost, held out it must take nothing: fitted on the short flight it has
// no value (that flight cannot see it), fitted on the long one it cannot act on the short one. A fit
// that started from the joint fit (which has seen both) would keep the long flight's value and
// report its in-sample gain as held out. The candidate names the short flight as one it cannot act
// on, and the explanation says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "diagnosis_test_support.hpp"

using namespace pds;

namespace {
// The P3D5-like drop's stage 5 opens 20.8 s after release (config/p3d5_like.yaml).
constexpr double kBeforeStage5_s = 18.0;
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
  for (const analysis::EffectCandidate& c : analysis::enumerateCandidates(5, {"stage_drag_spike"}, {}))
    if (c.label == "stage_drag_spike(stage=5)") opt.candidates = {c};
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
