#include "pds_replay/flight_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pds_common/linear_interpolation.hpp"
#include "pds_common/readable_number.hpp"
#include "pds_common/us1976_atmosphere.hpp"
#include "pds_replay/parafoil_attitude.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::replay {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
// Below this horizontal speed the velocity has no usable heading (relative yaw, true pitch are NaN).
constexpr double kMinHeadingSpeed_mps = 1e-3;

double radians(double deg) { return deg * kRadPerDeg; }

// Linear interpolation in the metadata's density table; NaN outside it (no extrapolation).
double tableDensity(const AtmosphereTable& table, double alt_m) {
  return interpolateLinear(table.alt_m, table.rho_kgpm3, alt_m, OutsideTable::kNaN);
}

double us1976Density(double alt_m) {
  if (!std::isfinite(alt_m)) return kNaN;
  try {
    return pds::us1976(alt_m).density_kgpm3;
  } catch (const std::out_of_range&) {
    return kNaN;
  }
}

// Spec: density from the rho_kgpm3 column where measured, else the metadata's atmosphere.
double densityAt(const DropRecord& r, std::size_t i) {
  if (r.has(r.rho_kgpm3) && std::isfinite(r.rho_kgpm3[i])) return r.rho_kgpm3[i];
  if (r.meta.atmosphere_model == "table") return tableDensity(r.meta.atmosphere_table, r.alt_m[i]);
  return us1976Density(r.alt_m[i]);
}

void checkOptions(const FlightReductionOptions& o) {
  if (!(o.total_mass_kg > 0.0) || !std::isfinite(o.total_mass_kg))
    throw std::invalid_argument("reduceFlight: options.total_mass_kg must be a finite mass > 0");
  if (!(o.initial_area_m2 >= 0.0) || !(o.min_area_m2 >= 0.0))
    throw std::invalid_argument("reduceFlight: initial_area_m2 and min_area_m2 must be >= 0");
  if (!std::isfinite(o.wind_unreliable_alpha_rad))
    throw std::invalid_argument("reduceFlight: wind_unreliable_alpha_rad must be finite");
}

void resize(FlightReduction& f, std::size_t n) {
  f.missing_columns.clear();
  f.notes.clear();
  for (auto* v : {&f.time_s, &f.Vz_mps, &f.Vh_mps, &f.Vh_nowind_mps, &f.gamma_rad, &f.V_r_mps, &f.rho_kgpm3, &f.q_pa,
                  &f.area_m2, &f.CL, &f.CD, &f.CD_system, &f.alpha_vehicle_rad, &f.alpha_parafoil_rad,
                  &f.alpha_parafoil_vehicle_pitch_rad, &f.true_parafoil_pitch_rad, &f.body_z_tilt_rad,
                  &f.relative_yaw_rad})
    v->assign(n, kNaN);
  f.wind_used.assign(n, false);
  f.wind_filled.assign(n, false);
  f.wind_gaps.clear();
  f.wind_unreliable.assign(n, false);
  f.stage_index.assign(n, -1);
}

void reportMissingColumns(const DropRecord& r, const FlightReductionOptions& o, bool has_wind, FlightReduction& f) {
  if (!r.has(r.wind_n_mps)) f.missing_columns.emplace_back("wind_n_mps");
  if (!r.has(r.wind_e_mps)) f.missing_columns.emplace_back("wind_e_mps");
  if (!has_wind && o.velocity_source != HorizontalVelocitySource::kGroundOnly) {
    f.notes.emplace_back(o.velocity_source == HorizontalVelocitySource::kWindCorrectedOnly
                             ? "no wind columns: Vh and everything derived from it is NaN"
                             : "no wind columns: Vh is NaN; gamma, V_r and the coefficients use the ground velocity");
  }
  if (!r.has(r.rho_kgpm3)) {
    f.missing_columns.emplace_back("rho_kgpm3");
    f.notes.emplace_back(r.meta.atmosphere_model == "table" ? "no rho_kgpm3 column: density from the metadata table"
                                                            : "no rho_kgpm3 column: density from US1976 at alt_m");
  }
}

struct AirVelocity {
  double n_mps, e_mps;
};

// The wind the reduction uses, per sample: the record's where both components are measured; across a
// gap (WindGapPolicy::kInterpolate) linear between the complete samples either side, or the nearest
// complete sample held before the first and after the last. Records the gaps in f.
struct WindSeries {
  std::vector<double> n_mps, e_mps;
};

