// Invariants of the 8-DOF model that hold whatever the tables: free fall, energy, convergence,
// determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/simulator.hpp"

using namespace pds::dynamics;

namespace {
constexpr double kDeg = M_PI / 180.0;

Scenario loadConfig(const std::string& name) { return loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + name); }

// No canopy (stage 1 opens after the run ends) and no vehicle drag: nothing but gravity and the
// hinge acts.
Scenario aeroOff() {
  Scenario s = loadConfig("v132.yaml");
  s.duration_s = 6.0;
  s.vehicle.drag_area_m2 = 0.0;
  s.schedule.stages = {{1000.0, 100.0, 1.0}};
  s.integrator.rel_tol = 1e-10;
  s.integrator.abs_tol = 1e-10;
  return s;
}

double totalEnergy(const Scenario& sc, const ModelSnapshot& s) {
  const double g = sc.gravity_mps2;
  const double ke_p = 0.5 * s.parafoil_mass_kg * s.canopy_vel_ned.squaredNorm() +
                      0.5 * s.omega_p_radps.dot(s.parafoil_inertia_kgm2.cwiseProduct(s.omega_p_radps));
  const Eigen::Vector3d w_v = s.vehicle_rates_body_radps;
  const double ke_v = 0.5 * sc.vehicle.mass_kg * s.vehicle_vel_ned.squaredNorm() +
                      0.5 * w_v.dot(sc.vehicle.inertia_kgm2.cwiseProduct(w_v));
  // NED: potential energy m g h with height h = -z.
  const double pe = -(sc.parafoil.structural_mass_kg * g * s.canopy_pos_ned.z() + sc.vehicle.mass_kg * g * s.vehicle_pos_ned.z());
  const double spring = 0.5 * sc.joint.yaw_stiffness_nm_per_rad * s.rel_yaw_rad * s.rel_yaw_rad +
                        0.5 * sc.joint.pitch_stiffness_nm_per_rad * s.rel_pitch_rad * s.rel_pitch_rad;
  return ke_p + ke_v + pe + spring;
}
}  // namespace

TEST(Dynamics, FreeFallMatchesTheAnalyticAnswer) {
  const Scenario sc = aeroOff();
  const SimulationResult r = Simulator(sc).run();
  const ModelSnapshot& s0 = r.samples.front();
  const double g = sc.gravity_mps2;
  for (const ModelSnapshot& s : r.samples) {
    const double t = s.t_s - s0.t_s;
    const Eigen::Vector3d expected = s0.vehicle_pos_ned + sc.initial.vel_ned_mps * t + Eigen::Vector3d(0, 0, 0.5 * g * t * t);
    // 1e-5 m over a 5.5 km altitude: the solver's relative tolerance of 1e-10.
    EXPECT_NEAR((s.vehicle_pos_ned - expected).norm(), 0.0, 1e-5) << "t = " << t;
    EXPECT_NEAR(s.vehicle_specific_force_body.norm(), 0.0, 1e-6);  // the accelerometer reads zero in free fall
  }
}

TEST(Dynamics, EnergyIsConservedWithoutAeroOrDamping) {
  Scenario sc = aeroOff();
  sc.joint.pitch_damping_nms_per_rad = 0.0;
  sc.joint.yaw_damping_nms_per_rad = 0.0;
  sc.initial.rel_pitch_rad = 20 * kDeg;  // the vehicle swings on its hinge
  sc.initial.rel_yaw_rad = 30 * kDeg;
  sc.initial.body_rates_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  const SimulationResult r = Simulator(sc).run();
  const double e0 = totalEnergy(sc, r.samples.front());
  double swing = 0.0;
  for (const ModelSnapshot& s : r.samples) {
    EXPECT_NEAR(totalEnergy(sc, s), e0, 1e-10 * std::abs(e0)) << "t = " << s.t_s;
    swing = std::max(swing, std::abs(s.rel_pitch_rad - sc.initial.rel_pitch_rad));
  }
  // 1e-10 of |E| is about 0.04 J, against some 10 kJ exchanged by the swing.
  EXPECT_GT(swing, 5 * kDeg);  // something moved, so the check has teeth
}

TEST(Dynamics, TighterTolerancesMoveTheAnswerLessEachTime) {
  Scenario sc = loadConfig("p3d5_like.yaml");
  sc.duration_s = 20.0;
  auto alphaRun = [&](double tol) {
    Scenario s = sc;
    s.integrator.rel_tol = tol;
    s.integrator.abs_tol = tol;
    std::vector<double> a;
    for (const ModelSnapshot& x : Simulator(s).run().samples) a.push_back(x.alpha_rad);
    return a;
  };
  const std::vector<double> ref = alphaRun(1e-12);
  double prev = 1e300;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    const std::vector<double> a = alphaRun(tol);
    ASSERT_EQ(a.size(), ref.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - ref[i]));
    EXPECT_LT(worst, prev) << "tolerance " << tol;
    prev = worst;
  }
  EXPECT_LT(prev, 1e-5);
}

TEST(Dynamics, TwoRunsAreIdentical) {
  const Scenario sc = loadConfig("p3d3_like.yaml");
  const SimulationResult a = Simulator(sc).run(), b = Simulator(sc).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].alpha_rad, b.samples[i].alpha_rad);
    ASSERT_EQ(a.samples[i].vehicle_pos_ned, b.samples[i].vehicle_pos_ned);
    ASSERT_EQ(a.samples[i].line_force_ned, b.samples[i].line_force_ned);
  }
  EXPECT_EQ(a.summary.rhs_evaluations, b.summary.rhs_evaluations);
}

TEST(Dynamics, OutputsComeAtTheConfiguredRate) {
  Scenario sc = loadConfig("v132.yaml");
  sc.duration_s = 3.0;
  sc.output_rate_hz = 40.0;
  const SimulationResult r = Simulator(sc).run();
  ASSERT_EQ(r.samples.size(), 121u);
  for (std::size_t i = 0; i < r.samples.size(); ++i) EXPECT_NEAR(r.samples[i].t_s, i / 40.0, 1e-12);
}
