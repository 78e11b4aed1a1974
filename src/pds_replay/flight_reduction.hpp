// The study's reduction of flight data to parafoil aerodynamics (Wright 2000 X-38 deployment
// study, "Analyzing Flight Data"), applied to a drop record (spec drop-record.md). Radians and SI
// inside; degrees appear only in the record's columns and metadata.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pds_replay/drop_record.hpp"
#include "pds_replay/smoothing_derivative.hpp"

namespace pds::replay {

// Which horizontal velocity enters gamma, V_r, the heading and hence everything downstream.
enum class HorizontalVelocitySource {
  kWindCorrectedWhereAvailable,  // vel - wind where the FADS wind is known, ground velocity elsewhere
  kWindCorrectedOnly,            // NaN where the wind is unknown
  kGroundOnly,                   // ignore the wind (Vh_nowind)
};

// Which pitch angle enters the parafoil alpha (study: parafoil alpha = -gamma + pitch - rigging - hanging).
enum class ParafoilPitchSource {
  // The true parafoil pitch (parafoil_attitude.hpp): the study's own correction for a vehicle that yaws
  // relative to its parafoil. NaN where the horizontal air velocity has no heading.
  kTrueParafoilPitch,
  // The recorded vehicle pitch, the study's alpha formula as written; up to tens of degrees off under
  // a large relative yaw (a vehicle roll then shows as parafoil pitch).
  kVehiclePitch,
  // The line axis (parafoil_attitude.hpp: lineAxisPitch_rad) in place of the vehicle pitch less the
  // hanging angle: the true-pitch correction with the hanging tilt turned with the relative yaw.
  kLineAxisPitch,
};

// What a sample without a complete FADS wind estimate gets (a gap: a run of such samples).
enum class WindGapPolicy {
  // Linear between the complete samples either side of the gap; before the first and after the last
  // complete sample, that sample held. Each gap is listed in FlightReduction::wind_gaps.
  kInterpolate,
  // No fill: the sample uses the ground velocity, so the frame switches sample by sample across a
  // ragged gap (spikes in gamma, C_L and C_D).
  kGroundVelocity,
};

// The options' names on command lines and in reports.
inline const char* name(ParafoilPitchSource s) {
  return s == ParafoilPitchSource::kTrueParafoilPitch ? "true_parafoil_pitch"
         : s == ParafoilPitchSource::kLineAxisPitch   ? "line_axis_pitch"
                                                      : "vehicle_pitch";
}
inline const char* name(WindGapPolicy p) { return p == WindGapPolicy::kInterpolate ? "interpolate" : "ground_velocity"; }
inline constexpr ParafoilPitchSource kParafoilPitchSources[] = {
    ParafoilPitchSource::kVehiclePitch, ParafoilPitchSource::kTrueParafoilPitch, ParafoilPitchSource::kLineAxisPitch};
// The source of that name (name(s) == n); nullopt for any other name.
inline std::optional<ParafoilPitchSource> parafoilPitchByName(const std::string& n) {
  for (const ParafoilPitchSource s : kParafoilPitchSources)
    if (n == name(s)) return s;
  return std::nullopt;
}

inline constexpr double kDefaultWindUnreliableAlpha_rad = 30.0 * 3.14159265358979323846 / 180.0;
// Below this S' the coefficients are NaN: before stage 1 there is no canopy, and in the first instant
// of the ramp the ratio force / (q S') measures the ramp's start, not the canopy.
inline constexpr double kDefaultMinArea_m2 = 1.0;

struct FlightReductionOptions {
  // M of the study's equations: the mass the measured acceleration is applied to. Required (> 0);
  // whether the enclosed air mass belongs in it is a model choice left to the caller.
  double total_mass_kg = 0.0;
  HorizontalVelocitySource velocity_source = HorizontalVelocitySource::kWindCorrectedWhereAvailable;
  double smoothing_window_s = kDefaultSmoothingWindow_s;
  int smoothing_order = kDefaultSmoothingOrder;
  double initial_area_m2 = 0.0;  // S' before stage 1
  double min_area_m2 = kDefaultMinArea_m2;
  // Report the parafoil's own C_D (system C_D less the vehicle's CD*S / S') rather than the system's.
  bool subtract_vehicle_drag = true;
  // The FADS cannot measure wind above this vehicle angle of attack.
  double wind_unreliable_alpha_rad = kDefaultWindUnreliableAlpha_rad;
  // The study's corrected attitude ("greatly increased the accuracy in which the flight profile was
  // represented"); the literal formula is kVehiclePitch (doc/tools.md, "Reduction").
  ParafoilPitchSource parafoil_pitch = ParafoilPitchSource::kTrueParafoilPitch;
  WindGapPolicy wind_gaps = WindGapPolicy::kInterpolate;
};

// A run of samples [first, last] without a complete wind estimate, filled by WindGapPolicy::kInterpolate.
struct WindGap {
  std::size_t first = 0, last = 0;  // sample indices, inclusive
  double start_s = 0.0, end_s = 0.0;  // time_s of the first and last sample of the gap
  bool held = false;  // before the first or after the last complete sample: a held value, not interpolated
};

// One entry per record sample; NaN where an input was missing or a quantity is undefined.
struct FlightReduction {
  std::vector<double> time_s;
  std::vector<double> Vz_mps;         // -vel_d, positive up
  std::vector<double> Vh_mps;         // |(vel_n - wind_n, vel_e - wind_e)|, NaN where wind is missing (after gap filling)
  std::vector<double> Vh_nowind_mps;  // |(vel_n, vel_e)|
  std::vector<double> gamma_rad;      // atan2(Vz, Vh of velocity_source), negative descending
  std::vector<double> V_r_mps;        // sqrt(Vz^2 + Vh^2), same Vh as gamma
  std::vector<double> gamma_smooth_rad, V_r_smooth_mps;  // smoothed; they enter q and the coefficients
  std::vector<double> dgamma_dt_radps, dVr_dt_mps2;      // smoothing derivatives
  std::vector<double> rho_kgpm3;                         // from the column, else the metadata table, else US1976(alt_m)
  std::vector<double> q_pa;                              // 0.5 rho V_r^2 with the smoothed V_r
  std::vector<double> area_m2;                           // S'
  std::vector<double> CL, CD;     // CD is the parafoil's when subtract_vehicle_drag, else the system's
  std::vector<double> CD_system;  // the study's C_D of the whole system
  std::vector<double> alpha_vehicle_rad;   // -gamma + vehicle pitch
  std::vector<double> alpha_parafoil_rad;  // from options.parafoil_pitch
  std::vector<double> alpha_parafoil_vehicle_pitch_rad;  // the study's formula as written, for comparison
  std::vector<double> true_parafoil_pitch_rad;  // see parafoil_attitude.hpp
  std::vector<double> body_z_tilt_rad;          // the study's formula taken literally, for comparison
  std::vector<double> relative_yaw_rad;         // vehicle yaw - heading of the horizontal velocity
  std::vector<bool> wind_used;                  // the horizontal velocity of this sample is wind-corrected
  std::vector<bool> wind_filled;                // its wind was interpolated or held across a gap (wind_gaps)
  std::vector<bool> wind_unreliable;            // |alpha_vehicle| > wind_unreliable_alpha_rad; false where alpha is NaN
  std::vector<int> stage_index;                 // 0-based stage in progress, -1 before stage 1

  std::vector<WindGap> wind_gaps;  // in time order; empty unless options.wind_gaps is kInterpolate

  // Optional columns the reduction would use but the record lacks, and what was done instead.
  std::vector<std::string> missing_columns;
  std::vector<std::string> notes;

  std::size_t size() const { return time_s.size(); }
};

// Throws std::invalid_argument for options out of range (total_mass_kg not > 0, bad smoothing).
FlightReduction reduceFlight(const DropRecord& record, const FlightReductionOptions& options);
// The same into `out`, reusing its storage (one model record after another).
void reduceFlight(const DropRecord& record, const FlightReductionOptions& options, FlightReduction& out);

// Vehicle plus parafoil (canopy and lines) mass, without enclosed or apparent air mass.
double vehicleAndParafoilMass_kg(const DropRecordMeta& meta);

}  // namespace pds::replay
