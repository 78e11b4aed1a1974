// The vehicle's roll relative to the lines (joint.vehicle_roll), the 9th DOF the study names as a
// limit of its PDS. Checked against a closed form (a roll spring under a canopy too heavy to move),
// the conservation laws while the vehicle rolls, and the 8-DOF model as the drop that has no reason
// to roll.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_test_support.hpp"

using namespace pds::dynamics;
using namespace pds::test;

namespace {
Scenario withRoll(Scenario s, double stiffness_nm_per_rad) {
  s.joint.vehicle_roll = true;
  s.joint.roll_stiffness_nm_per_rad = stiffness_nm_per_rad;
  s.joint.roll_damping_nms_per_rad = 0.0;
  s.joint.pitch_damping_nms_per_rad = 0.0;
  s.joint.yaw_damping_nms_per_rad = 0.0;
  return s;
}
}  // namespace

// Nothing but the roll spring acts (no gravity; at rest in still air, so no air loads) and the
// canopy is too heavy to move or turn (open, so its inertia has its span): the vehicle rolls about
// the hang frame's x axis through the confluence point as (Ixx + m d^2) phi'' = -k phi, without
// touching yaw or pitch (the hanging angle 0, so the vehicle's principal axes are the hang axes).
TEST(VehicleRoll, ARollSpringSwingsWithTheClosedFormPeriod) {
  Scenario sc = withRoll(aeroOff(), 5.0e4);
  sc.gravity_mps2 = 0.0;
  sc.initial.vel_ned_mps = Eigen::Vector3d::Zero();
  sc.schedule.initial_area_m2 = sc.parafoil.final_area_m2;
  sc.schedule.stages = {{1000.0, sc.parafoil.final_area_m2, 1.0}};
  sc.parafoil.structural_mass_kg = 1.0e9;
  sc.vehicle.hanging_angle_rad = 0.0;
  sc.initial.pitch_rad = 0.0;
  sc.initial.rel_roll_rad = 5 * kDeg;
  sc.duration_s = 20.0;
  sc.output_rate_hz = 200.0;
  const SimulationResult r = Simulator(sc).run();
  const double d = sc.vehicle.confluence_to_cg_m;
  const double I = sc.vehicle.inertia_kgm2.x() + sc.vehicle.mass_kg * d * d;
  const double period_s = 2.0 * M_PI / std::sqrt(sc.joint.roll_stiffness_nm_per_rad / I);
  std::vector<double> upward_crossings_s;
  double peak = 0.0, other = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const ModelSnapshot &a = r.samples[i - 1], &b = r.samples[i];
    if (a.rel_roll_rad < 0.0 && b.rel_roll_rad >= 0.0)
      upward_crossings_s.push_back(a.t_s + (b.t_s - a.t_s) * a.rel_roll_rad / (a.rel_roll_rad - b.rel_roll_rad));
    peak = std::max(peak, std::abs(b.rel_roll_rad));
    other = std::max({other, std::abs(b.rel_yaw_rad), std::abs(b.rel_pitch_rad)});
  }
  ASSERT_GE(upward_crossings_s.size(), 2u);
  EXPECT_NEAR(upward_crossings_s[1] - upward_crossings_s[0], period_s, 1e-3 * period_s);
  EXPECT_NEAR(peak, sc.initial.rel_roll_rad, 1e-4 * sc.initial.rel_roll_rad);  // no damping: no decay
  EXPECT_LT(other, 1e-6);
}

// With gravity and no damping, kinetic and potential energy plus the hinge springs' (roll's
// included) stay constant while the vehicle yaws, pitches and rolls on its hinge.
TEST(VehicleRoll, EnergyIsConservedWhileTheVehicleRolls) {
  Scenario sc = withRoll(aeroOff(), 3.0e4);
  sc.initial.rel_pitch_rad = 20 * kDeg;
  sc.initial.rel_yaw_rad = 30 * kDeg;
  sc.initial.rel_roll_rad = 15 * kDeg;
  sc.initial.rel_yaw_rate_radps = 10 * kDeg;
  sc.initial.body_rates_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  const SimulationResult r = Simulator(sc).run();
  const double e0 = totalEnergy(sc, r.samples.front());
  double lo = INFINITY, hi = -INFINITY;
  for (const ModelSnapshot& s : r.samples) {
    EXPECT_NEAR(totalEnergy(sc, s), e0, 1e-10 * std::abs(e0)) << "t = " << s.t_s;
    lo = std::min(lo, s.rel_roll_rad);
    hi = std::max(hi, s.rel_roll_rad);
  }
  EXPECT_GT(hi - lo, 10 * kDeg);  // the vehicle rolled, so the check has teeth
}

