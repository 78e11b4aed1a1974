// Scenarios and conserved quantities shared by the tests of the model's invariants.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "pds_common/input_error.hpp"
#include "pds_dynamics/line_tension.hpp"
#include "pds_dynamics/simulator.hpp"

namespace pds::test {
using namespace pds::dynamics;

constexpr double kDeg = M_PI / 180.0;

inline Scenario loadConfig(const std::string& name) { return loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + name); }

// No canopy (stage 1 opens after the run ends) and no vehicle drag: nothing but gravity and the
// hinge acts.
inline Scenario aeroOff() {
  Scenario s = loadConfig("v132.yaml");
  s.duration_s = 6.0;
  s.vehicle.drag_area_m2 = 0.0;
  s.schedule.stages = {{1000.0, 100.0, 1.0}};
  s.integrator.rel_tol = 1e-10;
  s.integrator.abs_tol = 1e-10;
  return s;
}

inline double totalEnergy(const Scenario& sc, const ModelSnapshot& s) {
  const double g = sc.gravity_mps2;
  const double ke_p = 0.5 * s.parafoil_mass_kg * s.canopy_vel_ned.squaredNorm() +
                      0.5 * s.omega_p_radps.dot(s.parafoil_inertia_kgm2.cwiseProduct(s.omega_p_radps));
  const Eigen::Vector3d w_v = s.vehicle_rates_body_radps;
  const double ke_v = 0.5 * sc.vehicle.mass_kg * s.vehicle_vel_ned.squaredNorm() +
                      0.5 * w_v.dot(sc.vehicle.inertia_kgm2.cwiseProduct(w_v));
  // NED: potential energy m g h with height h = -z.
  const double pe = -(sc.parafoil.structural_mass_kg * g * s.canopy_pos_ned.z() + sc.vehicle.mass_kg * g * s.vehicle_pos_ned.z());
  const double spring = 0.5 * sc.joint.yaw_stiffness_nm_per_rad * s.rel_yaw_rad * s.rel_yaw_rad +
                        0.5 * sc.joint.pitch_stiffness_nm_per_rad * s.rel_pitch_rad * s.rel_pitch_rad +
                        0.5 * sc.joint.roll_stiffness_nm_per_rad * s.rel_roll_rad * s.rel_roll_rad;
  const double stretched_m = std::max(s.line_stretch_m, 0.0);  // slack lines hold no energy
  const double lines = 0.5 * sc.lines.stiffness_n_per_m * stretched_m * stretched_m;
  return ke_p + ke_v + pe + spring + lines;
}
// Nothing from outside acts (no gravity, every aero coefficient and derivative zero, no vehicle
// drag, no wind, no damping; a uniform atmosphere) while the canopy opens in two stages: the
// system together with the air it takes in keeps its linear momentum and its angular momentum.
inline Scenario inflatingWithNoLoads(bool enclosed_air_momentum) {
  Scenario s = loadConfig("v132.yaml");
  s.duration_s = 6.0;
  s.gravity_mps2 = 0.0;
  s.vehicle.drag_area_m2 = 0.0;
  for (const pds::aero::TableEntry& e : s.aero.entries()) s.aero.setValue(e, 0.0);
  s.derivatives = CanopyDerivatives{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  s.joint.pitch_damping_nms_per_rad = 0.0;
  s.joint.yaw_damping_nms_per_rad = 0.0;
  s.wind = WindProfile{};
  s.atmosphere.model = AtmosphereSpec::Model::kTable;
  s.atmosphere.alt_m = {0.0, 20000.0};
  s.atmosphere.rho_kgpm3 = {0.7, 0.7};
  s.schedule.stages = {{0.5, 150.0, 1.5}, {2.5, s.parafoil.final_area_m2, 2.0}};
  s.initial.vel_ned_mps = Eigen::Vector3d(40.0, 5.0, 10.0);
  s.initial.body_rates_radps = Eigen::Vector3d(0.2, -0.3, 0.4);
  s.initial.rel_pitch_rad = 20 * kDeg;
  s.initial.rel_yaw_rad = 30 * kDeg;
  s.parafoil.enclosed_air_momentum = enclosed_air_momentum;
  s.integrator.rel_tol = 1e-10;
  s.integrator.abs_tol = 1e-10;
  return s;
}

struct Momentum {
  Eigen::Vector3d linear_kgmps, angular_kgm2ps;  // angular: about the NED origin
};

// The canopy as a body at its quarter chord (the model's parafoil reference), the vehicle at its CG.
inline Momentum momentumOf(const Scenario& sc, const ModelSnapshot& s) {
  const double m_v = sc.vehicle.mass_kg;
  Momentum m;
  m.linear_kgmps = s.parafoil_mass_kg * s.canopy_vel_ned + m_v * s.vehicle_vel_ned;
  m.angular_kgm2ps = s.parafoil_mass_kg * s.canopy_pos_ned.cross(s.canopy_vel_ned) +
                     s.R_np * s.parafoil_inertia_kgm2.cwiseProduct(s.omega_p_radps) +
                     m_v * s.vehicle_pos_ned.cross(s.vehicle_vel_ned) +
                     s.R_nv * sc.vehicle.inertia_kgm2.cwiseProduct(s.vehicle_rates_body_radps);
  return m;
}

// Asserts that linear and angular momentum (with `extra`'s, e.g. the air's impulse) stay at every
// sample as at the first: to 1e-7 of |P| and of |P| at the lever of the system's size.
inline void expectMomentumKept(const Scenario& sc, const SimulationResult& r,
                               const std::function<Momentum(const ModelSnapshot&)>& extra = nullptr) {
  const auto total = [&](const ModelSnapshot& s) {
    Momentum m = momentumOf(sc, s);
    if (extra) {
      const Momentum e = extra(s);
      m.linear_kgmps += e.linear_kgmps;
      m.angular_kgm2ps += e.angular_kgm2ps;
    }
    return m;
  };
  const Momentum m0 = total(r.samples.front());
  const double p_scale = m0.linear_kgmps.norm();
  const double h_scale = p_scale * (sc.parafoil.line_length_m + sc.vehicle.confluence_to_cg_m) + m0.angular_kgm2ps.norm();
  for (const ModelSnapshot& s : r.samples) {
    const Momentum m = total(s);
    EXPECT_NEAR((m.linear_kgmps - m0.linear_kgmps).norm(), 0.0, 1e-7 * p_scale) << "t = " << s.t_s;
    EXPECT_NEAR((m.angular_kgm2ps - m0.angular_kgm2ps).norm(), 0.0, 1e-7 * h_scale) << "t = " << s.t_s;
  }
}

inline StateVector derivativesAt(const Scenario& sc, double t_s, const StateVector& x, ModelSnapshot* snap = nullptr) {
  const PdsModel model(sc);
  const StagingInputs st{&sc.schedule};
  StateVector xdot = StateVector::Zero();  // with rigid lines the model writes kRigidSize values
  model.derivatives(t_s, x.data(), st, xdot.data());
  if (snap) *snap = model.snapshot(t_s, x.data(), st);
  return xdot;
}

// joint.yaw_torsion_m: with riser torsion kappa_m added to sc, at state x the model must move
// exactly as with a plain yaw spring k + kappa T sin(psi) / psi at the tension T it reports, and
// the torsion restores (the twist's acceleration is lower than without it). Returns T.
inline double expectTorsionIsTheYawSpringOfTheTension(const Scenario& sc, double kappa_m, double t_s, const StateVector& x) {
  Scenario torsion = sc;
  torsion.joint.yaw_torsion_m = kappa_m;
  ModelSnapshot s;
  const StateVector with = derivativesAt(torsion, t_s, x, &s);
  const double T = lineTension_n(s), psi = x(State::kRelYaw);
  Scenario spring = sc;
  spring.joint.yaw_stiffness_nm_per_rad += kappa_m * T * std::sin(psi) / psi;
  const StateVector as_spring = derivativesAt(spring, t_s, x);
  for (int i = 0; i < State::kSize; ++i)
    EXPECT_NEAR(with(i), as_spring(i), 1e-9 * (1.0 + std::abs(as_spring(i)))) << stateName(i);
  EXPECT_LT(with(State::kRelYawRate), derivativesAt(sc, t_s, x)(State::kRelYawRate) - 1e-3);
  return T;
}

// The scenario is refused, by a message naming every fragment.
inline void expectRefused(const Scenario& s, const std::vector<std::string>& fragments) {
  try {
    validateScenario(s);
    ADD_FAILURE() << fragments.front() << ": the scenario was accepted";
  } catch (const pds::InputError& e) {
    for (const std::string& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}
}  // namespace pds::test
