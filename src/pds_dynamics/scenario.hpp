// A deployment scenario: everything a simulated drop needs, in SI units, checked once at load.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pds_aero/aero_table.hpp"
#include "pds_aero/piecewise_linear_table.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::dynamics {

// The vehicle's aerodynamics against its own angle of attack (scenario key vehicle.aero), at its
// CG: C_D S, C_L S (lift normal to its air velocity, in its x-z plane) and C_m S l (nose-up), each
// linear between breakpoints and held beyond the ends.
struct VehicleAero {
  aero::PiecewiseLinearTable drag_area_m2, lift_area_m2, pitch_moment_m3;
};

struct VehicleParams {
  double mass_kg = 7250.0;
  Eigen::Vector3d inertia_kgm2{9500.0, 42000.0, 45000.0};  // Ixx, Iyy, Izz about the CG, body axes
  double drag_area_m2 = 14.0;                              // CD*S at zero relative yaw
  double confluence_to_cg_m = 3.2;
  double hanging_angle_rad = 5.0 * M_PI / 180.0;  // vehicle body pitched up from the line axis
  std::optional<VehicleAero> aero;  // when given, its drag area replaces drag_area_m2
  // The vehicle's weathercock in yaw (scenario keys vehicle.yaw_moment_m3_per_rad, C_n_beta S l, and
  // vehicle.yaw_damping_m4, -C_n_r S l^2 / 2), the body-axis yawing moment of Etkin & Reid (Dynamics
  // of Flight, ch. 4): N = q (C_n_beta S l) beta - q (-C_n_r S l^2 / 2) r / V, beta = asin(v / V) of
  // the vehicle's air velocity in its body axes, r its yaw rate. 0: none.
  double yaw_moment_m3_per_rad = 0.0;
  double yaw_damping_m4 = 0.0;
};

struct ParafoilParams {
  double structural_mass_kg = 300.0;  // canopy and lines, without enclosed air
  double final_area_m2 = 508.0;
  double span_m = 43.05;
  double chord_m = 11.8;
  double line_length_m = 28.0;                    // confluence point to the quarter chord
  double rigging_angle_rad = 9.6 * M_PI / 180.0;  // chord pitched nose-down from the line normal
  // Enclosed air volume per unit inflated area (m^3/m^2): a ram-air canopy encloses about
  // 0.09 c^2 b (Lissaman & Brown, AIAA-93-1236), so volume/area = 0.09 c. Staging opens cells
  // along the span, so the volume grows with the inflated area.
  double enclosed_volume_per_area_m = 0.09 * 11.8;
  // The air entering the inflating canopy is set in motion: the variable-mass force -dm/dt (v - wind)
  // and the growing inertia's -dI/dt omega (canopy_mass.hpp). Off by default: with it the shipped
  // table flies the default drop to the high trim (doc/enclosed_air.md).
  bool enclosed_air_momentum = false;
  // The air around the canopy set in motion as Lissaman and Brown's apparent-mass and -inertia
  // tensor (apparent_mass.hpp), with Kirchhoff's forces and moments. Off by default (doc/apparent_mass.md).
  bool apparent_mass_tensor = false;
  double thickness_ratio = 0.15;  // t/c of the canopy's section (Lissaman & Brown's t*)
  double arc_ratio = 0.1;         // arc height / span of the canopy's spanwise curve (a*)
  // A table fitted to (or measured in) steady flight already holds the steady potential-flow
  // moment -u x (M_a u) (Munk's): true leaves it out of Kirchhoff's moment, so in a steady glide the
  // tensor adds nothing and the trims stay the table's. false: the whole of Kirchhoff's equations.
  bool table_includes_munk_moment = true;
};

// Lateral and damping derivatives a 6-DOF canopy needs to be stable (per rad, rates
// nondimensionalised by b/2V for roll/yaw and c/2V for pitch).
struct CanopyDerivatives {
  double CY_beta = -0.5;
  double Cl_beta = -0.1;
  double Cl_p = -0.5;
  double Cn_beta = 0.05;
  double Cn_r = -0.1;
  double Cm_q = -1.0;
};

// The vehicle's 2-DOF hinge at the confluence point: torsional stiffness and damping of the risers.
struct JointParams {
  double pitch_stiffness_nm_per_rad = 2.0e5;
  double pitch_damping_nms_per_rad = 4.0e4;
  double yaw_stiffness_nm_per_rad = 2.0e3;
  double yaw_damping_nms_per_rad = 4.0e3;
  // Riser torsion (joint.yaw_torsion_m): twisted lines restore as a bifilar suspension does,
  // -T (r1 r2 / L) sin(psi) for lines of length L spread r1 and r2 at their two ends (L >> r), T the
  // line tension; nothing while the lines are slack. The value is r1 r2 / L [m]; 0: none.
  double yaw_torsion_m = 0.0;
  // The vehicle's roll relative to the lines (joint.vehicle_roll), after yaw and pitch: the DOF the
  // study names as a limit of its PDS. Off: the roll is locked (the 8-DOF model). On, the risers
  // hold it with this stiffness and damping (0: only the pendulum of the vehicle's weight).
  bool vehicle_roll = false;
  double roll_stiffness_nm_per_rad = 0.0;
  double roll_damping_nms_per_rad = 0.0;
};

