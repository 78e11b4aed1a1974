// The aero-table fit on flights made by the model itself (known table, sensor noise on): it
// recovers the changed coefficients within their reported uncertainty, the joint table keeps a
// trim near each flight's own, entries no flight visits are flagged and left alone, and bad bounds
// or a flight without samples after release are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/report/run_summary.hpp"
#include "pds_aero/confluence_moment.hpp"
#include "pds_common/input_error.hpp"
#include "table_test_support.hpp"

using namespace pds;

namespace {
using pds::test::entryNamed;
constexpr double kDeg = M_PI / 180.0;
constexpr double kSigmas = 3.0;
// Floor of the recovery tolerance: the initial state is taken from a noisy record, which biases
// the fit by about this fraction of a coefficient (see doc/fitting.md).
constexpr double kRelativeFloor = 0.03;
constexpr double kSettleWindow_s = 10.0;

// The truth: the prior with the lift and drag at the two trims scaled by 8% (both together, so the
// trims, where C_D cos(alpha + mu) = C_L sin(alpha + mu) roughly, stay put).
const std::vector<std::pair<std::string, double>> kChanges = {
    {"CL@10deg", 1.08}, {"CD@10deg", 1.08}, {"CL@50deg", 1.08}, {"CD@50deg", 1.08}};

const analysis::CoefficientFit& coeff(const analysis::AeroFitResult& r, const std::string& name) {
  for (const auto& c : r.coefficients)
    if (c.name == name) return c;
  throw std::logic_error("no coefficient " + name);
}

double settledAlphaWith(const dynamics::Scenario& s, const aero::AeroTable& table) {
  dynamics::Scenario sc = s;
  sc.aero = table;
  const dynamics::SimulationResult r = dynamics::Simulator(sc).run();
  double sum = 0.0;
  int n = 0;
  for (const auto& m : r.samples)
    if (m.t_s >= r.samples.back().t_s - kSettleWindow_s) sum += m.alpha_rad, ++n;
  return sum / n;
}
struct Flights {
  dynamics::Scenario base;
  aero::AeroTable prior, truth;
  std::vector<analysis::FitFlight> flights;  // low trim (p3d5_like), high trim (p3d3_like)
  std::vector<double> settled_alpha_rad;     // of each flight, from its record
};


const Flights& flights() {
  static const Flights f = [] {
    Flights out;
    out.base = test::configScenario("v132.yaml");
    out.prior = out.base.aero;
    out.truth = out.prior;
    for (const auto& [name, factor] : kChanges) {
      const aero::TableEntry e = entryNamed(out.truth, name);
      out.truth.setValue(e, factor * out.truth.value(e));
    }
    std::uint64_t seed = 500;
    for (const char* v : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"}) {
      dynamics::Scenario s = test::configScenario(v);
      s.aero = out.truth;
      out.flights.push_back(analysis::prepareFitFlight(out.base, test::syntheticFlight(s, {}, seed++), analysis::CompareOptions{}));
      out.settled_alpha_rad.push_back(settledAlphaWith(s, out.truth));
    }
    return out;
  }();
  return f;
}

analysis::FitBounds boundsFor(const aero::AeroTable& prior, const std::vector<std::string>& names) {
  analysis::FitBounds b = analysis::relativeFitBounds(prior, 0.3, 0.05);
  analysis::restrictFitBounds(b, prior, names);
  return b;
}

const analysis::AeroFitResult& jointFit() {
  static const analysis::AeroFitResult r = [] {
    const Flights& f = flights();
    std::vector<std::string> names;
    for (const auto& c : kChanges) names.push_back(c.first);
    analysis::AeroFitOptions o;
    return analysis::fitAeroTable(f.flights, f.prior, boundsFor(f.prior, names), o);
  }();
  return r;
}

// parseFitBounds refuses `text`, naming the file and `key`.
void expectBoundsRefused(const std::string& text, const std::string& key, const aero::AeroTable& prior) {
  try {
    analysis::parseFitBounds(text, "bounds.yaml", prior);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bounds.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    return;
  }
  ADD_FAILURE() << "accepted: " << text;
}

// The same two flights with an inflation lag hidden in them as well (tau 0.8 s, the effect's
// default is 1.0 s), for fitting the lag's time constant with the table.
const std::vector<analysis::FitFlight>& lagFlights() {
  static const std::vector<analysis::FitFlight> out = [] {
    const Flights& f = flights();
    std::vector<analysis::FitFlight> v;
    std::uint64_t seed = 700;
    for (const char* name : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"}) {
      dynamics::Scenario s = test::configScenario(name);
      s.aero = f.truth;
      v.push_back(analysis::prepareFitFlight(f.base, test::syntheticFlight(s, {{"inflation_lag", {{"tau_s", 0.8}}}}, seed++),
                                             analysis::CompareOptions{}));
    }
    return v;
  }();
  return out;
}
}  // namespace

