// The vehicle's aerodynamics against its alpha (vehicle.aero): a flat drag-area table is the
// constant drag area, lift does no work, and a nose-up pitching moment pitches the vehicle up.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_analysis/identification/vehicle_yaw_fit.hpp"
#include "pds_dynamics/simulator.hpp"

using namespace pds::dynamics;

namespace {
constexpr double kDeg = M_PI / 180.0;
Scenario v132() { return loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml"); }

VehicleAero flatTable(double drag_m2, double lift_m2, double moment_m3) {
  const std::vector<double> alpha{-M_PI, M_PI};
  return {pds::aero::PiecewiseLinearTable("drag_area_m2", alpha, {drag_m2, drag_m2}),
          pds::aero::PiecewiseLinearTable("lift_area_m2", alpha, {lift_m2, lift_m2}),
          pds::aero::PiecewiseLinearTable("pitch_moment_m3", alpha, {moment_m3, moment_m3})};
}

// No canopy (stage 1 after the end), no gravity, no hinge damping: only the vehicle's air loads act.
Scenario vehicleAlone() {
  Scenario s = v132();
  s.duration_s = 6.0;
  s.gravity_mps2 = 0.0;
  s.schedule.stages = {{1000.0, 100.0, 1.0}};
  s.joint.pitch_damping_nms_per_rad = 0.0;
  s.joint.yaw_damping_nms_per_rad = 0.0;
  s.wind = WindProfile{};
  s.integrator.rel_tol = 1e-10;
  s.integrator.abs_tol = 1e-10;
  return s;
}

double kineticAndSpringEnergy(const Scenario& sc, const ModelSnapshot& s) {
  const Eigen::Vector3d w_v = s.vehicle_rates_body_radps;
  return 0.5 * s.parafoil_mass_kg * s.canopy_vel_ned.squaredNorm() +
         0.5 * s.omega_p_radps.dot(s.parafoil_inertia_kgm2.cwiseProduct(s.omega_p_radps)) +
         0.5 * sc.vehicle.mass_kg * s.vehicle_vel_ned.squaredNorm() + 0.5 * w_v.dot(sc.vehicle.inertia_kgm2.cwiseProduct(w_v)) +
         0.5 * sc.joint.yaw_stiffness_nm_per_rad * s.rel_yaw_rad * s.rel_yaw_rad +
         0.5 * sc.joint.pitch_stiffness_nm_per_rad * s.rel_pitch_rad * s.rel_pitch_rad;
}
}  // namespace

TEST(VehicleAero, AFlatDragTableIsTheConstantDragArea) {
  const Scenario plain = v132();
  Scenario table = v132();
  table.vehicle.aero = flatTable(plain.vehicle.drag_area_m2, 0.0, 0.0);
  table.vehicle.drag_area_m2 = 99.0;  // the table's drag area replaces it
  const SimulationResult a = Simulator(plain).run(), b = Simulator(table).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); i += 50) {
    EXPECT_EQ(a.samples[i].vehicle_pos_ned, b.samples[i].vehicle_pos_ned) << a.samples[i].t_s;
    EXPECT_EQ(a.samples[i].alpha_rad, b.samples[i].alpha_rad) << a.samples[i].t_s;
  }
}

TEST(VehicleAero, LiftDoesNoWork) {
  // Lift normal to the vehicle's air velocity (20 m^2 of C_L S, no drag): the speed's direction turns
  // while the kinetic energy of the two bodies (and the hinge springs) stays what it was.
  Scenario sc = vehicleAlone();
  sc.vehicle.aero = flatTable(0.0, 20.0, 0.0);
  const SimulationResult r = Simulator(sc).run();
  const double e0 = kineticAndSpringEnergy(sc, r.samples.front());
  const Eigen::Vector3d v0 = r.samples.front().vehicle_vel_ned;
  double turned = 0.0;
  for (const ModelSnapshot& s : r.samples) {
    EXPECT_NEAR(kineticAndSpringEnergy(sc, s), e0, 1e-8 * e0) << "t = " << s.t_s;
    turned = std::max(turned, std::acos(std::clamp(v0.normalized().dot(s.vehicle_vel_ned.normalized()), -1.0, 1.0)));
  }
  EXPECT_GT(turned, 5 * kDeg) << "the lift hardly acted";
}

