// The foreign truth model: an independent planar model of the parafoil-vehicle system that writes
// drop records for the mismatch bench (issue 15, section 1). It shares no code and no equation
// with src/pds_dynamics: two rigid bodies in the vertical plane of flight (canopy with its lines,
// and the vehicle), each free in x, z and pitch, joined at the confluence point by an elastic,
// damped riser (a translational spring-damper between the two bodies' confluence points and a
// torsional one between their pitch angles), smooth aerodynamics (Chebyshev series in alpha), a
// Knacke-style fill (diameter linear in time), its own enclosed-air law, wind varying with altitude,
// and sensors with noise, bias and a time skew. Frames: x along the flight azimuth, z down.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pds_foreign {

struct Stage {
  double start_s, area_m2, inflate_s;
};

// Effects, each in its own physical form (not pds's parametrisation). Zero/neutral = absent.
struct Effects {
  double stage1_lift_factor = 1.0;      // C_L x factor through stage 1, smooth window (logistic edges)
  double stage2_drag_peak = 0.0;        // C_D + peak sin^2(pi s) over the first drag_bump_s of stage 2
  double drag_bump_s = 4.0;
  double line_twist_deg = 0.0;          // relative-yaw oscillation from initial line twist
  double twist_period_s = 6.0, twist_decay_s = 12.0;
  double side_drag_ratio = 3.0;         // vehicle cross-flow drag: CdS (|cos psi|^3 + ratio |sin psi|^3)
  double normal_added_mass_factor = 0.0;  // x Lissaman-Brown normal apparent mass of the canopy
  double fill_delay_s = 0.0;            // each stage's fill starts this late (dead time)
  double fads_wind_bias_mps = 0.0;      // recorded wind bias along the azimuth above a vehicle alpha
  double fads_alpha_deg = 70.0;
  double rotational_damping = 0.0;      // extra canopy moment -k rho S c^3 |q| q
  double cm_shift = 0.0;                // unmodelled: canopy C_m + shift from stage cm_shift_stage on
  int cm_shift_stage = 3;
};

struct Params {
  // What the record's metadata says (nominal) and what the model flies (shifted within uncertainty).
  double vehicle_mass_kg = 7250.0 * 1.025;
  double vehicle_iyy_kgm2 = 42000.0 * 0.94;
  double vehicle_drag_area_m2 = 14.0 * 1.05;
  double confluence_to_cg_m = 3.2 * 0.97;
  double canopy_mass_kg = 300.0 * 1.04;
  double final_area_m2 = 508.0;
  double span_m = 43.05;
  double chord_m = 11.8;
  double line_length_m = 28.0 * 1.01;
  double rigging_deg = 9.6;
  double hanging_deg = 5.0;
  double thickness_ratio = 0.12;          // canopy t/c for the enclosed volume
  double canopy_cm_q = -0.8;              // baseline pitch damping, per rad of q c / (2 V)
  double riser_stiffness_npm = 4.0e6;     // translational, between the two confluence points
  double riser_damping_nspm = 6.0e4;
  double riser_pitch_stiffness = 1.6e5;   // N m / rad, vehicle pitch relative to the lines
  double riser_pitch_damping = 3.0e4;     // N m s / rad
  double gravity_mps2 = 9.80665;
  // wind along the azimuth (m/s, + = tail wind along x): w(h) = wind0 + wind_shear * (h - h0)
  double wind0_mps = 1.5, wind_shear_per_s = 0.0012, wind_ref_alt_m = 5566.5;
  // switches for the invariant tests
  bool aero = true, gravity = true, damping = true;
  std::vector<Stage> stages;
  Effects effects;
};

struct Initial {
  double time_s = 0.0;
  double alt_m = 5566.5;
  double v_horizontal_mps = 7.37, v_down_mps = 46.39;
  double vehicle_pitch_deg = 2.5;
  double azimuth_deg = 57.6;
  double canopy_pitch_offset_deg = 0.0;  // lines pitched off the riser's rest (loads the torsional riser)
};

// One truth sample (both bodies) and what the sensors would have seen.
struct Sample {
  double t;
  std::array<double, 12> y;  // xP zP uP wP thP qP xV zV uV wV thV qV (NED-plane, z down)
  double canopy_alpha_rad, vehicle_alpha_rad, area_m2, rel_yaw_rad, rel_yaw_rate;
  double ax_body, az_body;   // vehicle specific force along its pitch-plane body axes
  double wind_mps;           // wind flown at the vehicle
  double rho;
};

struct Run {
  std::vector<Sample> samples;
  double settled_alpha_deg = 0.0;          // mean canopy alpha over the last 10 s
  double settled_vehicle_alpha_deg = 0.0;  // mean vehicle alpha over the last 10 s
};

// Simulates from init over duration_s, samples at rate_hz at times t0 + k/rate + skew_s.
Run simulate(const Params& p, const Initial& init, double duration_s, double rate_hz, double skew_s = 0.0);

// Pieces the tests check.
double rhoUs1976(double alt_m);
double areaAt(const Params& p, double t);
struct Coeffs { double cl, cd, cm; };
Coeffs canopyCoeffs(double alpha_rad);
double energyJ(const Params& p, const std::array<double, 12>& y);

}  // namespace pds_foreign
