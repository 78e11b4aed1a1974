// CVODES forward sensitivities of the drop to aero-table values: they must agree with central
// differences of re-run simulations, vanish exactly for a value whose alpha the drop never visits,
// and give the same residual Jacobian as differencing re-run fits.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/numerics/sensitivity_jacobian.hpp"
#include "table_test_support.hpp"

using namespace pds;

namespace {
using pds::test::entryNamed;

constexpr double kDuration_s = 25.0;

dynamics::Scenario shortDrop() {
  dynamics::Scenario s = test::configScenario("p3d5_like.yaml");
  s.duration_s = kDuration_s;
  return s;
}

std::vector<double> alphaOf(const std::vector<dynamics::ModelSnapshot>& samples) {
  std::vector<double> a;
  for (const auto& s : samples) a.push_back(s.alpha_rad);
  return a;
}

std::vector<double> rerunAlpha(dynamics::Scenario s, const aero::TableEntry& e, double dv) {
  s.aero.setValue(e, s.aero.value(e) + dv);
  return alphaOf(dynamics::Simulator(s).run().samples);
}

}  // namespace

// The 8-DOF model, and the model with elastic lines and the vehicle's roll (21 integrated states).
struct ModelVariant {
  std::string name;
  void (*apply)(dynamics::Scenario&);
};
class TableSensitivitiesOf : public ::testing::TestWithParam<ModelVariant> {};

TEST_P(TableSensitivitiesOf, AgreeWithCentralDifferencesOfRerunDrops) {
  dynamics::Scenario s = shortDrop();
  GetParam().apply(s);
  const std::vector<std::string> names = {"CL@10deg", "CD@10deg", "CM@10deg", "CL@70deg"};
  std::vector<aero::TableEntry> entries;
  for (const auto& n : names) entries.push_back(entryNamed(s.aero, n));
  dynamics::Simulator sim(s);
  sim.enableTableSensitivities(entries, std::vector<double>(entries.size(), 0.1));
  const dynamics::SimulationResult nominal = sim.run();
  EXPECT_GT(nominal.summary.sensitivity_rhs_evaluations, 0);
  constexpr double h = 2e-3;
  for (std::size_t j = 0; j < entries.size(); ++j) {
    const std::vector<double> up = alphaOf(sim.linearisedSamples(j, h)), down = alphaOf(sim.linearisedSamples(j, -h));
    const std::vector<double> re_up = rerunAlpha(s, entries[j], h), re_down = rerunAlpha(s, entries[j], -h);
    ASSERT_EQ(up.size(), re_up.size());
    ASSERT_EQ(down.size(), re_down.size());
    double worst = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < up.size(); ++k) {
      const double d_sens = (up[k] - down[k]) / (2 * h), d_rerun = (re_up[k] - re_down[k]) / (2 * h);
      worst = std::max(worst, std::abs(d_sens - d_rerun));
      largest = std::max(largest, std::abs(d_rerun));
    }
    EXPECT_GT(largest, 1e-3) << names[j] << ": the drop should respond to this value";
    EXPECT_LT(worst, 0.02 * largest) << names[j] << ": d alpha / d value, sensitivity against rerun, largest "
                                      << largest << " rad per unit";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Models, TableSensitivitiesOf,
    ::testing::Values(ModelVariant{"EightDof", [](dynamics::Scenario&) {}},
                      ModelVariant{"ElasticLinesAndRoll",
                                   [](dynamics::Scenario& s) {
                                     s.lines.stiffness_n_per_m = 1.0e6;
                                     s.lines.damping_ns_per_m = 4.9e3;
                                     s.joint.vehicle_roll = true;
                                     s.joint.roll_stiffness_nm_per_rad = 2.0e5;
                                     s.joint.roll_damping_nms_per_rad = 4.0e4;
                                     s.initial.rel_roll_rad = 0.1;  // so the roll moves
                                   }}),
    [](const ::testing::TestParamInfo<ModelVariant>& info) { return info.param.name; });

