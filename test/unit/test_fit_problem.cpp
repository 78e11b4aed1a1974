// The one fit problem (fit_problem.hpp) and the residual views it runs in (residual_view.hpp): the
// view gives the comparison's own residuals; masks split the cost exactly; a table prior is one
// more row; the evaluation counter is shared by copies; and a fit recovers a hidden effect.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/fit_problem.hpp"
#include "pds_common/angles.hpp"

namespace pds {
namespace {

using analysis::FitProblem;

struct OneFlight {
  analysis::CompareOptions o = analysis::diagnosisCompareOptions();
  std::vector<analysis::DiagnosisFlight> flights;
  explicit OneFlight(const std::vector<dynamics::EffectSpec>& hidden) {
    const dynamics::Scenario base = test::configScenario("p3d5_like.yaml");
    flights.push_back(analysis::prepareDiagnosisFlight(base, test::syntheticFlight(base, hidden, 11), o));
  }
  analysis::TrajectoryView view() const { return analysis::TrajectoryView({flights[0].outputError()}, o); }
};

double sumSquares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

TEST(FitProblem, TrajectoryViewGivesTheComparisonsResidualsInItsLayout) {
  const OneFlight f({});
  const analysis::TrajectoryView view = f.view();
  std::vector<double> r;
  ASSERT_TRUE(view.residuals(0, {}, nullptr, r));
  const analysis::ResidualLayout& l = view.layout(0);
  EXPECT_EQ(r.size(), l.size());
  EXPECT_EQ(r.size(), analysis::residualCount(f.flights[0].target, f.o));
  EXPECT_NEAR(sumSquares(r), f.flights[0].cost_before, 1e-9 * f.flights[0].cost_before);
  for (std::size_t i = 0; i < l.size(); ++i) {
    ASSERT_LT(static_cast<std::size_t>(l.channel[i]), l.channel_names.size());
    EXPECT_GT(f.o.weight[static_cast<std::size_t>(l.channel[i])], 0.0) << "entry " << i << " of an unweighted channel";
    EXPECT_DOUBLE_EQ(l.time_s[i], f.flights[0].target.record.time_s[l.sample[i]]);
  }
}

TEST(FitProblem, MasksSplitTheCostAndPriorsAddOneRowEach) {
  const OneFlight f({});
  const analysis::TrajectoryView view = f.view();
  const analysis::ResidualLayout& l = view.layout(0);
  std::vector<char> early(l.size()), late(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) {
    early[i] = l.t_rel_s[i] < 20.0;
    late[i] = !early[i];
  }
  const FitProblem all(view, {0}), a(view, {0}, {&early}), b(view, {0}, {&late});
  const double whole = all.cost({});
  EXPECT_GT(a.cost({}), 0.0);
  EXPECT_GT(b.cost({}), 0.0);
  EXPECT_NEAR(a.cost({}) + b.cost({}), whole, 1e-9 * whole);

  FitProblem with_prior(view, {0});
  // The C_L entries nearest the low trim (about 9 deg), where this flight flies.
  std::vector<aero::TableEntry> near;
  for (const aero::TableEntry& e : view.table().entries())
    if (e.coefficient == aero::Coefficient::kCL && std::abs(e.alpha_rad - 9.0 * kDegToRad) < 6.0 * kDegToRad) near.push_back(e);
  ASSERT_GE(near.size(), 2u);
  const double v0 = view.table().value(near[0]);
  with_prior.table.push_back({near[0], v0, v0 - 0.3, v0 + 0.3, 1e-3, 0.1});
  with_prior.table.push_back({near[1], view.table().value(near[1]), -1.0, 2.0, 1e-3, 0.0});  // no prior
  const analysis::LmProblem lp = with_prior.lm(with_prior.start());
  std::vector<double> x = with_prior.start(), r;
  x[0] += 0.05;
  ASSERT_TRUE(lp.residuals(x, r));
  std::vector<double> data;
  ASSERT_TRUE(with_prior.residuals(x, data));
  ASSERT_EQ(r.size(), data.size() + 1);
  EXPECT_NEAR(r.back(), 0.05 / 0.1, 1e-12);
  EXPECT_NE(with_prior.cost(x), whole) << "the entry set in the table changes the model";
}

TEST(FitProblem, CountsFlightEvaluationsAcrossCopies) {
  const OneFlight f({});
  const analysis::TrajectoryView view = f.view();
  const FitProblem p(view, {0});
  const FitProblem copy = p;
  p.cost({});
  copy.cost({});
  copy.cost({});
  EXPECT_EQ(p.evaluations(), 3);
  EXPECT_EQ(copy.simulations(), 3);
  const FitProblem fresh(view, {0});
  EXPECT_EQ(fresh.evaluations(), 0);
}

TEST(FitProblem, RecoversAHiddenLiftLossWithinItsStandardError) {
  const double truth = 0.8;
  const OneFlight f({test::effect("stage_lift_loss", {{"stage", 1}, {"factor", truth}})});
  const analysis::TrajectoryView view = f.view();
  FitProblem p(view, {0});
  p.effects.push_back({"stage_lift_loss", {{"stage", 1}}, {{"factor", 0.5, 1.0, 1.0}}});
  const analysis::LmResult fit = analysis::levenbergMarquardt(p.lm(p.start()), analysis::LmOptions{});
  ASSERT_EQ(fit.x.size(), 1u);
  EXPECT_LT(std::abs(fit.x[0] - truth), 3.0 * fit.std_error[0]) << fit.x[0] << " +- " << fit.std_error[0];
  EXPECT_LT(fit.cost, 0.5 * fit.initial_cost) << "the found lift loss removes most of the error";
  EXPECT_EQ(p.evaluations(), fit.evaluations) << "one flight: one flight evaluation per residual evaluation";
}

}  // namespace
}  // namespace pds
