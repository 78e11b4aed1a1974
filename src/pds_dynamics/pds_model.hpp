// The 8-DOF parafoil-vehicle model (the study's PDS): two rigid bodies joined at the confluence
// point, the parafoil free in 6 DOF, the vehicle free in yaw and pitch relative to it; with elastic
// lines (scenario key lines) the lines' stretch, with joint.vehicle_roll the vehicle's roll relative
// to the lines. Equations of motion by Kane's method on the generalized speeds (v_C, omega_P, rel yaw
// rate, rel pitch rate[, stretch rate][, rel roll rate]).
// The right-hand side is a pure function of time, state and the realised stage schedule.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "pds_aero/aero_table.hpp"
#include "pds_dynamics/effect.hpp"
#include "pds_dynamics/environment.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_dynamics/state_layout.hpp"

namespace pds::dynamics {

using StateVector = Eigen::Matrix<double, State::kSize, 1>;

// Everything the outputs need at one instant, computed with the same physics as the derivatives.
struct ModelSnapshot {
  double t_s = 0.0;
  int stage = -1;
  double area_m2 = 0.0;
  double rho_kgpm3 = 0.0;
  double parafoil_mass_kg = 0.0;  // structure + enclosed air
  Eigen::Vector3d parafoil_inertia_kgm2;  // about its CG, parafoil body axes (diagonal)
  double added_mass_kg = 0.0;     // from effects
  // parafoil.apparent_mass_tensor and the apparent_mass effect: Lissaman & Brown's terms, scaled
  // (apparent_mass.hpp), parafoil body axes
  Eigen::Vector3d apparent_mass_kg = Eigen::Vector3d::Zero(), apparent_inertia_kgm2 = Eigen::Vector3d::Zero();
  // Parafoil
  Eigen::Matrix3d R_np;            // parafoil body -> NED
  Eigen::Vector3d canopy_pos_ned;  // quarter chord
  Eigen::Vector3d canopy_vel_ned;
  Eigen::Vector3d omega_p_radps;
  double alpha_rad = 0.0, beta_rad = 0.0, airspeed_mps = 0.0, q_pa = 0.0;
  aero::AeroCoefficients coeffs;   // after effects
  bool aero_out_of_range = false;  // alpha outside the table's breakpoints
  double cm_conf = 0.0;
  // Confluence point
  Eigen::Vector3d confluence_pos_ned, confluence_vel_ned;
  // Vehicle
  Eigen::Matrix3d R_nv;  // vehicle body -> NED
  Eigen::Vector3d vehicle_pos_ned, vehicle_vel_ned, vehicle_acc_ned;
  Eigen::Vector3d vehicle_specific_force_body;  // accelerometer, body axes
  Eigen::Vector3d vehicle_rates_body_radps;
  double vehicle_alpha_rad = 0.0;
  double vehicle_drag_area_m2 = 0.0;
  double rel_yaw_rad = 0.0, rel_pitch_rad = 0.0;
  double line_stretch_m = 0.0;  // elastic lines: the canopy's distance beyond line_length_m
  double rel_roll_rad = 0.0;    // joint.vehicle_roll: the vehicle's roll relative to the lines
  Eigen::Vector3d wind_ned_mps;         // true wind at the vehicle
  Eigen::Vector3d sensed_wind_ned_mps;  // what the air data system reports
  Eigen::Vector3d line_force_ned;       // force the lines exert on the vehicle at the confluence point
};

struct StagingInputs {
  const staging::StageSchedule* realised = nullptr;  // stages fired so far, with their fire times
};

class PdsModel {
 public:
  PdsModel(const Scenario& scenario, EffectList effects = {});

  void derivatives(double t_s, const double* x, const StagingInputs& st, double* xdot) const;
  ModelSnapshot snapshot(double t_s, const double* x, const StagingInputs& st) const;

  // The state the scenario's initial conditions imply: the vehicle's attitude and velocity as
  // given, the parafoil placed above it along the line axis with the rigging and hanging angles.
  StateVector initialState() const;
  // How many of the state's values are integrated: State::kRigidSize for the 8-DOF model, through
  // the stretch with elastic lines, all with the vehicle's roll.
  int stateSize() const {
    return scenario_.joint.vehicle_roll ? State::kSize : scenario_.lines.elastic() ? State::kRelRoll : State::kRigidSize;
  }

  const Scenario& scenario() const { return scenario_; }
  const EffectList& effects() const { return effects_; }
  // Moves one value of the aero table (forward sensitivities perturb the table in place).
  void setTableValue(const aero::TableEntry& e, double v) { scenario_.aero.setValue(e, v); }

 private:
  void compute(double t_s, const double* x, const StagingInputs& st, double* xdot, ModelSnapshot* snap) const;
  Scenario scenario_;
  EffectList effects_;
  Environment environment_;
  Eigen::Matrix3d R_pl_;          // line frame -> parafoil body (rigging angle)
  Eigen::Matrix3d R_hv_;          // vehicle body -> hang frame (hanging angle)
  Eigen::Matrix3d vehicle_inertia_h_;  // vehicle inertia about its CG, hang-frame axes
  Eigen::Vector3d line_axis_p_;   // unit, confluence point -> canopy, parafoil axes
  Eigen::Vector3d s_p_;           // confluence point -> parafoil CG (quarter chord), parafoil axes, lines unstretched
  Eigen::Vector3d d_h_;           // confluence point -> vehicle CG, hang-frame axes
  Eigen::Matrix3d lever_arm_sq_p_;           // [s_p]x^T [s_p]x: the parafoil CG's lever, per kg
  Eigen::Matrix3d vehicle_inertia_hinge_h_;  // vehicle inertia about the confluence point, hang axes
  double apparent_mass_scale_ = 0.0;  // apparentMassTensorScale(): the switch and the effects, fixed per run
};

// Rotation about a body axis by angle (right-handed), as the matrix whose columns are the
// rotated frame's axes expressed in the original frame.
Eigen::Matrix3d rotX(double a);
Eigen::Matrix3d rotY(double a);
Eigen::Matrix3d rotZ(double a);
// The hang frame's axes in the line frame: the vehicle's yaw about the line axis, then its pitch,
// then its roll (0 while joint.vehicle_roll is off): Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d linesFromHang(double rel_yaw, double rel_pitch, double rel_roll);
// Aerospace Z-Y-X Euler angles (yaw, pitch, roll) of a body->NED rotation, and back.
Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& R_nb);  // (roll, pitch, yaw)
Eigen::Matrix3d rotationFromEulerZyx(double roll, double pitch, double yaw);

}  // namespace pds::dynamics
