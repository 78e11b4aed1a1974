// Elastic lines (scenario key lines): the canopy's distance from the confluence point is a degree
// of freedom held by a spring that can only pull. Checked against closed forms (a snatch is the
// two-mass spring, slack lines let the canopy fall freely, the static stretch is T/k), the
// conservation laws, and the rigid model as the stiff limit.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics_test_support.hpp"

using namespace pds::dynamics;
using namespace pds::test;

namespace {
// The canopy's mass that the lines pull: structure and enclosed air (none before stage 1).
double reducedMass_kg(const Scenario& sc, const ModelSnapshot& s) {
  return s.parafoil_mass_kg * sc.vehicle.mass_kg / (s.parafoil_mass_kg + sc.vehicle.mass_kg);
}
double stretchRate_mps(const ModelSnapshot& s) {
  const Eigen::Vector3d n = (s.canopy_pos_ned - s.confluence_pos_ned).normalized();
  return n.dot(s.canopy_vel_ned - s.confluence_vel_ned);
}
}  // namespace

// In free fall with no aero the lines' stretch is the two-mass spring: taut at release with the
// canopy leaving at v0, s = (v0/w) sin(w t), w^2 = k/mu, mu = m_p m_v/(m_p + m_v); the tension
// peaks at v0 sqrt(k mu) a quarter period in, the lines go slack half a period in and the canopy
// comes back at -v0 (no damping: the snatch is elastic), and no tension is ever negative.
TEST(ElasticLines, ASnatchIsTheTwoMassSpring) {
  Scenario sc = aeroOff();
  sc.duration_s = 0.5;
  sc.output_rate_hz = 2000.0;
  sc.lines.stiffness_n_per_m = 2.0e5;
  const double v0 = 4.0;
  sc.initial.line_stretch_rate_mps = v0;
  const SimulationResult r = Simulator(sc).run();
  const ModelSnapshot& s0 = r.samples.front();
  EXPECT_NEAR(stretchRate_mps(s0), v0, 1e-12);
  const double mu = reducedMass_kg(sc, s0), k = sc.lines.stiffness_n_per_m;
  const double w = std::sqrt(k / mu);
  double peak_n = -1.0, peak_t = 0.0, slack_t = NAN;
  for (const ModelSnapshot& s : r.samples) {
    const double t = s.t_s - s0.t_s, tension = lineTension_n(s);
    EXPECT_GE(tension, -1e-6 * v0 * std::sqrt(k * mu)) << "t = " << t;
    if (tension > peak_n) {
      peak_n = tension;
      peak_t = t;
    }
    if (std::isnan(slack_t) && t > 0.0 && s.line_stretch_m <= 0.0) slack_t = t;
    if (t < M_PI / w - 1e-3) {
      EXPECT_NEAR(s.line_stretch_m, v0 / w * std::sin(w * t), 1e-6 * v0 / w) << "t = " << t;
    }
  }
  EXPECT_NEAR(peak_n, v0 * std::sqrt(k * mu), 1e-4 * peak_n);
  EXPECT_NEAR(peak_t, M_PI / (2.0 * w), 0.5 / sc.output_rate_hz + 1e-9);
  EXPECT_NEAR(slack_t, M_PI / w, 1.0 / sc.output_rate_hz + 1e-9);
  const ModelSnapshot& end = r.samples.back();
  ASSERT_GT(end.t_s - s0.t_s, M_PI / w + 0.1);  // slack for a while
  EXPECT_NEAR(stretchRate_mps(end), -v0, 1e-6 * v0);
  EXPECT_NEAR(lineTension_n(end), 0.0, 1e-6 * peak_n);
}

// Without damping, kinetic, potential and the hinge springs' energy plus the lines' (1/2) k s^2
// while stretched stay constant while the vehicle swings and the lines snatch and go slack.
TEST(ElasticLines, EnergyIsConservedWhileTheLinesStretchAndGoSlack) {
  Scenario sc = aeroOff();
  sc.duration_s = 3.0;
  sc.joint.pitch_damping_nms_per_rad = 0.0;
  sc.joint.yaw_damping_nms_per_rad = 0.0;
  sc.initial.rel_pitch_rad = 20 * kDeg;
  sc.initial.rel_yaw_rad = 30 * kDeg;
  sc.initial.body_rates_radps = Eigen::Vector3d(0.1, -0.2, 0.3);
  sc.lines.stiffness_n_per_m = 2.0e5;
  sc.initial.line_stretch_rate_mps = 2.0;
  const SimulationResult r = Simulator(sc).run();
  const double e0 = totalEnergy(sc, r.samples.front());
  double most_stretch = 0.0, least_stretch = 0.0;
  for (const ModelSnapshot& s : r.samples) {
    EXPECT_NEAR(totalEnergy(sc, s), e0, 1e-10 * std::abs(e0)) << "t = " << s.t_s;
    most_stretch = std::max(most_stretch, s.line_stretch_m);
    least_stretch = std::min(least_stretch, s.line_stretch_m);
  }
  // The swing stretches the lines and the snatch slackens them, so the check has teeth: 1e-10 of
  // |E| is some 0.04 J, and (1/2) k s^2 at the largest stretch is far more.
  EXPECT_GT(0.5 * sc.lines.stiffness_n_per_m * most_stretch * most_stretch, 1e3);
  EXPECT_LT(least_stretch, -0.1);
}