TEST(AeroFit, FlightsSettleAtTheirOwnTrims) {
  const Flights& f = flights();
  EXPECT_LT(f.settled_alpha_rad[0], 25.0 * kDeg);
  EXPECT_GT(f.settled_alpha_rad[1], 25.0 * kDeg);
}

TEST(AeroFit, JointLmRecoversTheTableWithinItsUncertainty) {
  const Flights& f = flights();
  const analysis::AeroFitResult& r = jointFit();
  EXPECT_EQ(r.method, "lm");
  EXPECT_LT(r.final_cost, r.initial_cost) << r.stop_reason << ", " << r.iterations << " iterations";
  for (const auto& [name, factor] : kChanges) {
    const analysis::CoefficientFit& c = coeff(r, name);
    const double truth = f.truth.value(entryNamed(f.truth, name));
    ASSERT_TRUE(c.fitted_flag) << name;
    ASSERT_TRUE(std::isfinite(c.std_error) && c.std_error > 0.0) << name;
    EXPECT_NEAR(c.fitted, truth, std::max(kSigmas * c.std_error, kRelativeFloor * std::abs(truth)))
        << name << " prior " << c.prior << " std error " << c.std_error;
    // Closer to the truth than the prior was.
    EXPECT_LT(std::abs(c.fitted - truth), std::abs(c.prior - truth)) << name;
  }
  ASSERT_EQ(r.correlation.rows(), static_cast<Eigen::Index>(kChanges.size()));
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) EXPECT_NEAR(r.correlation(i, i), 1.0, 1e-9);
}

TEST(AeroFit, JointTableKeepsBothTrimsAndEachFlightSettlesAtItsOwn) {
  const Flights& f = flights();
  const analysis::AeroFitResult& r = jointFit();
  const std::vector<aero::Trim> trims =
      aero::findTrims(r.table, analysis::canopyGeometry(f.base), f.base.trim_search_lo_rad, f.base.trim_search_hi_rad);
  for (std::size_t k = 0; k < f.flights.size(); ++k) {
    double nearest = INFINITY;
    for (const aero::Trim& t : trims)
      if (t.stable()) nearest = std::min(nearest, std::abs(t.alpha_rad - f.settled_alpha_rad[k]));
    EXPECT_LT(nearest, 2.0 * kDeg) << "flight " << k;
    const double again = settledAlphaWith(f.flights[k].scenario, r.table);
    EXPECT_NEAR(again, f.settled_alpha_rad[k], 2.0 * kDeg) << "flight " << k;
  }
}

// A multi-start fit whose starts stop early (1 % per step) to tell their basins still ends at the
// fit's tolerance: the start it picks is taken on, so it recovers the table as the one-start fit
// does, at no higher cost.
TEST(AeroFit, LooseStartsEndAtTheFitsTolerance) {
  const Flights& f = flights();
  std::vector<std::string> names;
  for (const auto& c : kChanges) names.push_back(c.first);
  analysis::AeroFitOptions o;
  o.starts = 3;
  o.search_relative_cost_tolerance = 1e-2;
  const analysis::AeroFitResult r = analysis::fitAeroTable(f.flights, f.prior, boundsFor(f.prior, names), o);
  ASSERT_EQ(r.starts.size(), 3u);
  EXPECT_LE(r.final_cost, jointFit().final_cost * (1.0 + 1e-3)) << r.stop_reason;
  for (const auto& [name, factor] : kChanges) {
    const analysis::CoefficientFit& c = coeff(r, name);
    const double truth = f.truth.value(entryNamed(f.truth, name));
    EXPECT_NEAR(c.fitted, truth, std::max(kSigmas * c.std_error, kRelativeFloor * std::abs(truth))) << name;
  }
}

