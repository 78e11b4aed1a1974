#include "pds_sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "pds_common/angles.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_dynamics/line_tension.hpp"
#include "pds_dynamics/simulator.hpp"

namespace pds::sweep {

namespace {

// Peaks over the output samples, as they are made.
struct PeakTracker {
  double release_s = 0.0, g_mps2 = 9.80665;
  RunResult* r = nullptr;
  double last_t_s = std::numeric_limits<double>::quiet_NaN();
  void operator()(const dynamics::ModelSnapshot& s) {
    // Load is tension: the rigid lines' compression (tension < 0) would be slack real lines.
    const double tension = dynamics::lineTension_n(s);
    const double load = std::max(tension, 0.0);
    if (!(tension >= r->min_line_tension_n)) r->min_line_tension_n = tension;
    if (tension < 0.0 && std::isfinite(last_t_s)) r->line_slack_s += s.t_s - last_t_s;
    last_t_s = s.t_s;
    if (!(load <= r->peak_line_load_n)) {  // also takes the first sample (NaN start)
      r->peak_line_load_n = load;
      r->peak_line_load_t_s = s.t_s - release_s;
      r->peak_line_load_stage = s.stage + 1;
    }
    if (s.stage == 0 && !(load <= r->peak_line_load_stage1_n)) r->peak_line_load_stage1_n = load;
    const double q_area = s.q_pa * s.area_m2;
    if (!(q_area <= r->peak_q_area_n)) r->peak_q_area_n = q_area;
    const double acc = s.vehicle_acc_ned.norm();
    if (!(acc <= r->peak_vehicle_accel_mps2)) r->peak_vehicle_accel_mps2 = acc;
    const double n_g = s.vehicle_specific_force_body.norm() / g_mps2;
    if (!(n_g <= r->peak_load_factor_g)) r->peak_load_factor_g = n_g;
    const double alpha_deg = s.alpha_rad * kRadToDeg;
    if (s.t_s >= release_s && !(alpha_deg >= r->min_alpha_deg)) {
      r->min_alpha_deg = alpha_deg;
      r->min_alpha_t_s = s.t_s - release_s;
    }
    r->end_t_s = s.t_s - release_s;
  }
};
}  // namespace

RunSpec runSpec(const Study& study, long index) {
  RunSpec run;
  run.index = index;
  run.point = index / study.variantCount();
  run.combined = index % study.variantCount() == 1;
  if (study.monte_carlo) {
    SampleStream stream(study.monte_carlo->seed, static_cast<std::uint64_t>(run.point));
    for (const Dispersion& d : study.monte_carlo->parameters) run.values.push_back(d.distribution.sample(stream));
    return run;
  }
  run.values.resize(study.grid.size());
  long rest = run.point;
  for (std::size_t k = study.grid.size(); k-- > 0;) {
    const long n = static_cast<long>(study.grid[k].values.size());
    run.values[k] = study.grid[k].values[static_cast<std::size_t>(rest % n)];
    rest /= n;
  }
  return run;
}

dynamics::Scenario scenarioForRun(const dynamics::Scenario& base, const Study& study, const RunSpec& run) {
  dynamics::Scenario s = base;
  s.source = base.source + " with the parameters of run " + std::to_string(run.index);
  if (study.duration_s) s.duration_s = *study.duration_s;
  if (study.output_rate_hz) s.output_rate_hz = *study.output_rate_hz;
  std::vector<int> combine;
  auto apply = [&](const ParameterPath& p, double v) {
    if (p.isCombine()) {
      p.checkValue(v);
      combine.push_back(static_cast<int>(v));
    } else {
      p.apply(s, v);
    }
  };
  if (study.monte_carlo)
    for (std::size_t k = 0; k < run.values.size(); ++k) apply(study.monte_carlo->parameters[k].path, run.values[k]);
  else
    for (std::size_t k = 0; k < run.values.size(); ++k) apply(study.grid[k].path, run.values[k]);
  // The edited schedule must hold before any stage is merged, so that a moved start is judged
  // against the stages as the study names them.
  staging::validateSchedule(s.schedule, s.source);
  if (run.combined) combine.insert(combine.end(), study.compare_combined.begin(), study.compare_combined.end());
  combineStagesNumbered(s.schedule, combine);
  dynamics::validateScenario(s);
  return s;
}

RunResult executeRun(const dynamics::Scenario& base, const Study& study, const RunSpec& run) {
  RunResult r;
  r.index = run.index;
  dynamics::Scenario sc;
  try {
    sc = scenarioForRun(base, study, run);
  } catch (const std::exception& e) {  // InputError, std::invalid_argument
    r.status = RunStatus::kInvalid;
    r.reason = e.what();
    r.ended_by = "invalid";
    return r;
  }
  PeakTracker peaks{sc.release_time_s, sc.gravity_mps2, &r};
  try {
    dynamics::Simulator sim(sc);
    const dynamics::SimulationSummary summary = sim.runSummary(std::ref(peaks));
    r.status = RunStatus::kOk;
    r.settled_alpha_deg = summary.trim.settled_alpha_rad * kRadToDeg;
    r.alpha_spread_deg = summary.trim.alpha_spread_rad * kRadToDeg;
    r.high_trim = summary.trim.high_trim;
    r.ended_by = summary.ended_by;
  } catch (const dynamics::SimulationError& e) {
    r.status = RunStatus::kDiverged;
    r.reason = e.what();
    r.ended_by = "diverged";
    r.end_t_s = e.t_s() - sc.release_time_s;
    r.diverged_stage = e.stage() + 1;
  } catch (const InputError& e) {
    r.status = RunStatus::kInvalid;
    r.reason = e.what();
    r.ended_by = "invalid";
  } catch (const std::exception& e) {  // e.g. an aero table with policy 'error' left its range
    r.status = RunStatus::kDiverged;
    r.reason = errorText(e);
    r.ended_by = "diverged";
  }
  return r;
}

long runParallel(const dynamics::Scenario& base, const Study& study, const std::vector<long>& todo, int threads,
                 const std::function<bool()>& should_stop, const std::function<void(const RunResult&)>& on_done) {
  std::atomic<std::size_t> next{0};
  long done = 0;
  std::mutex report;  // serialises on_done and should_stop
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(report);
        if (failure || (should_stop && should_stop())) return;
      }
      const std::size_t k = next++;
      if (k >= todo.size()) return;
      const RunResult r = executeRun(base, study, runSpec(study, todo[k]));
      std::lock_guard<std::mutex> lock(report);
      if (failure) return;
      try {
        if (on_done) on_done(r);
        ++done;
      } catch (...) {  // e.g. the resume log cannot be written: stop everyone, rethrow below
        failure = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return done;
}

}  // namespace pds::sweep
