#include "pds_analysis/comparison/equation_error.hpp"

#include <cmath>
#include <stdexcept>

#include "pds_analysis/comparison/noise_floor.hpp"
#include "pds_dynamics/apparent_mass.hpp"
#include "pds_dynamics/canopy_mass.hpp"
#include "pds_replay/smoothing_derivative.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::analysis {

namespace {

std::vector<std::size_t> usedSamples(const replay::FlightReduction& red, const std::vector<double>& t_rel_s,
                                     const CompareOptions& o) {
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < red.size(); ++i)
    if (t_rel_s[i] >= 0.0 && red.area_m2[i] >= o.coefficient_min_area_m2 && std::isfinite(red.CL[i]) &&
        std::isfinite(red.CD[i]) && std::isfinite(red.alpha_parafoil_rad[i]) && red.q_pa[i] > 0.0)
      used.push_back(i);
  return used;
}

double costAgainst(const EquationErrorFlight& f, const replay::FlightReduction& other) {
  double c = 0.0;
  for (std::size_t i : f.used) {
    const double qs = f.reduction.q_pa[i] * f.reduction.area_m2[i] / (f.weight_n * kEquationErrorScale);
    const double dl = (f.reduction.CL[i] - other.CL[i]) * qs, dd = (f.reduction.CD[i] - other.CD[i]) * qs;
    if (std::isfinite(dl)) c += dl * dl;
    if (std::isfinite(dd)) c += dd * dd;
  }
  return c;
}

// The reduction applied to a force history: the study's C = M (derivative of the smoothed speed)/qS'
// sees a force through the local-polynomial derivative filter, i.e. the derivative of the smoothed
// integral of the force. Gaps (NaN) are held at the last finite value.
std::vector<double> asReduced(const std::vector<double>& t_s, std::vector<double> force, const CompareOptions& o) {
  double last = 0.0;
  for (double& v : force) {
    if (std::isfinite(v))
      last = v;
    else
      v = last;
  }
  std::vector<double> integral(force.size(), 0.0);
  for (std::size_t i = 1; i < force.size(); ++i)
    integral[i] = integral[i - 1] + 0.5 * (force[i] + force[i - 1]) * (t_s[i] - t_s[i - 1]);
  return replay::smoothAndDifferentiate(t_s, integral, o.smoothing_window_s, o.smoothing_order).derivative;
}

// What an effect sees at sample i of the (possibly re-reduced) flight; `area_rate_m2ps` gets dS'/dt.
dynamics::EffectContext contextAt(const EquationErrorFlight& f, const replay::FlightReduction& red, std::size_t i,
                                  double& area_rate_m2ps) {
  dynamics::EffectContext ctx;
  ctx.t_s = red.time_s[i];  // the simulator's clock: record time, schedule included
  const staging::AreaNow an = staging::areaNow(f.scenario.schedule, ctx.t_s);
  ctx.stage = an.stage;
  ctx.stage_start_s = an.stage_start_s;
  ctx.alpha_rad = red.alpha_parafoil_rad[i];
  ctx.vehicle_alpha_rad = red.alpha_vehicle_rad[i];
  ctx.relative_yaw_rad = std::isfinite(red.relative_yaw_rad[i]) ? red.relative_yaw_rad[i] : 0.0;
  ctx.airspeed_mps = red.V_r_smooth_mps[i];
  // A sensor effect moves the recorded wind, not the pitch: the flight's own pitch rate holds.
  ctx.pitch_rate_radps = std::isfinite(f.pitch_rate_radps[i]) ? f.pitch_rate_radps[i] : 0.0;
  ctx.rho_kgpm3 = red.rho_kgpm3[i];
  ctx.area_m2 = an.area_m2;
  ctx.chord_m = f.scenario.parafoil.chord_m;
  area_rate_m2ps = an.rate_m2ps;
  return ctx;
}

