#include "pds_analysis/identification/vehicle_yaw_fit.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "pds_common/angles.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/physical_bounds.hpp"

namespace pds::analysis {

namespace {

// Parameter layout: the weathercock (m^3/rad), the yaw damping (m^4), then per flight the twist
// (deg) and its rate (deg/s) at release.
constexpr int kYawMoment = 0, kYawDamping = 1, kPerFlight = 2;

std::vector<std::size_t> windowOf(const FlightTarget& t, const VehicleYawFitOptions& o) {
  std::vector<std::size_t> w;
  const auto& yaw = t.values[index(Channel::kRelativeYaw)];
  for (std::size_t i = 0; i < t.t_rel_s.size(); ++i)
    if (t.t_rel_s[i] >= o.window_start_s && t.t_rel_s[i] <= o.window_end_s && std::isfinite(yaw[i])) w.push_back(i);
  if (w.size() < 20)
    throw InputError(t.record.csv_path.string(), "column yaw_deg",
                     "the relative yaw has " + std::to_string(w.size()) + " finite samples between " +
                         shortNumber(o.window_start_s) + " and " + shortNumber(o.window_end_s) +
                         " s after deployment start; the vehicle yaw fit needs at least 20");
  return w;
}

struct YawModel {
  double yaw_moment_m3_per_rad, yaw_damping_m4, twist_deg, twist_rate_dps;
};

dynamics::Scenario scenarioWith(const VehicleYawFlight& f, const YawModel& m) {
  dynamics::Scenario s = f.scenario;
  s.vehicle.yaw_moment_m3_per_rad = m.yaw_moment_m3_per_rad;
  s.vehicle.yaw_damping_m4 = m.yaw_damping_m4;
  s.initial.rel_yaw_rad = m.twist_deg * kDegToRad;
  s.initial.rel_yaw_rate_radps = m.twist_rate_dps * kDegToRad;
  return s;
}

// One run of the model on a flight: its relative yaw (deg) on the flight's samples and its
// residuals in the fit's cost. False when the run diverges.
struct Run {
  std::vector<double> yaw_deg;
  WeightedResiduals residuals;
};

bool runModel(const dynamics::Scenario& s, const FlightTarget& t, const CompareOptions& c, Run& out) {
  try {
    const ModelTrack track = simulateTrack(s, {}, t, c);
    const auto& v = track.values[index(Channel::kRelativeYaw)];
    out.yaw_deg.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out.yaw_deg[i] = v[i] * kRadToDeg;
    weightedResiduals(t, track, c, out.residuals);
    return true;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {
    return false;
  }
}

// (model - flight) wrapped, deg; a sample the model cannot reduce counts as the largest error.
double yawError_deg(double model_deg, double flight_rad) {
  if (!std::isfinite(model_deg)) return 180.0;
  return residual(Channel::kRelativeYaw, model_deg * kDegToRad, flight_rad) * kRadToDeg;
}

double rms(const std::vector<double>& model_deg, const FlightTarget& t, const std::vector<std::size_t>& w) {
  double s = 0.0;
  for (std::size_t i : w) {
    const double e = yawError_deg(model_deg[i], t.values[index(Channel::kRelativeYaw)][i]);
    s += e * e;
  }
  return std::sqrt(s / static_cast<double>(w.size()));
}

std::vector<double> inWindow(const std::vector<double>& v, const std::vector<std::size_t>& w) {
  std::vector<double> out(v.size(), NAN);
  for (std::size_t i : w) out[i] = v[i];
  return out;
}

double periodInWindow(const FlightTarget& t, const std::vector<double>& deg, const std::vector<std::size_t>& w) {
  std::vector<double> ts, vs;
  for (std::size_t i : w) {
    ts.push_back(t.t_rel_s[i]);
    vs.push_back(deg[i]);
  }
  return oscillationPeriod_s(ts, vs);
}

}  // namespace

double oscillationPeriod_s(const std::vector<double>& t_s, const std::vector<double>& v) {
  double sum = 0.0, largest = 0.0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++n;
  if (n < 3) return NAN;
  const double mean = sum / static_cast<double>(n);
  for (double x : v)
    if (std::isfinite(x)) largest = std::max(largest, std::abs(x - mean));
  const double band = 0.2 * largest;
  std::vector<double> crossings;
  double prev_t = NAN, prev_d = NAN, last_zero_t = NAN;
  int side = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    const double d = v[i] - mean;
    if (std::isfinite(prev_d) && ((prev_d < 0.0) != (d < 0.0)))
      last_zero_t = prev_t + (t_s[i] - prev_t) * prev_d / (prev_d - d);  // linear between the samples
    if (std::abs(d) > band) {
      const int now = d > 0.0 ? 1 : -1;
      if (side != 0 && now != side) crossings.push_back(last_zero_t);
      side = now;
    }
    prev_t = t_s[i];
    prev_d = d;
  }
  if (crossings.size() < 3) return NAN;
  return 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

VehicleYawFit fitVehicleYaw(const std::vector<VehicleYawFlight>& flights, const VehicleYawFitOptions& o,
                            const CompareOptions& c) {
  if (flights.empty()) throw InputError("", "--flight", "the vehicle yaw fit needs at least one flight");
  if (!(o.window_end_s > o.window_start_s))
    throw InputError("", "--window-end-s", "the swing's window must end after it starts");
  const auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  std::vector<std::vector<std::size_t>> windows;
  for (const VehicleYawFlight& f : flights) windows.push_back(windowOf(*f.target, o));
  const std::size_t nf = flights.size();

  VehicleYawFit fit;
  fit.yaw_moment_before = flights.front().scenario.vehicle.yaw_moment_m3_per_rad;
  fit.yaw_damping_before = flights.front().scenario.vehicle.yaw_damping_m4;

  LmProblem p;
  p.names = {"yaw_moment_m3_per_rad", "yaw_damping_m4"};
  p.x0 = {0.0, fit.yaw_damping_before};
  p.lower = {0.0, 0.0};
  p.upper = {1000.0, 10000.0};
  p.fd_step = {0.2, 2.0};
  for (std::size_t k = 0; k < nf; ++k) {
    p.names.push_back(flights[k].target->name + " twist_deg");
    p.names.push_back(flights[k].target->name + " twist_rate_dps");
    p.x0.insert(p.x0.end(), {0.0, 0.0});
    p.lower.insert(p.lower.end(), {-180.0, -360.0});
    p.upper.insert(p.upper.end(), {180.0, 360.0});
    p.fd_step.insert(p.fd_step.end(), {0.5, 1.0});
  }
  auto modelOf = [](const std::vector<double>& x, std::size_t k) {
    return YawModel{x[kYawMoment], x[kYawDamping], x[kPerFlight + 2 * k], x[kPerFlight + 2 * k + 1]};
  };
  // The fit's cost: the trajectory cost with the relative yaw weighed in, so that a swing is not
  // bought with a worse trajectory (a twisted vehicle changes the stage-1 dive).
  CompareOptions fc = c;
  fc.weight[index(Channel::kRelativeYaw)] = o.relative_yaw_weight;
  std::vector<std::size_t> counts;
  std::size_t m = 0;
  for (const VehicleYawFlight& f : flights) m += counts.emplace_back(residualCount(*f.target, fc));
  p.residuals = [&](const std::vector<double>& x, std::vector<double>& r) {
    r.assign(m, 0.0);
    std::size_t at = 0;
    Run run;
    for (std::size_t k = 0; k < nf; ++k) {
      if (!runModel(scenarioWith(flights[k], modelOf(x, k)), *flights[k].target, fc, run)) return false;
      const double w = 1.0 / std::sqrt(static_cast<double>(nf));  // the flights' mean cost
      for (std::size_t i = 0; i < counts[k]; ++i) r[at++] = w * run.residuals.r[i];
    }
    return true;
  };

  // A flight's residuals depend on the shared weathercock and on its own twist only, so each
  // start takes every flight's twist from the grid on its own.
  auto flightCost = [&](std::size_t k, const YawModel& model) {
    Run run;
    ++fit.simulations;
    if (!runModel(scenarioWith(flights[k], model), *flights[k].target, fc, run))
      return std::numeric_limits<double>::infinity();
    return run.residuals.cost;
  };
  LmResult best;
  best.cost = std::numeric_limits<double>::infinity();
  const std::size_t n_starts = o.start_yaw_moment_m3_per_rad.size();
  for (double k0 : o.start_yaw_moment_m3_per_rad) {
    LmProblem start = p;
    start.x0[kYawMoment] = std::clamp(k0, p.lower[kYawMoment], p.upper[kYawMoment]);
    for (std::size_t k = 0; k < nf; ++k) {
      double lowest = std::numeric_limits<double>::infinity();
      for (double twist : o.grid_twist_deg)
        for (double rate : o.grid_twist_rate_dps)
          if (const double e = flightCost(k, {start.x0[kYawMoment], start.x0[kYawDamping], twist, rate}); e < lowest) {
            lowest = e;
            start.x0[kPerFlight + 2 * k] = twist;
            start.x0[kPerFlight + 2 * k + 1] = rate;
          }
    }
    const std::string of = std::to_string(fit.start_costs.size() + 1) + "/" + std::to_string(n_starts);
    say("vehicle yaw: start " + of + " (weathercock " +
        shortNumber(k0) + " m^3/rad), fitting " + std::to_string(p.x0.size()) + " parameters");
    LmResult r = levenbergMarquardt(start, o.lm);
    fit.start_costs.push_back(r.cost);
    fit.start_yaw_moments.push_back(r.x[kYawMoment]);
    fit.simulations += r.evaluations * static_cast<long>(nf);
    say("vehicle yaw: start " + of + " ends at cost " +
        shortNumber(r.cost) + " (" + r.stop_reason + ")");
    if (r.cost < best.cost) best = std::move(r);
  }
  if (!std::isfinite(best.cost)) throw std::runtime_error("vehicle yaw fit: the model diverged from every start");

  fit.yaw_moment_m3_per_rad = best.x[kYawMoment];
  fit.yaw_moment_se = best.std_error[kYawMoment];
  fit.yaw_damping_m4 = best.x[kYawDamping];
  fit.yaw_damping_se = best.std_error[kYawDamping];
  fit.cost_after = best.cost;
  fit.stop_reason = best.stop_reason;

  Run before, after;
  for (std::size_t k = 0; k < nf; ++k) {
    const VehicleYawFlight& f = flights[k];
    const std::vector<std::size_t>& w = windows[k];
    VehicleYawFlightFit ff;
    ff.name = f.target->name;
    ff.twist_deg = best.x[kPerFlight + 2 * k];
    ff.twist_se_deg = best.std_error[kPerFlight + 2 * k];
    ff.twist_rate_dps = best.x[kPerFlight + 2 * k + 1];
    ff.twist_rate_se_dps = best.std_error[kPerFlight + 2 * k + 1];
    ff.samples = w.size();
    const YawModel as_given{fit.yaw_moment_before, fit.yaw_damping_before, f.scenario.initial.rel_yaw_rad * kRadToDeg,
                            f.scenario.initial.rel_yaw_rate_radps * kRadToDeg};
    if (!runModel(scenarioWith(f, as_given), *f.target, fc, before))
      throw std::runtime_error("vehicle yaw fit: the model as given diverges on " + ff.name);
    if (!runModel(scenarioWith(f, modelOf(best.x, k)), *f.target, fc, after))
      throw std::runtime_error("vehicle yaw fit: the fitted model diverges on " + ff.name);
    fit.simulations += 2;
    ff.cost_before = before.residuals.cost;
    ff.cost_after = after.residuals.cost;
    const std::size_t y = index(Channel::kRelativeYaw);
    ff.trajectory_cost_before = before.residuals.cost - before.residuals.channel_cost[y];
    ff.trajectory_cost_after = after.residuals.cost - after.residuals.channel_cost[y];
    fit.cost_before += ff.cost_before / static_cast<double>(nf);
    ff.rms_before_deg = rms(before.yaw_deg, *f.target, w);
    ff.rms_after_deg = rms(after.yaw_deg, *f.target, w);
    ff.t_rel_s = f.target->t_rel_s;
    std::vector<double> flight_deg(ff.t_rel_s.size());
    for (std::size_t i = 0; i < flight_deg.size(); ++i) flight_deg[i] = f.target->values[y][i] * kRadToDeg;
    ff.flight_period_s = periodInWindow(*f.target, flight_deg, w);
    ff.model_period_s = periodInWindow(*f.target, after.yaw_deg, w);
    ff.flight_deg = inWindow(flight_deg, w);
    ff.before_deg = inWindow(before.yaw_deg, w);
    ff.after_deg = inWindow(after.yaw_deg, w);
    fit.flights.push_back(std::move(ff));
  }
  return fit;
}

std::string vehicleYawOverlayYaml(const VehicleYawFit& fit, const VehicleYawFlightFit* flight) {
  std::ostringstream y;
  y << std::setprecision(6);
  y << "# The vehicle's weathercock in yaw fitted to the flights' relative yaw (pds_yaw_fit)\n"
    << "format: pds-scenario/1\n"
    << "vehicle:\n"
    << "  yaw_moment_m3_per_rad: " << fit.yaw_moment_m3_per_rad << "\n"
    << "  yaw_damping_m4: " << fit.yaw_damping_m4 << "\n";
  if (flight)
    y << "initial:  # " << flight->name << "'s line twist at release\n"
      << "  rel_yaw_deg: " << flight->twist_deg << "\n"
      << "  rel_yaw_rate_dps: " << flight->twist_rate_dps << "\n";
  return y.str();
}

}  // namespace pds::analysis