TEST(VehicleAero, ANoseUpMomentPitchesTheVehicleUpOnItsHinge) {
  Scenario without = vehicleAlone(), with = vehicleAlone();
  without.vehicle.aero = flatTable(0.0, 0.0, 0.0);
  with.vehicle.aero = flatTable(0.0, 0.0, 50.0);  // C_m S l, m^3: about 50 kN m at 46 m/s, 0.7 kg/m^3
  const SimulationResult a = Simulator(without).run(), b = Simulator(with).run();
  // The hinge's relative pitch is the vehicle's pitch against the line axis: a nose-up moment on
  // the vehicle raises it.
  EXPECT_GT(b.samples.back().rel_pitch_rad - a.samples.back().rel_pitch_rad, 0.5 * kDeg);
}

// vehicle.yaw_moment_m3_per_rad and yaw_damping_m4 against the closed form of a damped
// weathercock: the vehicle alone in a uniform flow (a heavy canopy holding the line axis, no riser
// spring), yawed off its velocity, swings about the line axis (tilted by the hanging angle h from
// its body z) as I theta'' + c theta' + k theta = 0 with I = Ixx sin^2 h + Izz cos^2 h,
// k = q K cos^2 h and c = (rho V / 2) D cos^2 h (a turn theta about the axis yaws the nose by
// theta cos h, and the body-z moment has the part cos h along the axis).
namespace {
struct Swing {
  double period_s, decay_per_s;
};

Swing weathercockSwing(double K_m3, double D_m4) {
  Scenario s = vehicleAlone();
  s.duration_s = 40.0;
  s.vehicle.drag_area_m2 = 0.0;
  s.vehicle.yaw_moment_m3_per_rad = K_m3;
  s.vehicle.yaw_damping_m4 = D_m4;
  s.parafoil.structural_mass_kg = 1e5;
  s.joint.yaw_stiffness_nm_per_rad = 0.0;
  s.atmosphere.model = AtmosphereSpec::Model::kTable;
  s.atmosphere.alt_m = {0.0, 20000.0};
  s.atmosphere.rho_kgpm3 = {0.7, 0.7};
  s.initial.vel_ned_mps = Eigen::Vector3d(40.0, 0.0, 0.0);
  s.initial.pitch_rad = 0.0;
  s.initial.yaw_rad = 4.0 * kDeg;
  s.initial.body_rates_radps.setZero();
  const SimulationResult r = Simulator(s).run();
  std::vector<double> t, yaw;
  for (const ModelSnapshot& x : r.samples) {
    t.push_back(x.t_s);
    yaw.push_back(x.rel_yaw_rad + s.initial.yaw_rad);  // about the heading where the vehicle meets the flow head-on
  }
  Swing out{pds::analysis::oscillationPeriod_s(t, yaw), 0.0};
  // The decay from the envelope: the largest |yaw| in the first and in the last period.
  double first = 0.0, last = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] - t.front() < out.period_s) first = std::max(first, std::abs(yaw[i]));
    if (t.back() - t[i] < out.period_s) last = std::max(last, std::abs(yaw[i]));
  }
  out.decay_per_s = std::log(first / last) / (t.back() - t.front() - out.period_s);
  return out;
}
}  // namespace

TEST(VehicleAero, AWeathercockSwingsAndDampsAsTheClosedForm) {
  const Scenario s = vehicleAlone();
  const double h = s.vehicle.hanging_angle_rad, c2 = std::cos(h) * std::cos(h), s2 = 1.0 - c2;
  const double I = s.vehicle.inertia_kgm2.x() * s2 + s.vehicle.inertia_kgm2.z() * c2;
  const double rho = 0.7, V = 40.0, q = 0.5 * rho * V * V, K = 40.0, D = 400.0;
  const double omega = std::sqrt(q * K * c2 / I);
  const Swing free = weathercockSwing(K, 0.0);
  EXPECT_NEAR(free.period_s, 2.0 * M_PI / omega, 0.01 * 2.0 * M_PI / omega);
  EXPECT_NEAR(free.decay_per_s, 0.0, 0.002);
  const Swing damped = weathercockSwing(K, D);
  const double sigma = 0.5 * rho * V * D * c2 / (2.0 * I);  // c / 2I
  EXPECT_NEAR(damped.decay_per_s, sigma, 0.05 * sigma);
  EXPECT_NEAR(damped.period_s, 2.0 * M_PI / std::sqrt(omega * omega - sigma * sigma), 0.02 * 2.0 * M_PI / omega);
}
