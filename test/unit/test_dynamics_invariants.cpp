// Invariants of the 8-DOF model that hold whatever the tables: free fall, energy, convergence,
// determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_test_support.hpp"
#include "pds_dynamics/line_tension.hpp"

using namespace pds::dynamics;
using namespace pds::test;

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

// initial.rel_yaw_rate_dps: the vehicle starts with the record's body rates and the parafoil
// turns against it about the line axis at that rate; energy is then kept as with a static twist.
TEST(Dynamics, AReleaseTwistRateTurnsTheParafoilAgainstTheVehicleAboutTheLines) {
  Scenario sc = aeroOff();
  sc.joint.pitch_damping_nms_per_rad = 0.0;
  sc.joint.yaw_damping_nms_per_rad = 0.0;
  sc.initial.rel_pitch_rad = 10 * kDeg;
  sc.initial.rel_yaw_rad = 30 * kDeg;
  sc.initial.rel_yaw_rate_radps = 20 * kDeg;
  sc.initial.body_rates_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  const SimulationResult r = Simulator(sc).run();
  const ModelSnapshot& s0 = r.samples.front();
  EXPECT_NEAR((s0.vehicle_rates_body_radps - sc.initial.body_rates_radps).norm(), 0.0, 1e-12);
  // The vehicle relative to the parafoil, in NED: the twist's rate along the line axis (FRD: the
  // yaw axis points from the canopy down the lines).
  const Eigen::Vector3d rel = s0.R_nv * s0.vehicle_rates_body_radps - s0.R_np * s0.omega_p_radps;
  const Eigen::Vector3d down_the_lines = (s0.confluence_pos_ned - s0.canopy_pos_ned).normalized();
  EXPECT_NEAR(rel.dot(down_the_lines), sc.initial.rel_yaw_rate_radps, 1e-12);
  EXPECT_NEAR(rel.cross(down_the_lines).norm(), 0.0, 1e-12);
  const double e0 = totalEnergy(sc, s0);
  for (const ModelSnapshot& s : r.samples) EXPECT_NEAR(totalEnergy(sc, s), e0, 1e-10 * std::abs(e0)) << "t = " << s.t_s;
}

TEST(Dynamics, MomentumIsKeptWhileTheCanopyTakesInAir) {
  const Scenario sc = inflatingWithNoLoads(true);
  const SimulationResult r = Simulator(sc).run();
  expectMomentumKept(sc, r);
  const ModelSnapshot& s0 = r.samples.front();
  double mass_gain = 0.0;
  for (const ModelSnapshot& s : r.samples) mass_gain = std::max(mass_gain, s.parafoil_mass_kg - s0.parafoil_mass_kg);
  // The canopy took in hundreds of kilograms of air, so the check has teeth.
  EXPECT_GT(mass_gain, 0.7 * 0.9 * sc.parafoil.enclosed_volume_per_area_m * sc.parafoil.final_area_m2);
}

TEST(Dynamics, WithoutTheAirsMomentumTheSystemGainsMomentum) {
  // The model before the enclosed air's momentum flux: the air appears moving with the canopy, so
  // the momentum grows by about (air taken in) x (canopy speed), far past the solver's error.
  const Scenario sc = inflatingWithNoLoads(false);
  const SimulationResult r = Simulator(sc).run();
  const Momentum m0 = momentumOf(sc, r.samples.front()), m1 = momentumOf(sc, r.samples.back());
  const double air_kg = r.samples.back().parafoil_mass_kg - r.samples.front().parafoil_mass_kg;
  const double gain = (m1.linear_kgmps - m0.linear_kgmps).norm();
  EXPECT_GT(gain, 0.5 * air_kg * r.samples.front().canopy_vel_ned.norm());
  EXPECT_GT(gain, 1e-3 * m0.linear_kgmps.norm());
}