WindSeries windSeries(const DropRecord& r, const FlightReductionOptions& o, bool has_wind, FlightReduction& f) {
  const std::size_t n = r.size();
  WindSeries w{std::vector<double>(n, kNaN), std::vector<double>(n, kNaN)};
  if (!has_wind) return w;
  std::size_t complete = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(r.wind_n_mps[i]) && std::isfinite(r.wind_e_mps[i])) {
      w.n_mps[i] = r.wind_n_mps[i];
      w.e_mps[i] = r.wind_e_mps[i];
      ++complete;
    }
  if (o.wind_gaps != WindGapPolicy::kInterpolate || complete == 0 || complete == n) return w;
  const WindSeries measured = w;
  for (std::size_t i = 0; i < n;) {
    if (std::isfinite(measured.n_mps[i])) {
      ++i;
      continue;
    }
    WindGap gap;
    gap.first = i;
    while (i < n && !std::isfinite(measured.n_mps[i])) ++i;
    gap.last = i - 1;
    gap.start_s = r.time_s[gap.first];
    gap.end_s = r.time_s[gap.last];
    gap.held = gap.first == 0 || i == n;
    const std::size_t held_from = gap.first == 0 ? i : gap.first - 1;
    for (std::size_t k = gap.first; k <= gap.last; ++k) {
      if (gap.held) {
        w.n_mps[k] = measured.n_mps[held_from];
        w.e_mps[k] = measured.e_mps[held_from];
      } else {
        w.n_mps[k] = interpolateFinite(r.time_s, measured.n_mps, r.time_s[k], 0.0);
        w.e_mps[k] = interpolateFinite(r.time_s, measured.e_mps, r.time_s[k], 0.0);
      }
      f.wind_filled[k] = true;
    }
    f.wind_gaps.push_back(gap);
  }
  return w;
}

// One note for the interpolated gaps, one per held end: how many, how long, where.
void noteWindGaps(FlightReduction& f) {
  std::size_t interpolated = 0, samples = 0;
  const WindGap* longest = nullptr;
  for (const WindGap& g : f.wind_gaps) {
    if (g.held) continue;
    ++interpolated;
    samples += g.last - g.first + 1;
    if (!longest || g.end_s - g.start_s > longest->end_s - longest->start_s) longest = &g;
  }
  if (interpolated > 0)
    f.notes.push_back("wind: " + std::to_string(interpolated) + " gap(s) in the wind columns (" + std::to_string(samples) +
                    " sample(s); the longest t = " + fixedText(longest->start_s, 2) + "-" +
                    fixedText(longest->end_s, 2) +
                    " s) interpolated linearly between the complete samples either side");
  for (const WindGap& g : f.wind_gaps) {
    if (!g.held) continue;
    const bool leading = g.first == 0;
    const double held_s = f.time_s[leading ? g.last + 1 : g.first - 1];
    f.notes.push_back(std::string("wind: no complete wind sample ") + (leading ? "before" : "after") + " t = " +
                      fixedText(held_s, 2) + " s (" + std::to_string(g.last - g.first + 1) +
                      " sample(s)): the wind of that sample held");
  }
}

// Velocities of sample i; returns the horizontal velocity that gamma, V_r and the heading use.
AirVelocity fillVelocities(const DropRecord& r, const FlightReductionOptions& o, const WindSeries& wind, std::size_t i,
                           FlightReduction& f) {
  // Spec drop-record.md: Vz = -vel_d (positive up).
  f.Vz_mps[i] = -r.vel_d_mps[i];
  // Spec: uncorrected horizontal velocity Vh_nowind = |(vel_n, vel_e)|.
  f.Vh_nowind_mps[i] = std::hypot(r.vel_n_mps[i], r.vel_e_mps[i]);
  AirVelocity air{r.vel_n_mps[i], r.vel_e_mps[i]};
  if (std::isfinite(wind.n_mps[i]) && std::isfinite(wind.e_mps[i])) {
    // Spec / study: wind-corrected horizontal velocity Vh = |(vel_n - wind_n, vel_e - wind_e)|.
    f.Vh_mps[i] = std::hypot(r.vel_n_mps[i] - wind.n_mps[i], r.vel_e_mps[i] - wind.e_mps[i]);
    if (o.velocity_source != HorizontalVelocitySource::kGroundOnly) {
      air = {r.vel_n_mps[i] - wind.n_mps[i], r.vel_e_mps[i] - wind.e_mps[i]};
      f.wind_used[i] = true;
    }
  } else if (o.velocity_source == HorizontalVelocitySource::kWindCorrectedOnly) {
    air = {kNaN, kNaN};
  }
  const double vh_mps = std::hypot(air.n_mps, air.e_mps);
  // Study: gamma = atan(Vz / Vh), as atan2 so that it is negative while descending (spec).
  f.gamma_rad[i] = std::atan2(f.Vz_mps[i], vh_mps);
  // Study: V_r = (Vz^2 + Vh^2)^(1/2).
  f.V_r_mps[i] = std::hypot(f.Vz_mps[i], vh_mps);
  return air;
}