TEST(AeroFit, UnvisitedEntriesAreFlaggedAndLeftAtTheirPrior) {
  const Flights& f = flights();
  const std::vector<std::string> names = {"CL@-20deg", "CD@-20deg", "CM@-20deg", "CL@10deg"};
  analysis::AeroFitOptions o;
  const analysis::AeroFitResult r = analysis::fitAeroTable({f.flights[0]}, f.prior, boundsFor(f.prior, names), o);
  for (const char* n : {"CL@-20deg", "CD@-20deg", "CM@-20deg"}) {
    const analysis::CoefficientFit& c = coeff(r, n);
    EXPECT_TRUE(c.selected) << n;
    EXPECT_FALSE(c.visited) << n;
    EXPECT_FALSE(c.fitted_flag) << n;
    EXPECT_EQ(c.fitted, c.prior) << n;
  }
  EXPECT_TRUE(coeff(r, "CL@10deg").fitted_flag);
  EXPECT_EQ(r.fitted_names, std::vector<std::string>{"CL@10deg"});
  // Nothing visited at all: refused.
  EXPECT_THROW(analysis::fitAeroTable({f.flights[0]}, f.prior, boundsFor(f.prior, {"CL@-20deg", "CM@-20deg"}), o),
               InputError);
}

TEST(AeroFit, RandomSearchAndTrendlineImproveTheCost) {
  const Flights& f = flights();
  analysis::AeroFitOptions o;
  o.method = analysis::FitMethod::kRandom;
  o.budget = 60;
  const analysis::FitBounds b = boundsFor(f.prior, {"CL@10deg", "CD@50deg"});
  const analysis::AeroFitResult rr = analysis::fitAeroTable(f.flights, f.prior, b, o);
  EXPECT_LE(rr.final_cost, rr.initial_cost);
  EXPECT_LE(rr.simulations, o.budget + 2 * static_cast<long>(f.flights.size()));
  o.method = analysis::FitMethod::kTrendline;
  const analysis::AeroFitResult rt = analysis::fitAeroTable(f.flights, f.prior, b, o);
  EXPECT_LT(rt.final_cost, rt.initial_cost);
  EXPECT_TRUE(coeff(rt, "CL@10deg").fitted_flag);
}

TEST(AeroFit, BadBoundsAreRefusedNamingTheKey) {
  const aero::AeroTable& prior = flights().prior;
  auto refusedWith = [&](const std::string& text, const std::string& key) { expectBoundsRefused(text, key, prior); };
  refusedWith("format: pds-fit-bounds/1\ncoefficients: {CL@12deg: {lower: 0, upper: 1}}\n", "coefficients.CL@12deg");
  refusedWith("format: pds-fit-bounds/1\ncoefficients: {CL@10deg: {lower: 0.9, upper: 0.8}}\n", "coefficients.CL@10deg");
  refusedWith("format: pds-fit-bounds/1\ncoefficients: {CD@10deg: {lower: 0.5, upper: 0.9}}\n", "coefficients.CD@10deg");
  refusedWith("format: pds-fit-bounds/1\ndefault: {relativ: 0.3}\n", "default.relativ");
  const analysis::FitBounds ok = analysis::parseFitBounds(
      "format: pds-fit-bounds/1\ncoefficients: {CL@10deg: {lower: 0.6, upper: 0.9}}\n", "bounds.yaml", prior);
  int selected = 0;
  for (bool s : ok.selected) selected += s;
  EXPECT_EQ(selected, 1);
}

