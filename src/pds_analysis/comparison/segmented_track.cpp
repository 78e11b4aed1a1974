#include "pds_analysis/comparison/segmented_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pds_analysis/numerics/levenberg_marquardt.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"

namespace pds::analysis {

void validateSegmentWindows(const SegmentWindows& w, const dynamics::Scenario& scenario) {
  if (!std::isfinite(w.window_s) || !(w.window_s * scenario.output_rate_hz >= 2.0))
    throw std::invalid_argument("segment window " + std::to_string(w.window_s) +
                                " s: must be finite and hold at least two output samples");
}

std::vector<double> segmentStarts(const SegmentWindows& w, double duration_s) {
  std::vector<double> starts{0.0};
  // The last window starts where its second half still scores samples.
  for (double t = w.step_s(); t + w.step_s() <= duration_s + 1e-9; t += w.step_s()) starts.push_back(t);
  return starts;
}

std::size_t segmentOf(const SegmentWindows& w, double t_rel_s, std::size_t window_count) {
  const double k = std::floor(t_rel_s / w.step_s()) - 1.0;
  if (!(k > 0.0)) return 0;
  return std::min(static_cast<std::size_t>(k), window_count - 1);
}

dynamics::Scenario restartedScenario(const dynamics::Scenario& scenario, const FlightTarget& target, double t_rel_s,
                                     double run_s, double rel_pitch_rad, const StartStateOffset& offset) {
  dynamics::Scenario s = scenario;
  if (t_rel_s <= 0.0) {
    s.duration_s = std::min(scenario.duration_s, run_s);
    offset.applyTo(s.initial);
    return s;
  }
  const double t_abs = target.release_time_s + t_rel_s;
  s.release_time_s = t_abs;
  s.initial = initialConditionsAt(target.record, t_abs);
  // The reduction's relative yaw at the restart (nearest sample; NaN -> lines untwisted).
  const auto& t = target.record.time_s;
  const auto it = std::lower_bound(t.begin(), t.end(), t_abs);
  if (it != t.end()) {
    const double yaw = target.reduction.relative_yaw_rad[static_cast<std::size_t>(it - t.begin())];
    if (std::isfinite(yaw)) s.initial.rel_yaw_rad = std::remainder(yaw, 2.0 * M_PI);
  }
  s.initial.rel_pitch_rad = rel_pitch_rad;
  offset.applyTo(s.initial);
  s.duration_s = std::min(run_s, scenario.release_time_s + scenario.duration_s - t_abs);
  return s;
}

namespace {
// One window's run as a track on the flight's samples (NaN outside the run).
ModelTrack windowRun(const dynamics::Scenario& restarted, const dynamics::EffectList& effects, const FlightTarget& target,
                     const CompareOptions& o, double release_time_s) {
  dynamics::Simulator sim(restarted, effects, nullptr, target.inputs);
  replay::DropRecord rec = recordFromSimulation(restarted, sim.run());
  // The run's record keeps the flight's release time, so its samples land on the flight's.
  rec.meta.release_time_s = release_time_s;
  return modelTrackFromRecord(rec, target, o);
}

}  // namespace

double segmentRunSpan_s(const SegmentWindows& w, const CompareOptions& o) { return w.window_s + o.smoothing_window_s; }

bool mayActInRun(const dynamics::EffectList& effects, const dynamics::Scenario& run) {
  const double t0 = run.release_time_s, t1 = run.release_time_s + run.duration_s;
  return std::any_of(effects.begin(), effects.end(),
                     [&](const auto& e) { return e->mayActWithin(run.schedule, t0, t1); });
}

std::vector<double> estimateRestartRelPitch(const dynamics::Scenario& scenario, const FlightTarget& target,
                                            const CompareOptions& o, double window_s, int threads) {
  const SegmentWindows w{window_s, {}};
  validateSegmentWindows(w, scenario);
  const std::vector<double> starts = segmentStarts(w, scenario.duration_s);
  std::vector<double> out(starts.size(), 0.0);
  LmOptions lm;
  lm.max_iterations = 6;
  lm.threads = 1;
  parallelFor(starts.size(), threads, [&](std::size_t k) {
    if (starts[k] <= 0.0) return;  // the release: the scenario's own initial state
    LmProblem p;
    p.names = {"rel_pitch_rad"};
    p.x0 = {0.0};
    p.lower = {-kMaxRestartRelPitch_rad};
    p.upper = {kMaxRestartRelPitch_rad};
    p.fd_step = {1e-3};
    p.residuals = [&](const std::vector<double>& x, std::vector<double>& r) {
      const dynamics::Scenario s = restartedScenario(scenario, target, starts[k], segmentRunSpan_s(w, o), x[0]);
      if (!(s.duration_s * s.output_rate_hz >= 2.0)) {
        r.assign(1, 0.0);
        return true;
      }
      try {
        r = weightedResiduals(target, windowRun(s, {}, target, o, scenario.release_time_s), o).r;
        return true;
      } catch (const dynamics::SimulationError&) {
        return false;
      }
    };
    try {
      out[k] = levenbergMarquardt(p, lm).x[0];
    } catch (const std::exception&) {
      out[k] = 0.0;  // no start that runs: the lines straight, as without estimation
    }
  });
  return out;
}

ModelTrack segmentedTrack(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                          const FlightTarget& target, const CompareOptions& o, const SegmentWindows& w,
                          std::string label, const StartStateOffset& offset, const SegmentReuse* reuse) {
  validateSegmentWindows(w, scenario);
  const std::vector<double> starts = segmentStarts(w, scenario.duration_s);
  ModelTrack out;
  out.label = std::move(label);
  for (auto& c : out.values) c.assign(target.t_rel_s.size(), std::numeric_limits<double>::quiet_NaN());
  const double run_s = segmentRunSpan_s(w, o);
  std::size_t first = 0;  // first target sample not yet scored
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const double rel_pitch = k < w.restart_rel_pitch_rad.size() ? w.restart_rel_pitch_rad[k] : 0.0;
    const dynamics::Scenario s = restartedScenario(scenario, target, starts[k], run_s, rel_pitch, offset);
    if (!(s.duration_s * s.output_rate_hz >= 2.0)) break;
    const bool from_base = reuse && reuse->base &&
                           ((reuse->needed && k < reuse->needed->size() && !(*reuse->needed)[k]) ||
                            (!reuse->changed.empty() && !mayActInRun(reuse->changed, s)));
    ModelTrack run;
    if (!from_base) run = windowRun(s, effects, target, o, scenario.release_time_s);
    const ChannelSeries& values = from_base ? reuse->base->values : run.values;
    for (std::size_t i = first; i < target.t_rel_s.size(); ++i) {
      const std::size_t seg = segmentOf(w, target.t_rel_s[i], starts.size());
      if (seg > k) break;
      first = i + 1;
      if (seg < k) continue;
      for (std::size_t c = 0; c < kChannelCount; ++c) out.values[c][i] = values[c][i];
    }
  }
  return out;
}

}  // namespace pds::analysis