// The record with its wind corrected for the effects' sensor errors (sensed = true + bias, so
// true = sensed - bias), or nothing when no effect changes the recorded wind on this flight.
bool correctedForSensorEffects(const EquationErrorFlight& f, const dynamics::EffectList& effects,
                               replay::DropRecord& out) {
  if (effects.empty() || !f.record.has(f.record.wind_n_mps) || !f.record.has(f.record.wind_e_mps)) return false;
  bool changed = false;
  double unused_rate = 0.0;
  out = f.record;
  for (std::size_t i = 0; i < f.record.size(); ++i) {
    const double wn = f.record.wind_n_mps[i], we = f.record.wind_e_mps[i];
    if (!std::isfinite(wn) || !std::isfinite(we) || !std::isfinite(f.reduction.alpha_vehicle_rad[i])) continue;
    const dynamics::EffectContext ctx = contextAt(f, f.reduction, i, unused_rate);
    const Eigen::Vector3d sensed(wn, we, 0.0);
    Eigen::Vector3d w = sensed;
    for (const auto& e : effects) e->modifySensedWind(ctx, w);
    const Eigen::Vector3d bias = w - sensed;
    if (bias.squaredNorm() == 0.0) continue;
    changed = true;
    out.wind_n_mps[i] = wn - bias.x();
    out.wind_e_mps[i] = we - bias.y();
  }
  return changed;
}

}  // namespace

EquationErrorFlight prepareEquationErrorFlight(const replay::DropRecord& record, const dynamics::Scenario& scenario,
                                               const CompareOptions& o) {
  EquationErrorFlight f;
  f.name = record.meta.name;
  f.record = record;
  f.scenario = scenario;
  f.compare = o;
  f.release_time_s = record.meta.release_time_s;
  f.stage_count = record.meta.stages.size();
  const replay::FlightReductionOptions ro = reductionOptions(record.meta, o);
  f.weight_n = ro.total_mass_kg * record.meta.gravity_mps2;
  f.reduction = replay::reduceFlight(record, ro);
  f.t_rel_s.resize(record.size());
  for (std::size_t i = 0; i < record.size(); ++i) f.t_rel_s[i] = record.time_s[i] - f.release_time_s;
  f.used = usedSamples(f.reduction, f.t_rel_s, o);
  f.pitch_rate_radps = replay::smoothAndDifferentiate(record.time_s, f.reduction.true_parafoil_pitch_rad,
                                                      o.smoothing_window_s, o.smoothing_order)
                           .derivative;
  if (f.used.empty())
    throw std::runtime_error("flight " + f.name + ": no sample after deployment start with S' >= " +
                             std::to_string(o.coefficient_min_area_m2) + " m^2 and finite C_L, C_D: nothing to compare");
  f.noise_cost = costAgainst(f, replay::reduceFlight(smoothedRecord(record, 0.5), ro));
  return f;
}

