// The start-state part of a parameter's error (start_state_error.hpp). In the trajectory view each
// flight has one run, so the linearised variance must match the brute-force one: refit with one
// flight's start moved by one noise level in one direction at a time, and sum the squared shifts.
// It scales with the noise (variance x4 for noise x2), is zero for a noiseless record, and in the
// segmented view the windows an effect does not act in need not be run.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/numerics/levenberg_marquardt.hpp"
#include "pds_analysis/identification/residual_view.hpp"
#include "pds_analysis/identification/start_state_error.hpp"

using namespace pds;

namespace {
// The start state's effect on the fit is linearised: it holds to this fraction at one to two noise
// levels (the brute-force refits and the doubled noise are judged alike).
constexpr double kLinearisation = 0.25;

dynamics::EffectSpec lag(double tau_s) { return test::effect("inflation_lag", {{"tau_s", tau_s}}); }

// A one-parameter lm problem over `flights` flights: flight k's residuals at x from `flight`.
analysis::LmProblem oneParameter(const std::string& name, double x0, double lower, double upper, std::size_t flights,
                                 std::function<bool(std::size_t, double, std::vector<double>&)> flight) {
  analysis::LmProblem p;
  p.names = {name};
  p.x0 = {x0};
  p.lower = {lower};
  p.upper = {upper};
  p.fd_step = {1e-3};
  p.residuals = [flights, flight](const std::vector<double>& x, std::vector<double>& r) {
    r.clear();
    std::vector<double> rf;
    for (std::size_t k = 0; k < flights; ++k) {
      if (!flight(k, x[0], rf)) return false;
      r.insert(r.end(), rf.begin(), rf.end());
    }
    return true;
  };
  return p;
}

// tau of inflation_lag fitted to the flights, the start of `moved` (if any) offset by `offset`.
analysis::LmResult fitTau(const std::vector<analysis::DiagnosisFlight>& flights, const analysis::CompareOptions& o,
                          int moved = -1, const analysis::StartStateOffset& offset = {}) {
  const analysis::LmProblem p =
      oneParameter("tau_s", 0.8, 0.0, 3.0, flights.size(), [&](std::size_t k, double tau_s, std::vector<double>& rf) {
        const bool shifted = static_cast<int>(k) == moved;
        return analysis::flightResiduals(flights[k], {lag(tau_s)}, o, rf, nullptr, shifted ? &offset : nullptr);
      });
  analysis::LmOptions lm;
  lm.relative_cost_tolerance = 1e-10;
  lm.step_tolerance = 1e-10;
  lm.threads = 1;
  return analysis::levenbergMarquardt(p, lm);
}
}  // namespace

TEST(StartStateError, MatchesTheBruteForceRefitsAndScalesWithTheNoise) {
  const analysis::DiagnosisOptions opt;
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  std::vector<analysis::DiagnosisFlight> flights = test::hiddenEffectFlights({lag(0.8)}, base, opt.compare);
  ASSERT_EQ(flights.size(), 2u);
  for (const auto& f : flights) ASSERT_EQ(f.segment_window_s, 0.0) << "the trajectory view: one run per flight";

  const analysis::LmResult fit = fitTau(flights, opt.compare);
  long sims = 0;
  const std::vector<double> var =
      analysis::startStateVariance(flights, {lag(fit.x[0])}, fit.jacobian, fit.residuals, opt.compare, sims);
  ASSERT_EQ(var.size(), 1u);
  ASSERT_GT(var[0], 0.0);

  double brute = 0.0;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const auto& rms = flights[k].noise_channel_rms;
    analysis::StartStateOffset pitch, north, east, down;
    pitch.pitch_rad = rms[analysis::index(analysis::Channel::kVehiclePitch)];
    north.vel_ned_mps.x() = rms[analysis::index(analysis::Channel::kVhNowind)];
    east.vel_ned_mps.y() = rms[analysis::index(analysis::Channel::kVhNowind)];
    down.vel_ned_mps.z() = rms[analysis::index(analysis::Channel::kVz)];
    for (const auto& e : {pitch, north, east, down}) {
      const double shift = fitTau(flights, opt.compare, static_cast<int>(k), e).x[0] - fit.x[0];
      brute += shift * shift;
    }
  }
  std::printf("start-state sd of tau: %.3g s linearised, %.3g s by refits (residual-based sd %.3g s)\n",
              std::sqrt(var[0]), std::sqrt(brute), fit.std_error[0]);
  EXPECT_NEAR(std::sqrt(var[0]), std::sqrt(brute), kLinearisation * std::sqrt(brute));

  for (auto& f : flights)
    for (double& s : f.noise_channel_rms) s *= 2.0;
  const std::vector<double> doubled =
      analysis::startStateVariance(flights, {lag(fit.x[0])}, fit.jacobian, fit.residuals, opt.compare, sims);
  ASSERT_EQ(doubled.size(), 1u);
  EXPECT_NEAR(std::sqrt(doubled[0]), 2.0 * std::sqrt(var[0]), kLinearisation * 2.0 * std::sqrt(var[0]));

  for (auto& f : flights) f.noise_channel_rms.fill(0.0);
  const std::vector<double> none =
      analysis::startStateVariance(flights, {lag(fit.x[0])}, fit.jacobian, fit.residuals, opt.compare, sims);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0], 0.0);
}

// In the segmented view a stage's effect acts in a few windows only: the others' rows of J are zero
// and their runs add nothing, so taking them from the model as given instead of running them must
// give the same variance to the bit.
TEST(StartStateError, WindowsTheEffectDoesNotActInNeedNotRun) {
  analysis::DiagnosisOptions opt;
  opt.domain = analysis::DiagnosisDomain::kSegmented;
  opt.threads = 2;
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  auto loss = [](double factor) { return test::effect("stage_lift_loss", {{"stage", 3.0}, {"factor", factor}}); };
  const std::vector<analysis::DiagnosisFlight> flights =
      analysis::inSegmentedView(test::hiddenEffectFlights({loss(0.8)}, base, opt.compare), opt);
  std::vector<analysis::OutputErrorFlight> seen;
  for (const auto& f : flights) seen.push_back(f.outputError());
  const analysis::TrajectoryView view(seen, opt.compare);
  const analysis::LmProblem p =
      oneParameter("factor", 0.9, 0.1, 1.5, flights.size(), [&](std::size_t k, double factor, std::vector<double>& rf) {
        return view.residuals(k, {loss(factor)}, nullptr, rf);
      });
  const analysis::LmResult fit = analysis::levenbergMarquardt(p);
  std::size_t zero_rows = 0;
  for (Eigen::Index i = 0; i < fit.jacobian.rows(); ++i) zero_rows += fit.jacobian.row(i).isZero(0.0) ? 1 : 0;
  EXPECT_GT(zero_rows, static_cast<std::size_t>(fit.jacobian.rows()) / 2) << "stage 3 holds most windows: nothing to skip";
  long sims = 0;
  const std::vector<double> run_all =
      analysis::startStateVariance(flights, {loss(fit.x[0])}, fit.jacobian, fit.residuals, opt.compare, sims);
  const std::vector<double> skipped = analysis::startStateVariance(
      flights, {loss(fit.x[0])}, fit.jacobian, fit.residuals, opt.compare, sims, {view.segmentedBase(0), view.segmentedBase(1)});
  ASSERT_EQ(run_all.size(), 1u);
  ASSERT_EQ(skipped.size(), 1u);
  EXPECT_GT(run_all[0], 0.0);
  EXPECT_EQ(skipped[0], run_all[0]);
}