TEST(TableSensitivities, VanishForAValueTheDropNeverVisits) {
  const dynamics::Scenario s = shortDrop();
  const aero::TableEntry never = entryNamed(s.aero, "CL@-20deg");  // the drop stays above 0 deg
  dynamics::Simulator sim(s);
  sim.enableTableSensitivities({never}, {0.1});
  const dynamics::SimulationResult nominal = sim.run();
  double lowest = 1e9;
  for (const auto& x : nominal.samples) lowest = std::min(lowest, x.alpha_rad);
  ASSERT_GT(lowest, -10.0 * M_PI / 180.0) << "precondition: alpha stays out of the -20 deg entry's reach";
  const std::vector<dynamics::ModelSnapshot> moved = sim.linearisedSamples(0, 0.5);
  ASSERT_EQ(moved.size(), nominal.samples.size());
  for (std::size_t k = 0; k < moved.size(); ++k) {
    ASSERT_EQ(moved[k].alpha_rad, nominal.samples[k].alpha_rad) << "sample " << k;
    ASSERT_EQ(moved[k].vehicle_vel_ned, nominal.samples[k].vehicle_vel_ned) << "sample " << k;
  }
}

TEST(TableSensitivities, ResidualJacobianMatchesDifferencesOfRerunFits) {
  dynamics::Scenario truth = shortDrop();
  const aero::TableEntry cl10 = entryNamed(truth.aero, "CL@10deg");
  truth.aero.setValue(cl10, truth.aero.value(cl10) * 1.05);
  const dynamics::Scenario base = test::configScenario("v132.yaml");
  analysis::CompareOptions o;
  const analysis::FitFlight f = analysis::prepareFitFlight(base, test::syntheticFlight(truth, {}, 7), o);
  const std::vector<aero::TableEntry> entries = {entryNamed(f.scenario.aero, "CL@10deg"),
                                                 entryNamed(f.scenario.aero, "CD@10deg"),
                                                 entryNamed(f.scenario.aero, "CM@10deg")};
  const double h = 2e-3;
  const analysis::SensitivityResiduals sr =
      analysis::sensitivityResiduals(f.scenario, f.target, o, entries, std::vector<double>(entries.size(), h));
  const analysis::WeightedResiduals r0 = analysis::evaluateModel(f.scenario, {}, f.target, o);
  ASSERT_EQ(sr.r.size(), r0.r.size());
  // The same drop, to the solver's tolerance (sensitivity error control changes the step sequence).
  double worst = 0.0, rms = 0.0;
  for (std::size_t i = 0; i < sr.r.size(); ++i) {
    worst = std::max(worst, std::abs(sr.r[i] - r0.r[i]));
    rms += r0.r[i] * r0.r[i];
  }
  rms = std::sqrt(rms / static_cast<double>(sr.r.size()));
  EXPECT_LT(worst, 1e-3 * rms) << "the nominal residuals are the plain run's";
  for (std::size_t j = 0; j < entries.size(); ++j) {
    dynamics::Scenario up = f.scenario, down = f.scenario;
    up.aero.setValue(entries[j], up.aero.value(entries[j]) + h);
    down.aero.setValue(entries[j], down.aero.value(entries[j]) - h);
    const std::vector<double> ru = analysis::evaluateModel(up, {}, f.target, o).r;
    const std::vector<double> rd = analysis::evaluateModel(down, {}, f.target, o).r;
    double diff2 = 0.0, norm2 = 0.0;
    for (std::size_t i = 0; i < ru.size(); ++i) {
      const double fd = (ru[i] - rd[i]) / (2 * h);
      diff2 += std::pow(sr.J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) - fd, 2);
      norm2 += fd * fd;
    }
    EXPECT_GT(norm2, 0.0);
    EXPECT_LT(std::sqrt(diff2), 0.01 * std::sqrt(norm2)) << entries[j].name;
  }
}