// At release the parafoil turns against the rolled vehicle about the line axis alone.
TEST(VehicleRoll, AReleaseTwistRateTurnsAboutTheLinesWhenRolled) {
  Scenario sc = withRoll(aeroOff(), 3.0e4);
  sc.initial.rel_pitch_rad = 10 * kDeg;
  sc.initial.rel_roll_rad = 20 * kDeg;
  sc.initial.rel_yaw_rate_radps = 20 * kDeg;
  const ModelSnapshot s0 = Simulator(sc).start();
  const Eigen::Vector3d rel = s0.R_nv * s0.vehicle_rates_body_radps - s0.R_np * s0.omega_p_radps;
  const Eigen::Vector3d down_the_lines = (s0.confluence_pos_ned - s0.canopy_pos_ned).normalized();
  EXPECT_NEAR(rel.dot(down_the_lines), sc.initial.rel_yaw_rate_radps, 1e-12);
  EXPECT_NEAR(rel.cross(down_the_lines).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s0.rel_roll_rad, sc.initial.rel_roll_rad, 1e-15);
}

// Nothing from outside acts while the canopy takes in air and the vehicle rolls: linear and
// angular momentum (with the air's) are kept.
TEST(VehicleRoll, MomentumIsKeptWhileTheVehicleRolls) {
  Scenario sc = inflatingWithNoLoads(true);
  sc.joint.vehicle_roll = true;
  sc.joint.roll_stiffness_nm_per_rad = 2.0e4;
  sc.initial.rel_roll_rad = 25 * kDeg;
  const SimulationResult r = Simulator(sc).run();
  expectMomentumKept(sc, r);
  double lo = INFINITY, hi = -INFINITY;
  for (const ModelSnapshot& s : r.samples) {
    lo = std::min(lo, s.rel_roll_rad);
    hi = std::max(hi, s.rel_roll_rad);
  }
  EXPECT_GT(hi - lo, 10 * kDeg);
}

// A drop flown straight into still air has no reason to roll: with the DOF free it stays at zero
// roll and flies as the 8-DOF model does.
TEST(VehicleRoll, ASymmetricDropDoesNotRollAndFliesAsTheEightDofModel) {
  Scenario locked = loadConfig("v132.yaml");
  locked.initial.vel_ned_mps = Eigen::Vector3d(4.0, 0.0, 46.4);
  locked.initial.yaw_rad = 0.0;
  locked.duration_s = 60.0;
  // Tight, so that the two integrations (17 and 21 states, so steps of their own) agree closely.
  locked.integrator.rel_tol = 1e-11;
  locked.integrator.abs_tol = 1e-11;
  Scenario free = locked;
  free.joint.vehicle_roll = true;
  free.joint.roll_stiffness_nm_per_rad = 2.0e5;
  free.joint.roll_damping_nms_per_rad = 4.0e4;
  const SimulationResult a = Simulator(locked).run(), b = Simulator(free).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  double worst_roll = 0.0, worst_alpha = 0.0, pitch_lo = INFINITY, pitch_hi = -INFINITY;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    worst_roll = std::max(worst_roll, std::abs(b.samples[i].rel_roll_rad));
    worst_alpha = std::max(worst_alpha, std::abs(a.samples[i].alpha_rad - b.samples[i].alpha_rad));
    pitch_lo = std::min(pitch_lo, b.samples[i].rel_pitch_rad);
    pitch_hi = std::max(pitch_hi, b.samples[i].rel_pitch_rad);
  }
  EXPECT_LT(worst_roll, 1e-9);
  EXPECT_LT(worst_alpha, 1e-6 * kDeg);
  EXPECT_GT(pitch_hi - pitch_lo, 1 * kDeg);  // the vehicle swung in its plane meanwhile
}

TEST(VehicleRoll, ALockedRollRefusesTheRollKeys) {
  const auto refused = [](const Scenario& s, const std::string& key) { expectRefused(s, {key, "joint.vehicle_roll"}); };
  Scenario s = loadConfig("v132.yaml");
  s.joint.roll_stiffness_nm_per_rad = 1.0e5;
  refused(s, "joint.roll_stiffness_nm_per_rad");
  s = loadConfig("v132.yaml");
  s.joint.roll_damping_nms_per_rad = 1.0e4;
  refused(s, "joint.roll_damping_nms_per_rad");
  s = loadConfig("v132.yaml");
  s.initial.rel_roll_rad = 0.1;
  refused(s, "initial.rel_roll_deg");
}
