#include "pds_dynamics/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "pds_common/angles.hpp"
#include "pds_dynamics/effect_registry.hpp"

namespace pds::dynamics {

namespace {
// Beyond these the drop has diverged (the canopy tumbles or the solver blew up).
constexpr double kMaxBodyRate_radps = 30.0;
constexpr double kMaxAirspeed_mps = 400.0;
// The vehicle swung (pitch) or rolled over the confluence point past this.
constexpr double kMaxHingeAngle_rad = 170.0 * M_PI / 180.0;
// Slack lines that let the canopy fall this share of their length toward the vehicle are no longer
// lines stiff in bending, as the model has them.
constexpr double kMaxSlackShareOfLineLength = 0.5;

// Kinks closer than this to an output time are met at the output time (avoids sub-ulp steps).
constexpr double kTimeEps_s = 1e-9;

bool isKink(double t, const std::optional<double>& k) { return k && std::abs(*k - t) <= kTimeEps_s; }

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

namespace {
// The settled trim over the samples in the last `window_s` of `samples` (each with .t_s, .alpha_rad).
template <class Samples>
TrimOutcome trimOver(const Samples& samples, double window_s, double split_alpha_rad) {
  TrimOutcome out;
  if (samples.empty()) return out;
  const double t_end = samples.back().t_s;
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (const auto& s : samples) {
    if (s.t_s < t_end - window_s || !std::isfinite(s.alpha_rad)) continue;
    sum += s.alpha_rad;
    lo = std::min(lo, s.alpha_rad);
    hi = std::max(hi, s.alpha_rad);
    ++n;
  }
  out.settled_alpha_rad = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  out.alpha_spread_rad = n ? hi - lo : std::numeric_limits<double>::quiet_NaN();
  out.high_trim = out.settled_alpha_rad > split_alpha_rad;
  out.window_start_s = t_end - window_s;
  out.window_end_s = t_end;
  return out;
}

struct AlphaSample {
  double t_s, alpha_rad;
};
}  // namespace

TrimOutcome settledTrim(const std::vector<ModelSnapshot>& samples, double window_s, double split_alpha_rad) {
  return trimOver(samples, window_s, split_alpha_rad);
}

TrimOutcome settledTrim(const std::vector<double>& t_s, const std::vector<double>& alpha_rad, double window_s,
                        double split_alpha_rad) {
  if (t_s.size() != alpha_rad.size()) throw std::invalid_argument("settledTrim: as many times as alphas needed");
  std::vector<AlphaSample> samples(t_s.size());
  for (std::size_t i = 0; i < t_s.size(); ++i) samples[i] = {t_s[i], alpha_rad[i]};
  return trimOver(samples, window_s, split_alpha_rad);
}

namespace {
EffectList scenarioEffects(const Scenario& scenario, EffectList extra, const std::shared_ptr<const FlightInputs>& flight) {
  EffectList out;
  for (const auto& spec_effect : createEffects(scenario.effects, scenario.source)) {
    std::shared_ptr<Effect> e = spec_effect->clone();
    if (flight) e->bindFlightInputs(flight);
    out.push_back(std::move(e));
  }
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}
}  // namespace

Simulator::Simulator(const Scenario& scenario, EffectList extra_effects, std::unique_ptr<StageSource> stages,
                     std::shared_ptr<const FlightInputs> flight)
    : model_(scenario, scenarioEffects(scenario, std::move(extra_effects), flight)),
      stages_(stages ? std::move(stages) : std::make_unique<LocalStageSource>(scenario.schedule)),
      integrator_(model_.stateSize(),
                  [this](double t, const double* x, double* xdot) {
                    model_.derivatives(t, x, {&stages_->realised()}, xdot);
                  },
                  scenario.integrator) {}

ModelSnapshot Simulator::makeSnapshot() {
  ModelSnapshot s = model_.snapshot(t_s_, x_.data(), {&stages_->realised()});
  if (s.aero_out_of_range) ++out_of_range_samples_;
  return s;
}

void Simulator::enableTableSensitivities(std::vector<aero::TableEntry> entries, const std::vector<double>& value_scales) {
  if (entries.empty()) return;
  sens_entries_ = std::move(entries);
  sens_scales_ = value_scales;
  integrator_.enableSensitivities(
      static_cast<int>(sens_entries_.size()),
      [this](double t, const double* x, const double* xdot, int j, const double* s_j, double* sdot_j) {
        sensitivityRhs(t, x, xdot, j, s_j, sdot_j);
      },
      sens_scales_);
}

// d/dt (dx/dp_j) = (df/dx) s_j + df/dp_j, as one directional difference of the right-hand side
// along (s_j, e_j), the difference quotient CVODES itself would use (CVODES guide, "Forward
// sensitivity analysis", DQ approximation). The step moves no state by more than kSensDelta of its
// size and the entry by kSensDelta of its scale; the forces are linear in the table values.
void Simulator::sensitivityRhs(double t, const double* x, const double* xdot, int j, const double* s_j, double* sdot_j) {
  constexpr double kSensDelta = 1e-7;
  const std::size_t jj = static_cast<std::size_t>(j);
  double worst = 1.0 / sens_scales_[jj];
  const int n = model_.stateSize();
  for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(s_j[i]) / (std::abs(x[i]) + 1.0));
  const double sigma = kSensDelta / worst;
  StateVector xp = StateVector::Zero(), fp;
  for (int i = 0; i < n; ++i) xp[i] = x[i] + sigma * s_j[i];
  const aero::TableEntry& e = sens_entries_[jj];
  const double v0 = model_.scenario().aero.value(e);
  model_.setTableValue(e, v0 + sigma);
  try {
    model_.derivatives(t, xp.data(), {&stages_->realised()}, fp.data());
  } catch (...) {
    model_.setTableValue(e, v0);
    throw;
  }
  model_.setTableValue(e, v0);
  ++sens_rhs_evaluations_;
  for (int i = 0; i < n; ++i) sdot_j[i] = (fp[i] - xdot[i]) / sigma;
}

void Simulator::keepSensitivitySample() {
  if (sens_entries_.empty()) return;
  sample_t_s_.push_back(t_s_);
  sample_states_.push_back(x_);
  const std::vector<double>& s = integrator_.sensitivities();
  sample_sens_.insert(sample_sens_.end(), s.begin(), s.end());
}

std::vector<ModelSnapshot> Simulator::linearisedSamples(std::size_t j, double h) const {
  std::vector<ModelSnapshot> out;
  linearisedSamples(j, h, out);
  return out;
}

void Simulator::linearisedSamples(std::size_t j, double h, std::vector<ModelSnapshot>& out) const {
  if (j >= sens_entries_.size()) throw std::out_of_range("Simulator::linearisedSamples: no sensitivity " + std::to_string(j));
  PdsModel moved = model_;
  const aero::TableEntry& e = sens_entries_[j];
  moved.setTableValue(e, model_.scenario().aero.value(e) + h);
  const int n = model_.stateSize();
  const std::size_t per_sample = sens_entries_.size() * static_cast<std::size_t>(n);
  out.resize(sample_states_.size());
  for (std::size_t k = 0; k < sample_states_.size(); ++k) {
    StateVector x = sample_states_[k];
    const double* s = sample_sens_.data() + k * per_sample + j * static_cast<std::size_t>(n);
    for (int i = 0; i < n; ++i) x[i] += h * s[i];
    out[k] = moved.snapshot(sample_t_s_[k], x.data(), {&stages_->realised()});
  }
}

void Simulator::fireDueStages(double t_s, double q_pa) {
  const auto fired = stages_->update(t_s, {q_pa});
  events_.insert(events_.end(), fired.begin(), fired.end());
  if (!fired.empty()) integrator_.restart(t_s, x_.data());
}

const ModelSnapshot& Simulator::start() {
  const Scenario& sc = model_.scenario();
  x_ = model_.initialState();
  t_s_ = sc.release_time_s;
  k_ = 0;
  n_outputs_ = static_cast<long>(std::floor(sc.duration_s * sc.output_rate_hz + 1e-9));
  done_ = n_outputs_ == 0;
  integrator_.restart(t_s_, x_.data());
  last_ = makeSnapshot();
  fireDueStages(t_s_, last_.q_pa);
  last_ = makeSnapshot();
  checkHealth(last_);
  sample_t_s_.clear();
  sample_states_.clear();
  sample_sens_.clear();
  if (!sens_entries_.empty()) {
    // One block for the whole run: a vector per sample cost a page fault each.
    const std::size_t samples = static_cast<std::size_t>(n_outputs_) + 1;
    sample_t_s_.reserve(samples);
    sample_states_.reserve(samples);
    sample_sens_.reserve(samples * sens_entries_.size() * static_cast<std::size_t>(model_.stateSize()));
  }
  keepSensitivitySample();
  return last_;
}

const ModelSnapshot& Simulator::step() {
  if (done_) throw std::logic_error("Simulator::step called after the drop ended");
  const Scenario& sc = model_.scenario();
  const double t_next = sc.release_time_s + static_cast<double>(k_ + 1) / sc.output_rate_hz;
  const double t_end = sc.release_time_s + static_cast<double>(n_outputs_) / sc.output_rate_hz;
  try {
    while (t_s_ < t_next) {
      // The next kink of S'(t): a time-triggered stage start or the end of the current ramp.
      // CVODE may step freely up to it (outputs are interpolated) but not across it.
      std::optional<double> kink;
      auto consider = [&](const std::optional<double>& k) {
        if (k && *k > t_s_ + kTimeEps_s && (!kink || *k < *kink)) kink = k;
      };
      consider(stages_->nextTimedStart());
      const staging::StageSchedule& realised = stages_->realised();
      std::optional<double> ramp_end;
      if (!realised.stages.empty()) ramp_end = realised.stages.back().start_s + realised.stages.back().inflate_s;
      consider(ramp_end);
      for (const auto& e : model_.effects())
        for (double t : e->switchTimes(realised)) consider(t);
      if (kink && *kink < t_next - kTimeEps_s) {
        integrator_.advanceTo(*kink, *kink, x_.data());
        t_s_ = *kink;
        const std::size_t fired_before = events_.size();
        fireDueStages(t_s_, model_.snapshot(t_s_, x_.data(), {&realised}).q_pa);
        if (events_.size() == fired_before) integrator_.restart(t_s_, x_.data());
        continue;
      }
      integrator_.advanceTo(t_next, kink ? std::max(*kink, t_next) : std::max(t_end, t_next), x_.data());
      t_s_ = t_next;
      if (isKink(t_next, kink)) integrator_.restart(t_s_, x_.data());
    }
  } catch (const IntegrationError& e) {
    failIntegration(e);
  }
  ++k_;
  t_s_ = t_next;
  last_ = makeSnapshot();
  const std::size_t fired_before = events_.size();
  fireDueStages(t_s_, last_.q_pa);
  if (events_.size() != fired_before) last_ = makeSnapshot();
  checkHealth(last_);
  keepSensitivitySample();
  if (k_ >= n_outputs_) {
    done_ = true;
    ended_by_ = "duration";
  } else if (-last_.vehicle_pos_ned.z() <= 0.0) {
    done_ = true;
    ended_by_ = "ground";
  }
  return last_;
}

void Simulator::checkHealth(const ModelSnapshot& s) const {
  // Runs at every output sample: no stream is built unless something went bad.
  std::string bad;
  double value = 0.0;
  std::string why;
  for (int i = 0; i < model_.stateSize(); ++i)
    if (!std::isfinite(x_[i])) {
      bad = stateName(i);
      value = x_[i];
      why = "is not finite";
      break;
    }
  if (bad.empty()) {
    for (int i = 0; i < 3; ++i)
      if (std::abs(x_[State::kOmega + i]) > kMaxBodyRate_radps) {
        bad = stateName(State::kOmega + i);
        value = x_[State::kOmega + i];
        why = "exceeds " + formatNumber(kMaxBodyRate_radps) + " rad/s: the canopy is tumbling";
        break;
      }
  }
  if (bad.empty() && s.airspeed_mps > kMaxAirspeed_mps) {
    bad = "airspeed_mps";
    value = s.airspeed_mps;
    why = "exceeds " + formatNumber(kMaxAirspeed_mps) + " m/s";
  }
  if (bad.empty() && std::abs(x_[State::kRelPitch]) > kMaxHingeAngle_rad) {
    bad = stateName(State::kRelPitch);
    value = x_[State::kRelPitch];
    why = "exceeds " + formatNumber(kMaxHingeAngle_rad * kRadToDeg) +
          " deg: the vehicle swung over the confluence point";
  }
  if (bad.empty() && std::abs(x_[State::kRelRoll]) > kMaxHingeAngle_rad) {
    bad = stateName(State::kRelRoll);
    value = x_[State::kRelRoll];
    why = "exceeds " + formatNumber(kMaxHingeAngle_rad * kRadToDeg) + " deg: the vehicle rolled over the confluence point";
  }
  const double line_length_m = model_.scenario().parafoil.line_length_m;
  if (bad.empty() && model_.scenario().lines.elastic() &&
      x_[State::kLineStretch] < -kMaxSlackShareOfLineLength * line_length_m) {
    bad = stateName(State::kLineStretch);
    value = x_[State::kLineStretch];
    why = "is below -" + formatNumber(kMaxSlackShareOfLineLength * line_length_m) +
          " m: the slack lines let the canopy fall halfway to the vehicle";
  }
  if (bad.empty()) return;
  std::ostringstream msg;
  msg << "simulation '" << model_.scenario().name << "' diverged at t = " << t_s_ << " s in stage " << s.stage + 1
      << ": state " << bad << " = " << value << " " << why;
  throw SimulationError(msg.str(), t_s_, s.stage, bad);
}

void Simulator::failIntegration(const IntegrationError& e) const {
  const int stage = staging::stageIndexAt(stages_->realised(), e.t_s());
  std::string bad = "none (all finite)";
  for (int i = 0; i < model_.stateSize(); ++i)
    if (!std::isfinite(x_[i])) {
      bad = stateName(i);
      break;
    }
  std::ostringstream msg;
  msg << "simulation '" << model_.scenario().name << "' failed at t = " << e.t_s() << " s in stage " << stage + 1
      << " (last good output t = " << t_s_ << " s, bad state: " << bad << "): " << e.what();
  throw SimulationError(msg.str(), e.t_s(), stage, bad);
}

SimulationResult Simulator::run(const std::function<void(const ModelSnapshot&)>& on_sample) {
  SimulationResult result;
  const Scenario& sc = model_.scenario();
  result.samples.reserve(static_cast<std::size_t>(sc.duration_s * sc.output_rate_hz) + 2);
  result.samples.push_back(start());
  if (on_sample) on_sample(result.samples.back());
  while (!done_) {
    result.samples.push_back(step());
    if (on_sample) on_sample(result.samples.back());
  }
  result.summary = summary(settledTrim(result.samples, kSettlingWindow_s, sc.trim_split_alpha_rad));
  return result;
}

SimulationSummary Simulator::runSummary(const std::function<void(const ModelSnapshot&)>& on_sample) {
  const Scenario& sc = model_.scenario();
  std::vector<AlphaSample> alpha;
  alpha.reserve(static_cast<std::size_t>(sc.duration_s * sc.output_rate_hz) + 2);
  for (const ModelSnapshot* s = &start();; s = &step()) {
    alpha.push_back({s->t_s, s->alpha_rad});
    if (on_sample) on_sample(*s);
    if (done_) break;
  }
  return summary(trimOver(alpha, kSettlingWindow_s, sc.trim_split_alpha_rad));
}

SimulationSummary Simulator::summary(const TrimOutcome& trim) const {
  SimulationSummary out;
  out.stage_events = events_;
  out.trim = trim;
  out.rhs_evaluations = integrator_.rhsEvaluations();
  out.steps = integrator_.steps();
  out.aero_out_of_range_samples = out_of_range_samples_;
  out.sensitivity_rhs_evaluations = sens_rhs_evaluations_;
  out.ended_by = ended_by_;
  return out;
}

}  // namespace pds::dynamics