void fillAttitude(const DropRecord& r, const FlightReductionOptions& o, const AirVelocity& air, std::size_t i,
                  FlightReduction& f) {
  const double pitch_rad = radians(r.pitch_deg[i]);
  const double rigging_hanging_rad = radians(r.meta.rigging_angle_deg + r.meta.hanging_angle_deg);
  // Study: alpha(vehicle) = -gamma + theta(pitch).
  f.alpha_vehicle_rad[i] = -f.gamma_rad[i] + pitch_rad;
  // Study: parafoil alpha = vehicle alpha - rigging angle - hanging angle.
  f.alpha_parafoil_vehicle_pitch_rad[i] = f.alpha_vehicle_rad[i] - rigging_hanging_rad;
  if (o.parafoil_pitch == ParafoilPitchSource::kVehiclePitch) f.alpha_parafoil_rad[i] = f.alpha_parafoil_vehicle_pitch_rad[i];
  // Study (analysis problems): the FADS cannot measure the wind at high angle of attack.
  f.wind_unreliable[i] = std::abs(f.alpha_vehicle_rad[i]) > o.wind_unreliable_alpha_rad;
  if (!(std::hypot(air.n_mps, air.e_mps) > kMinHeadingSpeed_mps)) return;
  const double heading_rad = std::atan2(air.e_mps, air.n_mps);
  const double roll_rad = radians(r.roll_deg[i]), yaw_rad = radians(r.yaw_deg[i]);
  // Study: relative yaw between vehicle and parafoil, taking beta = 0 (parafoil x along the velocity).
  f.relative_yaw_rad[i] = relativeYaw_rad(yaw_rad, heading_rad);
  // Study: true parafoil pitch from the vehicle body Z axis in the local level frame.
  f.true_parafoil_pitch_rad[i] = trueParafoilPitch_rad(roll_rad, pitch_rad, yaw_rad, heading_rad);
  f.body_z_tilt_rad[i] = bodyZTilt_rad(roll_rad, pitch_rad, yaw_rad, heading_rad);
  if (o.parafoil_pitch == ParafoilPitchSource::kVehiclePitch) return;
  // Study: the true parafoil pitch in place of the vehicle pitch in the alpha formula, the correction
  // the study computes for a vehicle yawed relative to its parafoil ("Analyzing Flight Data"); the
  // line axis has the hanging angle taken off already.
  f.alpha_parafoil_rad[i] =
      o.parafoil_pitch == ParafoilPitchSource::kTrueParafoilPitch
          ? -f.gamma_rad[i] + f.true_parafoil_pitch_rad[i] - rigging_hanging_rad
          : -f.gamma_rad[i] +
                lineAxisPitch_rad(roll_rad, pitch_rad, yaw_rad, heading_rad, radians(r.meta.hanging_angle_deg)) -
                radians(r.meta.rigging_angle_deg);
}