EquationErrorPrediction predictEquationError(const EquationErrorFlight& f, const aero::AeroTable& table,
                                             const dynamics::EffectList& effects) {
  replay::DropRecord corrected;
  replay::FlightReduction re_reduced;
  const bool sensor = correctedForSensorEffects(f, effects, corrected);
  if (sensor) re_reduced = replay::reduceFlight(corrected, reductionOptions(corrected.meta, f.compare));
  const replay::FlightReduction& red = sensor ? re_reduced : f.reduction;

  const std::size_t n = red.size();
  const dynamics::ParafoilParams& pp = f.scenario.parafoil;
  const double cda_meta = f.record.meta.vehicle_drag_area_m2;
  std::vector<double> lift_n(n, NAN), drag_n(n, NAN);
  const double tensor_scale = dynamics::apparentMassTensorScale(pp, effects);
  for (std::size_t i = 0; i < n; ++i) {
    if (f.t_rel_s[i] < 0.0 || !std::isfinite(red.alpha_parafoil_rad[i]) || !std::isfinite(red.q_pa[i])) continue;
    double rate_m2ps = 0.0;
    dynamics::EffectContext ctx = contextAt(f, red, i, rate_m2ps);
    double area_m2 = ctx.area_m2;
    for (const auto& e : effects) e->modifyArea(ctx.t_s, f.scenario.schedule, area_m2, rate_m2ps);
    area_m2 = std::max(area_m2, 0.0);
    ctx.area_m2 = area_m2;
    aero::AeroCoefficients c = table.at(ctx.alpha_rad);
    for (const auto& e : effects) e->modifyCanopyAero(ctx, c);
    double m_added = 0.0, m_added_rate = 0.0;
    for (const auto& e : effects) e->addedMass(ctx, rate_m2ps, m_added, m_added_rate);
    double cda = f.scenario.vehicle.drag_area_m2;
    for (const auto& e : effects) e->modifyVehicleDragArea(ctx, cda);
    // Air moving with the canopy: the enclosed air (pds_model.cpp) and any added mass, and the
    // air they take in per second, set in motion from the wind's velocity.
    const dynamics::CanopyMass cm = dynamics::canopyMass(pp, red.rho_kgpm3[i], area_m2, rate_m2ps);
    // The apparent-mass tensor (parafoil.apparent_mass_tensor, the apparent_mass effect) in the flight
    // plane: its masses along and across the air velocity at the canopy's alpha (the rotation terms of
    // Kirchhoff's equations left out, as the study's F = Ma reduction leaves the canopy's rotation).
    double m_along = 0.0, m_across = 0.0, m_along_rate = 0.0;
    if (tensor_scale > 0.0) {
      const dynamics::ApparentMass am =
          dynamics::scaled(dynamics::lissamanBrownTensor(pp, red.rho_kgpm3[i], area_m2, rate_m2ps), tensor_scale);
      const double sa = std::sin(ctx.alpha_rad), ca = std::cos(ctx.alpha_rad);
      m_along = am.mass_kg.x() * ca * ca + am.mass_kg.z() * sa * sa;
      m_across = am.mass_kg.x() * sa * sa + am.mass_kg.z() * ca * ca;
      m_along_rate = am.mass_rate_kgps.x() * ca * ca + am.mass_rate_kgps.z() * sa * sa;
    }
    const double m_x = cm.air_kg + m_added;
    const double q = red.q_pa[i], v = red.V_r_smooth_mps[i];
    lift_n[i] = q * c.CL * area_m2 - (m_x + m_across) * v * red.dgamma_dt_radps[i];
    drag_n[i] = q * (c.CD * area_m2 + cda - cda_meta) + (m_x + m_along) * red.dVr_dt_mps2[i] +
                (m_added_rate + m_along_rate + cm.air_rate_kgps) * v;
  }
  const std::vector<double> lift_red = asReduced(red.time_s, lift_n, f.compare);
  const std::vector<double> drag_red = asReduced(red.time_s, drag_n, f.compare);

  EquationErrorPrediction p;
  for (std::size_t i : f.used) {
    const double qs = red.q_pa[i] * red.area_m2[i];
    p.CL.push_back(lift_red[i] / qs);
    p.CD.push_back(drag_red[i] / qs);
    p.CL_flight.push_back(red.CL[i]);
    p.CD_flight.push_back(red.CD[i]);
    p.q_area_n.push_back(qs);
    p.alpha_rad.push_back(red.alpha_parafoil_rad[i]);
  }
  return p;
}

bool equationErrorResiduals(const EquationErrorFlight& f, const aero::AeroTable& table,
                            const dynamics::EffectList& effects, std::vector<double>& r) {
  const EquationErrorPrediction p = predictEquationError(f, table, effects);
  r.assign(2 * p.CL.size(), 0.0);
  const double per = 1.0 / (f.weight_n * kEquationErrorScale);
  for (std::size_t k = 0; k < p.CL.size(); ++k) {
    if (!std::isfinite(p.CL[k]) || !std::isfinite(p.CD[k])) return false;
    // A sensor effect can leave a sample without coefficients in the re-reduced flight: it then
    // carries no residual rather than a made-up one.
    if (std::isfinite(p.CL_flight[k])) r[2 * k] = (p.CL_flight[k] - p.CL[k]) * p.q_area_n[k] * per;
    if (std::isfinite(p.CD_flight[k])) r[2 * k + 1] = (p.CD_flight[k] - p.CD[k]) * p.q_area_n[k] * per;
  }
  return true;
}

}  // namespace pds::analysis