// The lines' axial elasticity (scenario key lines): the canopy's distance from the confluence point
// becomes a degree of freedom, held by a spring and damper that can only pull. Tension
// T = k s + c s-dot while the lines are stretched (s > 0) and pulling, else 0: the lines go slack.
// The lines stay stiff in bending. stiffness 0: rigid lines (the 8-DOF model, no stretch state).
struct LineParams {
  double stiffness_n_per_m = 0.0;   // all lines together, EA / L
  double damping_ns_per_m = 0.0;
  bool elastic() const { return stiffness_n_per_m > 0.0; }
};

struct WindProfile {
  double steady_n_mps = 0.0;
  double steady_e_mps = 0.0;
  // Added to the steady wind, linearly interpolated in altitude, held beyond the ends.
  std::vector<double> alt_m, n_mps, e_mps;
};

struct AtmosphereSpec {
  enum class Model { kUs1976, kTable } model = Model::kUs1976;
  std::vector<double> alt_m, rho_kgpm3;
};

// The vehicle's state at release_time_s, as a drop record gives it (aerospace conventions).
struct InitialConditions {
  double alt_m = 5500.0;
  Eigen::Vector3d vel_ned_mps{0.0, 0.0, 45.0};
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;  // vehicle Z-Y-X Euler angles
  Eigen::Vector3d body_rates_radps = Eigen::Vector3d::Zero();  // vehicle p, q, r
  // The lines' state at release, vehicle relative to the parafoil: a record cannot tell it (its
  // relative yaw needs a horizontal air velocity), so a flight's scenario keeps the model's.
  double rel_yaw_rad = 0.0;         // line twist
  double rel_yaw_rate_radps = 0.0;  // the twist unwinding
  double rel_pitch_rad = 0.0;       // vehicle CG off the line axis
  double rel_roll_rad = 0.0;        // with joint.vehicle_roll
  // With elastic lines: the canopy moving away from the confluence point along the lines, the lines
  // unstretched (a snatch as they come taut). 0 with rigid lines.
  double line_stretch_rate_mps = 0.0;
};

struct IntegratorSettings {
  enum class Method { kAdams, kBdf } method = Method::kAdams;
  double rel_tol = 1e-7;
  double abs_tol = 1e-7;
  double max_step_s = 0.0;  // 0: no limit
  long max_steps_per_output = 20000;
};

// An effect switched on in the scenario (`effects:`), by registered identifier and parameters.
struct EffectSpec {
  std::string id;
  std::vector<std::pair<std::string, double>> params;

  // The value given for `name`, if any (otherwise the effect's default applies).
  std::optional<double> given(const std::string& name) const {
    for (const auto& [n, v] : params)
      if (n == name) return v;
    return std::nullopt;
  }
  // Gives `name` the value `value`, replacing the one given before.
  void set(const std::string& name, double value) {
    for (auto& [n, v] : params)
      if (n == name) {
        v = value;
        return;
      }
    params.emplace_back(name, value);
  }
};

struct Scenario {
  std::string name = "v132";
  std::string source;  // file it came from, for messages
  double release_time_s = 0.0;
  double duration_s = 120.0;
  double output_rate_hz = 50.0;
  double gravity_mps2 = 9.80665;
  VehicleParams vehicle;
  ParafoilParams parafoil;
  CanopyDerivatives derivatives;
  JointParams joint;
  LineParams lines;
  WindProfile wind;
  AtmosphereSpec atmosphere;
  aero::AeroTable aero;
  staging::StageSchedule schedule;
  InitialConditions initial;
  IntegratorSettings integrator;
  std::vector<EffectSpec> effects;
  // Trims of the table are reported over this range.
  double trim_search_lo_rad = -20.0 * M_PI / 180.0;
  double trim_search_hi_rad = 100.0 * M_PI / 180.0;
  // The low and the high trim are told apart at this parafoil alpha.
  double trim_split_alpha_rad = 25.0 * M_PI / 180.0;
};

// Loads a scenario YAML (format pds-scenario/1). A scenario may name a `base:` scenario file
// (relative to itself) and override any part of it; the aero table is a file named by
// `aero.table`, relative to the scenario that names it. Every problem is a pds::InputError
// naming the file and key.
Scenario loadScenario(const std::filesystem::path& path);
// Applies a YAML overlay (same keys as a scenario) on top of `base`.
void applyScenarioOverlay(Scenario& base, const std::filesystem::path& overlay_path);
// Throws pds::InputError when the scenario cannot be simulated.
void validateScenario(const Scenario& s);
// One entry of a scenario's `effects:` list as the loader reads it, in the stream's precision. With
// `add` the entry is a further instance beside one of the same kind the scenario may have (an
// overlay of found effects); without it such an instance takes the entry's parameter values.
void writeEffectEntry(std::ostream& o, const EffectSpec& e, bool add);

}  // namespace pds::dynamics
