#include "pds_analysis/comparison/record_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "pds_common/angles.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/linear_interpolation.hpp"
#include "pds_common/physical_bounds.hpp"

namespace pds::analysis {

namespace {

double wrapDeg(double a) { return wrapAngle(a, 360.0); }

// `col` at t_s between the nearest finite samples on either side (an exact-time finite sample as
// is); NaN when a side has none or the column is absent.
double valueAt(const replay::Column& time_s, const replay::Column& col, double t_s, bool angle_deg) {
  return col.empty() ? NAN : interpolateFinite(time_s, col, t_s, angle_deg ? 360.0 : 0.0);
}

double required(const replay::DropRecord& rec, const replay::Column& col, const char* name, double t_s,
                bool angle_deg = false) {
  const double v = valueAt(rec.time_s, col, t_s, angle_deg);
  if (std::isnan(v))
    throw InputError(rec.csv_path.string(), std::string("column ") + name,
                     "no finite sample on both sides of release_time_s = " + std::to_string(t_s) + " s");
  return v;
}

double median(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double upper = v[m];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

// The rho_kgpm3 column as a density table in altitude: samples averaged in altitude bins of
// kDensityBin_m (each bin at its mean altitude), so that the altitudes strictly increase and the
// sensor's noise does not become a rough rho(h) whose local slopes the dynamics would feel.
constexpr double kDensityBin_m = 25.0;

dynamics::AtmosphereSpec densityTable(const replay::DropRecord& rec) {
  struct Bin {
    double alt_sum_m = 0.0, rho_sum = 0.0;
    int n = 0;
  };
  std::map<long long, Bin> bins;
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (!std::isfinite(rec.alt_m[i]) || !(rec.rho_kgpm3[i] > 0.0)) continue;
    Bin& b = bins[static_cast<long long>(std::floor(rec.alt_m[i] / kDensityBin_m))];
    b.alt_sum_m += rec.alt_m[i];
    b.rho_sum += rec.rho_kgpm3[i];
    ++b.n;
  }
  dynamics::AtmosphereSpec a;
  a.model = dynamics::AtmosphereSpec::Model::kTable;
  for (const auto& [key, b] : bins) {
    a.alt_m.push_back(b.alt_sum_m / b.n);
    a.rho_kgpm3.push_back(b.rho_sum / b.n);
  }
  return a;
}

// A density table is held at its end values beyond its altitudes; a flight outside it would fly
// through a made-up atmosphere, so the table must cover every altitude of the record.
void requireTableCovers(const replay::DropRecord& rec) {
  const auto& alt = rec.meta.atmosphere_table.alt_m;
  double lo = INFINITY, hi = -INFINITY;
  for (double a : rec.alt_m)
    if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
  if (alt.empty() || !std::isfinite(lo) || (lo >= alt.front() && hi <= alt.back())) return;
  throw InputError(rec.yaml_path.string(), "key atmosphere.table.alt_m",
                   "the density table covers " + shortNumber(alt.front()) + " to " + shortNumber(alt.back()) +
                       " m but the flight (" + rec.csv_path.string() + ") goes from " + shortNumber(lo) + " to " +
                       shortNumber(hi) + " m: extend the table over the whole flight");
}
}  // namespace

dynamics::InitialConditions initialConditionsAt(const replay::DropRecord& rec, double t_s) {
  if (rec.size() == 0 || !(t_s >= rec.time_s.front() && t_s <= rec.time_s.back()))
    throw InputError(rec.yaml_path.string(), "key release_time_s",
                     "release_time_s = " + std::to_string(t_s) + " s lies outside the record's time range [" +
                         (rec.size() ? std::to_string(rec.time_s.front()) + ", " + std::to_string(rec.time_s.back())
                                     : std::string("empty")) +
                         "] s");
  dynamics::InitialConditions ic;
  ic.alt_m = required(rec, rec.alt_m, "alt_m", t_s);
  ic.vel_ned_mps = {required(rec, rec.vel_n_mps, "vel_n_mps", t_s), required(rec, rec.vel_e_mps, "vel_e_mps", t_s),
                    required(rec, rec.vel_d_mps, "vel_d_mps", t_s)};
  ic.roll_rad = required(rec, rec.roll_deg, "roll_deg", t_s, true) * kDegToRad;
  ic.pitch_rad = required(rec, rec.pitch_deg, "pitch_deg", t_s, true) * kDegToRad;
  ic.yaw_rad = wrapDeg(required(rec, rec.yaw_deg, "yaw_deg", t_s, true)) * kDegToRad;
  const auto p = valueAt(rec.time_s, rec.p_dps, t_s, false), q = valueAt(rec.time_s, rec.q_dps, t_s, false),
             r = valueAt(rec.time_s, rec.r_dps, t_s, false);
  if (!std::isnan(p) && !std::isnan(q) && !std::isnan(r)) ic.body_rates_radps = Eigen::Vector3d(p, q, r) * kDegToRad;
  return ic;
}

bool steadyWindFromRecord(const replay::DropRecord& rec, const replay::FlightReduction& red, bool reliable_only,
                          double& wind_n_mps, double& wind_e_mps, std::size_t& samples_used) {
  samples_used = 0;
  if (!rec.has(rec.wind_n_mps) || !rec.has(rec.wind_e_mps)) return false;
  std::vector<double> n, e;
  for (std::size_t i = 0; i < rec.size() && i < red.size(); ++i) {
    // The FADS wind is only trusted where the vehicle alpha is known and low.
    if (reliable_only && (red.wind_unreliable[i] || !std::isfinite(red.alpha_vehicle_rad[i]))) continue;
    if (!std::isfinite(rec.wind_n_mps[i]) || !std::isfinite(rec.wind_e_mps[i])) continue;
    n.push_back(rec.wind_n_mps[i]);
    e.push_back(rec.wind_e_mps[i]);
  }
  if (n.empty()) return false;
  wind_n_mps = median(n);
  wind_e_mps = median(e);
  samples_used = n.size();
  return true;
}

std::optional<SteadyWind> steadyWindForScenario(const replay::DropRecord& rec, const replay::FlightReduction& reduction) {
  for (const bool reliable_only : {true, false}) {
    SteadyWind w;
    w.reliable_only = reliable_only;
    if (steadyWindFromRecord(rec, reduction, reliable_only, w.n_mps, w.e_mps, w.samples)) return w;
  }
  return std::nullopt;
}

dynamics::Scenario scenarioForRecord(const dynamics::Scenario& base, const replay::DropRecord& rec,
                                     const replay::FlightReduction& reduction, std::vector<std::string>* notes) {
  auto note = [&](const std::string& s) {
    if (notes) notes->push_back(s);
  };
  const replay::DropRecordMeta& m = rec.meta;
  dynamics::Scenario s = base;
  s.name = m.name;
  s.source = "record " + rec.yaml_path.string() + " over scenario " + base.source;
  s.release_time_s = m.release_time_s;
  s.initial = initialConditionsAt(rec, m.release_time_s);
  s.initial.rel_yaw_rad = base.initial.rel_yaw_rad;  // the lines' state is the model's (scenario.hpp)
  s.initial.rel_yaw_rate_radps = base.initial.rel_yaw_rate_radps;
  s.initial.rel_pitch_rad = base.initial.rel_pitch_rad;
  s.initial.rel_roll_rad = base.initial.rel_roll_rad;
  s.initial.line_stretch_rate_mps = base.initial.line_stretch_rate_mps;
  if (!rec.has(rec.p_dps) || !rec.has(rec.q_dps) || !rec.has(rec.r_dps))
    note("the record has no body-rate columns: the drop starts with zero body rates");
  s.duration_s = rec.time_s.back() - m.release_time_s;
  if (!(s.duration_s > 0.0))
    throw InputError(rec.yaml_path.string(), "key release_time_s",
                     "release_time_s (" + shortNumber(m.release_time_s) + " s) is the record's last sample: nothing after "
                     "deployment start to simulate");
  if (const std::string why = sampleCountProblem(s.duration_s, s.output_rate_hz); !why.empty())
    throw InputError(rec.csv_path.string(), "",
                     "the record runs " + shortNumber(s.duration_s) + " s after release_time_s, too long to simulate at " +
                         "the model's output rate: " + why);
  s.gravity_mps2 = m.gravity_mps2;

  s.vehicle.mass_kg = m.vehicle_mass_kg;
  s.vehicle.inertia_kgm2 = {m.vehicle_inertia_kgm2[0], m.vehicle_inertia_kgm2[1], m.vehicle_inertia_kgm2[2]};
  s.vehicle.drag_area_m2 = m.vehicle_drag_area_m2;
  s.vehicle.confluence_to_cg_m = m.confluence_to_cg_m;
  s.vehicle.hanging_angle_rad = m.hanging_angle_deg * kDegToRad;
  // The enclosed volume scales with the chord (0.09 c per unit area, Lissaman & Brown AIAA-93-1236).
  if (base.parafoil.chord_m > 0.0)
    s.parafoil.enclosed_volume_per_area_m = base.parafoil.enclosed_volume_per_area_m * m.chord_m / base.parafoil.chord_m;
  s.parafoil.structural_mass_kg = m.parafoil_mass_kg;
  s.parafoil.final_area_m2 = m.final_area_m2;
  s.parafoil.span_m = m.span_m;
  s.parafoil.chord_m = m.chord_m;
  s.parafoil.line_length_m = m.line_length_m;
  s.parafoil.rigging_angle_rad = m.rigging_angle_deg * kDegToRad;

  // The measured starts, as time triggers (the record says when each stage did begin).
  s.schedule.stages = m.stages;
  s.schedule.triggers.clear();

  if (rec.has(rec.rho_kgpm3)) {
    s.atmosphere = densityTable(rec);
    if (s.atmosphere.alt_m.size() < 2) {
      s.atmosphere = base.atmosphere;
      note("rho_kgpm3 has fewer than two usable samples: density from the base scenario's atmosphere");
    } else {
      note("density: the record's rho_kgpm3 column as a table in altitude (" +
           std::to_string(s.atmosphere.alt_m.size()) + " altitudes, held beyond its ends)");
    }
  } else if (m.atmosphere_model == "table") {
    s.atmosphere.model = dynamics::AtmosphereSpec::Model::kTable;
    s.atmosphere.alt_m = m.atmosphere_table.alt_m;
    s.atmosphere.rho_kgpm3 = m.atmosphere_table.rho_kgpm3;
    requireTableCovers(rec);
    note("density: the record metadata's atmosphere table");
  } else if (m.atmosphere_model == "us1976") {
    s.atmosphere = dynamics::AtmosphereSpec{};
    note("density: US1976 (record metadata)");
  } else {
    note("density: the base scenario's atmosphere (the record gives none)");
  }

  if (const std::optional<SteadyWind> w = steadyWindForScenario(rec, reduction)) {
    char buf[320];
    if (w->reliable_only)
      std::snprintf(buf, sizeof buf,
                    "wind: steady (%.2f N, %.2f E) m/s, the median of the %zu FADS wind samples where the vehicle "
                    "alpha is low (the FADS wind is unreliable at high alpha); the base's wind profile is dropped",
                    w->n_mps, w->e_mps, w->samples);
    else
      std::snprintf(buf, sizeof buf,
                    "wind: steady (%.2f N, %.2f E) m/s, the median of all %zu FADS wind samples: the vehicle alpha is "
                    "never low in this record, so every wind sample is of the unreliable kind",
                    w->n_mps, w->e_mps, w->samples);
    s.wind = dynamics::WindProfile{};
    s.wind.steady_n_mps = w->n_mps;
    s.wind.steady_e_mps = w->e_mps;
    note(buf);
  } else {
    note("wind: the base scenario's (the record has no wind sample)");
  }
  dynamics::validateScenario(s);
  return s;
}

dynamics::Scenario scenarioForRecord(const dynamics::Scenario& base, const replay::DropRecord& rec,
                                     std::vector<std::string>* notes) {
  replay::FlightReductionOptions o;
  o.total_mass_kg = replay::vehicleAndParafoilMass_kg(rec.meta);
  return scenarioForRecord(base, rec, replay::reduceFlight(rec, o), notes);
}

}  // namespace pds::analysis