// With parafoil.apparent_mass_tensor the air around the canopy carries momentum too: its impulse
// R M_a u at the canopy's centre (u the canopy's air velocity, body axes) and R I_a w (Kirchhoff;
// Lamb, Hydrodynamics, section 117). No wind, so u is the canopy's own velocity.
Momentum fluidImpulse(const ModelSnapshot& s) {
  const Eigen::Vector3d u = s.R_np.transpose() * s.canopy_vel_ned;
  Momentum m;
  m.linear_kgmps = s.R_np * s.apparent_mass_kg.cwiseProduct(u);
  m.angular_kgm2ps = s.canopy_pos_ned.cross(m.linear_kgmps) + s.R_np * s.apparent_inertia_kgm2.cwiseProduct(s.omega_p_radps);
  return m;
}
double fluidEnergy(const ModelSnapshot& s) {
  const Eigen::Vector3d u = s.R_np.transpose() * s.canopy_vel_ned;
  return 0.5 * u.dot(s.apparent_mass_kg.cwiseProduct(u)) + 0.5 * s.omega_p_radps.dot(s.apparent_inertia_kgm2.cwiseProduct(s.omega_p_radps));
}

TEST(Dynamics, MomentumWithTheAirsImpulseIsKeptWhileTheApparentMassGrows) {
  Scenario sc = inflatingWithNoLoads(true);
  sc.parafoil.apparent_mass_tensor = true;
  sc.parafoil.table_includes_munk_moment = false;  // no table here: the whole of Kirchhoff's equations
  const SimulationResult r = Simulator(sc).run();
  expectMomentumKept(sc, r, fluidImpulse);
  const double p_scale = (momentumOf(sc, r.samples.front()).linear_kgmps + fluidImpulse(r.samples.front()).linear_kgmps).norm();
  double impulse_share = 0.0;
  for (const ModelSnapshot& s : r.samples)
    impulse_share = std::max(impulse_share, fluidImpulse(s).linear_kgmps.norm() / p_scale);
  // The air's impulse grew from nothing to a sizable share of the whole, so the check has teeth.
  EXPECT_EQ(r.samples.front().apparent_mass_kg.norm(), 0.0);
  EXPECT_GT(impulse_share, 0.02);
}

TEST(Dynamics, EnergyWithTheAirsIsKeptOnceTheCanopyIsOpen) {
  // Kirchhoff's forces and moments do no net work on body and air together: with nothing from
  // outside acting, body plus air kinetic energy (plus the hinge springs) stays constant after the
  // last stage has opened (while S' grows the air is taken up inelastically).
  Scenario sc = inflatingWithNoLoads(true);
  sc.parafoil.apparent_mass_tensor = true;
  sc.parafoil.table_includes_munk_moment = false;  // no table here: the whole of Kirchhoff's equations
  sc.duration_s = 12.0;
  const double open_s = sc.schedule.stages.back().start_s + sc.schedule.stages.back().inflate_s;
  const SimulationResult r = Simulator(sc).run();
  double e0 = NAN, fluid_share = 0.0, swing_lo = 1e9, swing_hi = -1e9;
  for (const ModelSnapshot& s : r.samples) {
    if (s.t_s < open_s + 0.1) continue;
    const double e = totalEnergy(sc, s) + fluidEnergy(s);
    if (std::isnan(e0)) e0 = e;
    EXPECT_NEAR(e, e0, 1e-8 * e0) << "t = " << s.t_s;  // solver tolerance 1e-10 over 7 s: drift ~1e-9
    fluid_share = std::max(fluid_share, fluidEnergy(s) / e);
    swing_lo = std::min(swing_lo, s.rel_pitch_rad);
    swing_hi = std::max(swing_hi, s.rel_pitch_rad);
  }
  ASSERT_FALSE(std::isnan(e0));
  EXPECT_GT(fluid_share, 0.01);             // the air holds part of the energy
  EXPECT_GT(swing_hi - swing_lo, 2 * kDeg);  // and energy moves between the bodies
}