TEST(AeroFit, JointLmRecoversAnEffectParameterWithTheTable) {
  const Flights& f = flights();
  std::vector<std::string> names;
  for (const auto& c : kChanges) names.push_back(c.first);
  analysis::FitBounds b = boundsFor(f.prior, names);
  b.effects = analysis::parseFitBounds("format: pds-fit-bounds/1\neffects: [{id: inflation_lag, fit: {tau_s: {lower: 0.1, upper: 3}}}]\n",
                                       "bounds.yaml", f.prior)
                  .effects;
  ASSERT_EQ(b.effects.size(), 1u);
  EXPECT_EQ(b.effects[0].fitted[0].start, 1.0);  // the effect's default
  const analysis::AeroFitResult r = analysis::fitAeroTable(lagFlights(), f.prior, b, analysis::AeroFitOptions{});
  ASSERT_EQ(r.effect_parameters.size(), 1u);
  const analysis::EffectParameterFit& tau = r.effect_parameters[0];
  EXPECT_EQ(tau.effect, "inflation_lag");
  ASSERT_TRUE(std::isfinite(tau.std_error) && tau.std_error > 0.0);
  EXPECT_NEAR(tau.fitted, 0.8, std::max(kSigmas * tau.std_error, 0.05)) << "std error " << tau.std_error;
  EXPECT_LT(std::abs(tau.fitted - 0.8), std::abs(tau.start - 0.8));
  for (const auto& [name, factor] : kChanges) {
    const double truth = f.truth.value(entryNamed(f.truth, name));
    EXPECT_LT(std::abs(coeff(r, name).fitted - truth), std::abs(coeff(r, name).prior - truth)) << name;
  }
  // One covariance over the entries and the lag; the fitted effect is what overlay.yaml adds.
  EXPECT_EQ(r.fitted_names.back(), "inflation_lag.tau_s");
  EXPECT_EQ(r.covariance.rows(), static_cast<Eigen::Index>(kChanges.size() + 1));
  ASSERT_EQ(r.effects.size(), 1u);
  EXPECT_EQ(r.effects[0].params.back().second, tau.fitted);
  EXPECT_LT(r.final_cost, r.initial_cost);
}

TEST(AeroFit, BadEffectBoundsAreRefusedNamingTheKey) {
  const aero::AeroTable& prior = flights().prior;
  auto refusedWith = [&](const std::string& effects, const std::string& key) {
    expectBoundsRefused("format: pds-fit-bounds/1\neffects: " + effects + "\n", key, prior);
  };
  refusedWith("[{id: inflation_lagg, fit: {tau_s: {}}}]", "effects[0].id");
  refusedWith("[{id: inflation_lag, fit: {tau: {}}}]", "effects[0].fit.tau");
  refusedWith("[{id: stage_lift_loss, fit: {stage: {}}}]", "effects[0].fit.stage");
  refusedWith("[{id: stage_lift_loss, params: {factor: 0.5}, fit: {factor: {}}}]", "effects[0].fit.factor");
  refusedWith("[{id: inflation_lag, fit: {tau_s: {lower: 0.0, upper: 2}}}]", "effects[0].fit.tau_s");
  refusedWith("[{id: inflation_lag, fit: {tau_s: {lower: 2, upper: 3}}}]", "effects[0].fit.tau_s");  // start 1 outside
  refusedWith("[{id: inflation_lag, fit: {}}]", "effects[0].fit");
  const analysis::FitBounds ok = analysis::parseFitBounds(
      "format: pds-fit-bounds/1\neffects: [{id: stage_lift_loss, params: {stage: 2}, fit: {factor: {lower: 0.3, upper: 1.0, start: 0.5}}}]\n",
      "bounds.yaml", prior);
  int selected = 0;
  for (bool s : ok.selected) selected += s;
  EXPECT_EQ(selected, 0);  // effects alone: the table is held
  ASSERT_EQ(ok.effects.size(), 1u);
  EXPECT_EQ(ok.effects[0].fixed, (std::vector<std::pair<std::string, double>>{{"stage", 2.0}}));
  EXPECT_EQ(ok.effects[0].fitted[0].start, 0.5);
}

TEST(AeroFit, FlightWithoutSamplesAfterReleaseIsRefused) {
  replay::DropRecord rec = flights().flights[0].target.record;
  rec.meta.release_time_s = rec.time_s.back() + 5.0;
  for (auto& st : rec.meta.stages) st.start_s += rec.time_s.back();
  try {
    analysis::prepareFitFlight(flights().base, rec, analysis::CompareOptions{});
    ADD_FAILURE() << "accepted a record that ends before release";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("release"), std::string::npos) << e.what();
  }
}