void fillCoefficients(const DropRecord& r, const FlightReductionOptions& o, FlightReduction& f) {
  // Study: dgamma/dt = delta gamma / delta t and dV_r/dt = delta V_r / delta t, here as the slope of a
  // local least-squares fit (smoothing_derivative.hpp) because 50 Hz differences amplify INS noise.
  SmoothedSeries gamma{std::move(f.gamma_smooth_rad), std::move(f.dgamma_dt_radps)};
  SmoothedSeries speed{std::move(f.V_r_smooth_mps), std::move(f.dVr_dt_mps2)};
  smoothAndDifferentiate(f.time_s, f.gamma_rad, o.smoothing_window_s, o.smoothing_order, gamma);
  smoothAndDifferentiate(f.time_s, f.V_r_mps, o.smoothing_window_s, o.smoothing_order, speed);
  f.gamma_smooth_rad = std::move(gamma.value);
  f.dgamma_dt_radps = std::move(gamma.derivative);
  f.V_r_smooth_mps = std::move(speed.value);
  f.dVr_dt_mps2 = std::move(speed.derivative);

  const double mass_kg = o.total_mass_kg, g_mps2 = r.meta.gravity_mps2;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v_mps = f.V_r_smooth_mps[i], gamma_rad = f.gamma_smooth_rad[i];
    // Study: q = 1/2 rho V^2.
    f.q_pa[i] = 0.5 * f.rho_kgpm3[i] * v_mps * v_mps;
    const double q_s = f.q_pa[i] * f.area_m2[i];
    if (!(f.area_m2[i] >= o.min_area_m2) || !(q_s > 0.0)) continue;
    // Study: C_L = M [(dgamma/dt) V_r + g cos(gamma)] / (q S').
    f.CL[i] = mass_kg * (f.dgamma_dt_radps[i] * v_mps + g_mps2 * std::cos(gamma_rad)) / q_s;
    // Study: C_D = M [-(dV_r/dt) - g sin(gamma)] / (q S').
    f.CD_system[i] = mass_kg * (-f.dVr_dt_mps2[i] - g_mps2 * std::sin(gamma_rad)) / q_s;
    // The study's C_D is the whole system's drag over S'; the canopy table holds the parafoil alone
    // (PDS adds the vehicle's drag, CD*S = drag_area_m2, separately), so remove it to compare.
    f.CD[i] = o.subtract_vehicle_drag ? f.CD_system[i] - r.meta.vehicle_drag_area_m2 / f.area_m2[i] : f.CD_system[i];
  }
}

}  // namespace

double vehicleAndParafoilMass_kg(const DropRecordMeta& meta) { return meta.vehicle_mass_kg + meta.parafoil_mass_kg; }

FlightReduction reduceFlight(const DropRecord& r, const FlightReductionOptions& o) {
  FlightReduction f;
  reduceFlight(r, o, f);
  return f;
}

void reduceFlight(const DropRecord& r, const FlightReductionOptions& o, FlightReduction& f) {
  checkOptions(o);
  const bool has_wind = r.has(r.wind_n_mps) && r.has(r.wind_e_mps);
  resize(f, r.size());
  reportMissingColumns(r, o, has_wind, f);
  staging::StageSchedule schedule;
  schedule.initial_area_m2 = o.initial_area_m2;
  schedule.stages = r.meta.stages;
  const WindSeries wind = windSeries(r, o, has_wind, f);
  for (std::size_t i = 0; i < r.size(); ++i) {
    f.time_s[i] = r.time_s[i];
    const AirVelocity air = fillVelocities(r, o, wind, i, f);
    fillAttitude(r, o, air, i, f);
    f.rho_kgpm3[i] = densityAt(r, i);
    // Study: S' grows linearly during each stage's inflation (spec: from the previous stage's area).
    f.area_m2[i] = staging::areaAt(schedule, r.time_s[i]);
    f.stage_index[i] = staging::stageIndexAt(schedule, r.time_s[i]);
  }
  noteWindGaps(f);
  const bool any_wind = std::find(f.wind_used.begin(), f.wind_used.end(), true) != f.wind_used.end();
  if (has_wind && !any_wind && o.velocity_source != HorizontalVelocitySource::kGroundOnly)
    f.notes.emplace_back("wind columns hold no complete sample: no sample is wind-corrected");
  if (o.parafoil_pitch != ParafoilPitchSource::kVehiclePitch) {
    std::size_t undefined = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (std::isnan(f.true_parafoil_pitch_rad[i]) && std::isfinite(f.alpha_vehicle_rad[i])) ++undefined;
    if (undefined > 0)
      f.notes.push_back("parafoil alpha: " + std::to_string(undefined) +
                        " sample(s) without a heading of the horizontal air velocity have no true parafoil pitch, "
                        "hence no parafoil alpha");
  }
  fillCoefficients(r, o, f);
}

}  // namespace pds::replay