TEST(Dynamics, RigidLinesPushWhenOnlyTheVehicleIsBraked) {
  // Before the canopy opens only the vehicle's drag brakes the fall, so the lines must decelerate
  // the canopy's structure: in a straight vertical fall they push it with m_p D / (m_p + m_v) and
  // the vehicle with the opposite: a compression real lines cannot carry (tension < 0, slack).
  Scenario sc = aeroOff();
  sc.vehicle.drag_area_m2 = 2.0;
  sc.initial.vel_ned_mps = Eigen::Vector3d(0.0, 0.0, 45.0);
  sc.initial.pitch_rad = sc.vehicle.hanging_angle_rad;  // the line axis vertical
  const SimulationResult r = Simulator(sc).run();
  const double m_p = sc.parafoil.structural_mass_kg, m_v = sc.vehicle.mass_kg;
  for (const ModelSnapshot& s : r.samples) {
    const double V = s.vehicle_vel_ned.norm();
    const double drag_n = 0.5 * s.rho_kgpm3 * sc.vehicle.drag_area_m2 * V * V;
    EXPECT_NEAR(lineTension_n(s), -m_p * drag_n / (m_p + m_v), 1e-6 * drag_n) << "t = " << s.t_s;
    EXPECT_NEAR(s.line_force_ned.norm(), m_p * drag_n / (m_p + m_v), 1e-6 * drag_n);  // what |F| called load
  }
  ASSERT_GT(r.samples.back().vehicle_vel_ned.norm(), 40.0);  // the drag was real throughout
}

TEST(Dynamics, LinesAreInTensionUnderAnOpenCanopy) {
  // The default drop, settled under the full canopy: the lines carry the vehicle's weight less its
  // drag, along the line axis.
  Scenario sc = loadConfig("v132.yaml");
  const SimulationResult r = Simulator(sc).run();
  const ModelSnapshot& s = r.samples.back();
  const double weight_n = sc.vehicle.mass_kg * sc.gravity_mps2;
  EXPECT_GT(lineTension_n(s), 0.8 * weight_n);
  EXPECT_LT(lineTension_n(s), 1.2 * weight_n);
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

// joint.yaw_torsion_m: the risers' bifilar torque -kappa T sin(psi) is solved with the accelerations
// it changes (T depends on them), so at any state the model must move exactly as with a plain yaw
// spring k + kappa T sin(psi) / psi at the tension it reports; and lines in compression (slack)
// carry no torsion.

TEST(Dynamics, RiserTorsionIsTheYawSpringOfTheLineTension) {
  Scenario sc = loadConfig("v132.yaml");
  sc.schedule.stages = {{sc.release_time_s, sc.parafoil.final_area_m2, 0.5}};  // open, loaded lines
  sc.initial.rel_yaw_rad = 40 * kDeg;
  sc.initial.rel_yaw_rate_radps = 10 * kDeg;
  const StateVector x = PdsModel(sc).initialState();
  const double T = expectTorsionIsTheYawSpringOfTheTension(sc, 0.4, sc.release_time_s + 1.0, x);
  EXPECT_GT(T, 1e4);  // the open canopy loads the lines

  // Slack lines: before the canopy opens, a braked vehicle pushes the canopy (RigidLinesPush...).
  Scenario slack = aeroOff();
  slack.vehicle.drag_area_m2 = 2.0;
  slack.initial.vel_ned_mps = Eigen::Vector3d(0.0, 0.0, 45.0);
  slack.initial.pitch_rad = slack.vehicle.hanging_angle_rad;
  slack.initial.rel_yaw_rad = 40 * kDeg;
  Scenario slack_torsion = slack;
  slack_torsion.joint.yaw_torsion_m = 0.4;
  const StateVector xs = PdsModel(slack).initialState();
  ModelSnapshot ss;
  const StateVector ws = derivativesAt(slack_torsion, slack.release_time_s, xs, &ss);
  ASSERT_LT(lineTension_n(ss), 0.0);
  const StateVector ns = derivativesAt(slack, slack.release_time_s, xs);
  for (int i = 0; i < State::kSize; ++i) EXPECT_EQ(ws(i), ns(i)) << stateName(i);
}
