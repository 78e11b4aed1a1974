// Model against measurement on simulated "flights": a model scores a perfect fit against its own
// output, and a deliberately wrong table scores worse where (in which stages) the table is used.
#include <gtest/gtest.h>

#include <cmath>

#include "compare_test_support.hpp"
#include "pds_analysis/report/comparison_report.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/report/run_summary.hpp"

namespace pds::analysis {
namespace {

constexpr double kWrongAboveAlpha_rad = 30.0 * M_PI / 180.0;
// More lift above 30 deg: the drop still settles at the low trim, so the error is the table's, in
// the stages that fly there. (Less lift, x0.8 or x0.9, tips this deployment over to the high trim,
// which then makes every later stage worse.)
constexpr double kWrongFactor = 1.1;

struct Fixture {
  test::TempDir dir{"cmp_model"};
  CompareOptions o;
  dynamics::Scenario truth = dynamics::loadScenario(test::configPath("p3d5_like.yaml"));
  FlightTarget target;
  dynamics::Scenario scenario;  // the model's scenario for the flight, from the record
  Fixture() {
    truth.duration_s = 60.0;
    target = prepareFlight(test::simulatedRecord(truth, dir.path(), "truth"), o);
    scenario = scenarioForRecord(truth, target.record, target.reduction);
  }
  ComparisonReport report(const dynamics::Scenario& sc) {
    return compareInDetail(target, simulateTrack(sc, {}, target, o), &sc.aero, canopyGeometry(sc), o);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

TEST(CompareModel, ModelAgainstItsOwnOutputIsAPerfectFit) {
  Fixture& f = fixture();
  const ComparisonReport r = f.report(f.scenario);
  // Only the CSV's rounding, the density table and interpolation separate the two: the cost is
  // tiny against a wrong model's (hundreds) and every weighted channel fits to better than 99 %.
  EXPECT_LT(r.residuals.cost, 0.01);
  for (const ChannelInfo& i : channelInfos()) {
    if (!(f.o.weight[index(i.id)] > 0.0)) continue;
    const ChannelComparison& c = r.channels[index(i.id)];
    EXPECT_GT(c.all.n, 1000u) << i.name;
    EXPECT_GT(c.all.fit_percent, 99.5) << i.name;
    EXPECT_LT(c.all.theil_u, 0.01) << i.name;
  }
  // The fast path agrees with the report and sums to the cost.
  double sum = 0.0;
  for (double x : r.residuals.r) sum += x * x;
  EXPECT_NEAR(sum, r.residuals.cost, 1e-9 * (1.0 + r.residuals.cost));
  // A perfect model's coefficients agree with the flight's in every stage.
  for (const StageCoefficientView& v : r.coefficients) {
    EXPECT_LT(std::abs(v.CL.weighted_vs_model), 0.01) << v.bucket;
    EXPECT_LT(std::abs(v.CD.weighted_vs_model), 0.01) << v.bucket;
  }
}

TEST(CompareModel, WrongTableScoresWorseInTheStagesThatUseIt) {
  Fixture& f = fixture();
  dynamics::Scenario wrong = f.scenario;
  aero::PiecewiseLinearTable& cl = wrong.aero.table(aero::Coefficient::kCL);
  for (std::size_t k = 0; k < cl.values().size(); ++k)
    if (cl.alphaRad()[k] > kWrongAboveAlpha_rad) cl.mutableValues()[k] *= kWrongFactor;
  const ComparisonReport good = f.report(f.scenario), bad = f.report(wrong);
  EXPECT_GT(bad.residuals.cost, 100.0 * good.residuals.cost);
  // The residual layout does not depend on the model (a fit relies on it).
  EXPECT_EQ(bad.residuals.r.size(), good.residuals.r.size());

  // Stages that fly above 30 deg (stage 1 of this deployment) against those that never do.
  const std::vector<double>& alpha = f.target.values[index(Channel::kAlphaParafoil)];
  std::vector<bool> visits(f.target.stage_count + 1, false);
  for (std::size_t i = 0; i < alpha.size(); ++i)
    if (alpha[i] > kWrongAboveAlpha_rad) visits[static_cast<std::size_t>(stageBucket(f.target.stage[i]))] = true;
  ASSERT_TRUE(visits[1]) << "stage 1 of p3d5_like should fly above 30 deg";
  ASSERT_FALSE(visits.back()) << "the last stage should stay at the low trim";
  double worst_visiting = 0.0;
  for (std::size_t b = 1; b < visits.size(); ++b)
    if (visits[b]) worst_visiting = std::max(worst_visiting, bad.bucket_cost[b]);
  EXPECT_GT(worst_visiting, 10.0 * bad.bucket_cost.back());
  // The table view looks the wrong table up at the flight's alpha: more lift in stage 1, none changed
  // in the last stage (below 30 deg).
  EXPECT_GT(good.coefficients[0].CL.weighted_vs_table - bad.coefficients[0].CL.weighted_vs_table, 0.02);
  EXPECT_NEAR(bad.coefficients.back().CL.weighted_vs_table, good.coefficients.back().CL.weighted_vs_table, 1e-12);
  // And the good model is better in every stage.
  for (std::size_t b = 1; b < visits.size(); ++b) EXPECT_LE(good.bucket_cost[b], bad.bucket_cost[b]) << b;
}

}  // namespace
}  // namespace pds::analysis