// The lines pull the canopy and the vehicle apart as much as together: with nothing from outside
// acting, linear and angular momentum (with the air taken in) are kept as with rigid lines.
TEST(ElasticLines, MomentumIsKeptWhileTheCanopyTakesInAir) {
  Scenario sc = inflatingWithNoLoads(true);
  sc.lines.stiffness_n_per_m = 5.0e4;
  sc.lines.damping_ns_per_m = 2.0e3;
  sc.initial.line_stretch_rate_mps = 3.0;
  const SimulationResult r = Simulator(sc).run();
  expectMomentumKept(sc, r);
  double stretch_range = 0.0;
  for (const ModelSnapshot& s : r.samples) stretch_range = std::max(stretch_range, std::abs(s.line_stretch_m));
  EXPECT_GT(stretch_range, 0.05);
}

// Before the canopy opens only the vehicle's drag brakes the fall: rigid lines push the canopy
// (test_dynamics_invariants), elastic lines go slack, carry nothing, and the canopy falls freely.
TEST(ElasticLines, TheyGoSlackWhereRigidLinesPush) {
  Scenario sc = aeroOff();
  sc.vehicle.drag_area_m2 = 2.0;
  sc.initial.vel_ned_mps = Eigen::Vector3d(0.0, 0.0, 45.0);
  sc.initial.pitch_rad = sc.vehicle.hanging_angle_rad;  // the line axis vertical
  sc.lines.stiffness_n_per_m = 2.0e5;
  sc.lines.damping_ns_per_m = 5.0e3;
  const SimulationResult r = Simulator(sc).run();
  const ModelSnapshot& s0 = r.samples.front();
  for (const ModelSnapshot& s : r.samples) {
    const double t = s.t_s - s0.t_s;
    EXPECT_NEAR(lineTension_n(s), 0.0, 1e-6) << "t = " << t;
    EXPECT_LE(s.line_stretch_m, 0.0);
    const Eigen::Vector3d free_fall = s0.canopy_vel_ned + Eigen::Vector3d(0.0, 0.0, sc.gravity_mps2 * t);
    EXPECT_NEAR((s.canopy_vel_ned - free_fall).norm(), 0.0, 1e-6) << "t = " << t;
  }
  // The canopy closed in on the vehicle by metres: the drag was real.
  EXPECT_LT(r.samples.back().line_stretch_m, -1.0);
}

// Riser torsion with elastic lines takes the spring's tension: at a stretched state the model
// moves exactly as with a plain yaw spring k + kappa T sin(psi)/psi, T = k_lines s.
TEST(ElasticLines, RiserTorsionTakesTheLinesTension) {
  Scenario sc = loadConfig("v132.yaml");
  sc.schedule.stages = {{sc.release_time_s, sc.parafoil.final_area_m2, 0.5}};
  sc.lines.stiffness_n_per_m = 1.0e6;
  sc.initial.rel_yaw_rad = 40 * kDeg;
  StateVector x = PdsModel(sc).initialState();
  x(State::kLineStretch) = 0.08;
  const double T = expectTorsionIsTheYawSpringOfTheTension(sc, 0.4, sc.release_time_s + 1.0, x);
  // The tension the vehicle feels is the lines' pull.
  EXPECT_NEAR(T, sc.lines.stiffness_n_per_m * x(State::kLineStretch), 1e-9 * T);
}

// The default drop with elastic lines: settled, the lines stretch by their tension over their
// stiffness; and the stiffer the lines, the closer the drop comes to the rigid model's.
TEST(ElasticLines, StiffLinesTendToTheRigidModel) {
  const Scenario rigid = loadConfig("v132.yaml");
  const SimulationResult r0 = Simulator(rigid).run();
  const double alpha0 = r0.samples.back().alpha_rad;
  double previous_gap = INFINITY;
  for (const double k : {2.0e5, 2.0e6}) {
    Scenario sc = rigid;
    sc.lines.stiffness_n_per_m = k;
    sc.lines.damping_ns_per_m = 2.0 * 0.3 * std::sqrt(k * 500.0);  // some 30 % of critical
    const SimulationResult r = Simulator(sc).run();
    const ModelSnapshot& end = r.samples.back();
    EXPECT_NEAR(end.line_stretch_m, lineTension_n(end) / k, 0.01 * lineTension_n(end) / k) << "k = " << k;
    const double gap = std::abs(end.alpha_rad - alpha0);
    EXPECT_LT(gap, previous_gap) << "k = " << k;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 0.1 * kDeg);
}

TEST(ElasticLines, RigidLinesRefuseTheStretchKeys) {
  Scenario damped = loadConfig("v132.yaml");
  damped.lines.damping_ns_per_m = 1.0e3;
  expectRefused(damped, {"lines.damping_ns_per_m", "lines.stiffness_n_per_m > 0"});
  Scenario snatch = loadConfig("v132.yaml");
  snatch.initial.line_stretch_rate_mps = 1.0;
  expectRefused(snatch, {"initial.line_stretch_rate_mps", "lines.stiffness_n_per_m > 0"});
}
