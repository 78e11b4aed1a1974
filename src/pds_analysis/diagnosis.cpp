#include "pds_analysis/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>

#include "pds_common/angles.hpp"
#include "pds_analysis/aero_fit.hpp"
#include "pds_analysis/noise_floor.hpp"
#include "pds_analysis/record_scenario.hpp"
#include "pds_analysis/segmented_track.hpp"
#include "pds_analysis/start_state_error.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"

namespace pds::analysis {

namespace {
constexpr double kAlphaBin_deg = 10.0;
constexpr int kHeldOutIterations = 8;
// Where an effect acts: samples whose weighted model change exceeds this fraction of the largest.
constexpr double kActsFraction = 0.05;
constexpr double kAeroStep = 0.01;  // finite-difference step of a table coefficient
constexpr int kStartScanPoints = 8;  // intervals of the start scan across a parameter's bounds
// A candidate whose start scan moves the cost by less than this fraction does not act on the flights.
constexpr double kInertRelativeChange = 1e-7;

double sumSquares(const std::vector<double>& r, const std::vector<char>* mask = nullptr) {
  double s = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (!mask || (*mask)[i]) s += r[i] * r[i];
  return s;
}

// Residual entries of one flight, in the order weightedResiduals() writes them.
void residualLayout(DiagnosisFlight& f, const CompareOptions& o) {
  const FlightTarget& t = f.target;
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    if (!(o.weight[c] > 0.0)) continue;
    for (std::size_t i = 0; i < t.compared[c].size(); ++i) {
      if (!std::isfinite(t.compared[c][i])) continue;
      f.r_time_s.push_back(t.t_rel_s[i]);
      f.r_stage.push_back(t.stage[i]);
      f.r_channel.push_back(static_cast<int>(c));
      f.r_alpha_rad.push_back(t.values[index(Channel::kAlphaParafoil)][i]);
    }
  }
}

struct FlightSet {
  const std::vector<DiagnosisFlight>* flights;
  std::vector<std::size_t> use;                  // flights in the fit
  std::vector<const std::vector<char>*> masks;   // per used flight, or null (all entries)
};

// Concatenated residuals of the used flights for a candidate at x (masked entries zeroed).
bool setResiduals(const FlightSet& set, const EffectCandidate& cand, const std::vector<double>& x,
                  const std::vector<dynamics::EffectSpec>& also, const CompareOptions& o, std::vector<double>& r,
                  const aero::AeroTable* table) {
  r.clear();
  std::vector<dynamics::EffectSpec> extra = also;
  extra.push_back(cand.spec(x));
  std::vector<double> rf;
  for (std::size_t k = 0; k < set.use.size(); ++k) {
    if (!flightResiduals((*set.flights)[set.use[k]], extra, o, rf, table)) return false;
    const std::vector<char>* mask = set.masks.empty() ? nullptr : set.masks[k];
    for (std::size_t i = 0; i < rf.size(); ++i) r.push_back(!mask || (*mask)[i] ? rf[i] : 0.0);
  }
  return true;
}

LmProblem candidateProblem(const FlightSet& set, const EffectCandidate& cand, const std::vector<double>& start,
                           const CompareOptions& o) {
  LmProblem p;
  for (const FittedParameter& fp : cand.fitted) {
    p.names.push_back(fp.name);
    p.lower.push_back(fp.lower);
    p.upper.push_back(fp.upper);
    p.fd_step.push_back(1e-3 * (fp.upper - fp.lower));
  }
  p.x0 = start;
  p.residuals = [&set, &cand, &o](const std::vector<double>& x, std::vector<double>& r) {
    return setResiduals(set, cand, x, {}, o, r, nullptr);
  };
  return p;
}

std::vector<double> startOf(const EffectCandidate& c) {
  std::vector<double> x;
  for (const FittedParameter& p : c.fitted) x.push_back(p.start);
  return x;
}

// Effects can flip a drop from one trim to the other, which makes the cost jump: a local fit from
// one start can miss the basin where the effect explains the data. So the fit starts from the best
// of the default values and a coarse scan of the first presence parameter (from its null value
// across its bounds), the others held at their defaults.
// `largest_change`: the largest relative change of the cost over the starts (0: the candidate does
// not act on these flights at all).
std::vector<double> bestStart(const FlightSet& set, const EffectCandidate& cand, const CompareOptions& o, long& sims,
                              double base_cost, double& largest_change) {
  std::vector<std::vector<double>> starts{startOf(cand)};
  for (std::size_t i = 0; i < cand.fitted.size(); ++i) {
    const FittedParameter& fp = cand.fitted[i];
    if (!fp.tests_presence) continue;
    for (int k = 0; k <= kStartScanPoints; ++k) {
      std::vector<double> x = startOf(cand);
      x[i] = fp.lower + (fp.upper - fp.lower) * k / kStartScanPoints;
      starts.push_back(x);
    }
    std::vector<double> x = startOf(cand);
    x[i] = std::clamp(fp.null_value, fp.lower, fp.upper);
    starts.push_back(x);
    break;
  }
  std::vector<double> best = starts.front();
  double best_cost = INFINITY;
  largest_change = 0.0;
  std::vector<double> r;
  for (const auto& x : starts) {
    sims += static_cast<long>(set.use.size());
    if (!setResiduals(set, cand, x, {}, o, r, nullptr)) {
      largest_change = INFINITY;
      continue;
    }
    const double c = sumSquares(r);
    largest_change = std::max(largest_change, std::abs(c - base_cost) / std::max(base_cost, 1e-300));
    if (c < best_cost) {
      best_cost = c;
      best = x;
    }
  }
  return best;
}

// The error the fitted effect removes on data it was not fitted to.
// `estimates` receives the parameters fitted on each training subset.
// `before`: the same flights as the base model has them (the costs the reductions are taken from).
double heldOutReductionPct(const std::vector<DiagnosisFlight>& flights, const std::vector<DiagnosisFlight>& before,
                           const EffectCandidate& cand, const std::vector<double>& x_joint, const DiagnosisOptions& opt,
                           long& sims, std::vector<std::vector<double>>& estimates, long& diverged) {
  LmOptions lm = opt.lm;
  lm.max_iterations = std::min(kHeldOutIterations, opt.lm.max_iterations);
  lm.threads = 1;
  lm.on_iteration = nullptr;
  std::vector<double> reductions;
  if (flights.size() >= 2) {
    for (std::size_t k = 0; k < flights.size(); ++k) {
      FlightSet train{&flights, {}, {}};
      for (std::size_t j = 0; j < flights.size(); ++j)
        if (j != k) train.use.push_back(j);
      const LmResult fit = levenbergMarquardt(candidateProblem(train, cand, x_joint, opt.compare), lm);
      sims += fit.evaluations * static_cast<long>(train.use.size());
      diverged += fit.failed_evaluations;
      estimates.push_back(fit.x);
      std::vector<double> r;
      FlightSet test{&flights, {k}, {}};
      ++sims;
      const double after = setResiduals(test, cand, fit.x, {}, opt.compare, r, nullptr) ? sumSquares(r) : INFINITY;
      const double base = before[k].cost_before;
      reductions.push_back(base > 0.0 ? 100.0 * (base - after) / base : 0.0);
    }
  } else {
    // One flight: fit on alternate windows, score on the others, both ways.
    const DiagnosisFlight& f = flights[0];
    std::vector<char> even(f.r_time_s.size()), odd(f.r_time_s.size());
    for (std::size_t i = 0; i < even.size(); ++i) {
      even[i] = static_cast<long>(std::floor(f.r_time_s[i] / opt.window_s)) % 2 == 0;
      odd[i] = !even[i];
    }
    for (const auto& [train_mask, test_mask] : {std::pair{&even, &odd}, std::pair{&odd, &even}}) {
      FlightSet train{&flights, {0}, {train_mask}};
      const LmResult fit = levenbergMarquardt(candidateProblem(train, cand, x_joint, opt.compare), lm);
      sims += fit.evaluations;
      diverged += fit.failed_evaluations;
      estimates.push_back(fit.x);
      std::vector<double> r0, r1;
      FlightSet none{&flights, {0}, {}};
      if (!flightResiduals(before[0], {}, opt.compare, r0) || !setResiduals(none, cand, fit.x, {}, opt.compare, r1, nullptr)) {
        reductions.push_back(-100.0);
        continue;
      }
      sims += 2;
      const double base = sumSquares(r0, test_mask), after = sumSquares(r1, test_mask);
      reductions.push_back(base > 0.0 ? 100.0 * (base - after) / base : 0.0);
    }
  }
  double mean = 0.0;
  for (double v : reductions) mean += v;
  return reductions.empty() ? 0.0 : mean / static_cast<double>(reductions.size());
}

// The candidate's parameters and the table together, from `start` and the flights' (refitted)
// table; its result in LmResult's terms (evaluations: simulations), the table and the
// confounding (|correlation| of each table entry with the effect's parameters) into `v`.
LmResult jointFit(const std::vector<DiagnosisFlight>& flights, const EffectCandidate& cand, const std::vector<double>& start,
                  const DiagnosisOptions& opt, CandidateVerdict& v) {
  const aero::AeroTable& table = flights[0].scenario.aero;
  FitBounds b = refitBounds(table, opt);
  FittedEffect fe{cand.effect, cand.settings, {}};
  for (std::size_t i = 0; i < cand.fitted.size(); ++i)
    fe.fitted.push_back({cand.fitted[i].name, cand.fitted[i].lower, cand.fitted[i].upper, start[i]});
  b.effects = {fe};
  const AeroFitResult r = fitAeroTable(fitFlightsOf(flights), table, b, refitOptions(opt, 1));
  LmResult out;
  out.cost = r.final_cost;
  out.evaluations = r.simulations + static_cast<long>(flights.size());
  out.failed_evaluations = r.diverged_trials;
  for (const CostPoint& p : r.cost_history) out.cost_history.push_back(p.cost);
  for (const EffectParameterFit& p : r.effect_parameters) {
    out.x.push_back(p.fitted);
    out.std_error.push_back(p.std_error);
    out.at_bound.push_back(p.at_bound);
  }
  v.aero_refitted = true;
  v.table = r.table;
  const std::size_t ne = r.effect_parameters.size(), n = r.fitted_names.size();
  if (static_cast<std::size_t>(r.correlation.rows()) == n)
    for (std::size_t e = 0; e + ne < n; ++e) {
      double best = 0.0;
      for (std::size_t j = n - ne; j < n; ++j) {
        const double c = std::abs(r.correlation(static_cast<Eigen::Index>(e), static_cast<Eigen::Index>(j)));
        if (std::isfinite(c)) best = std::max(best, c);
      }
      v.confounded.emplace_back(r.fitted_names[e], best);
    }
  std::sort(v.confounded.begin(), v.confounded.end(), [](const auto& a, const auto& c) { return a.second > c.second; });
  v.confounded.resize(std::min<std::size_t>(v.confounded.size(), 5));
  return out;
}

// --refit-aero's first step: the table alone, jointly over the flights; the flights then carry the
// refitted table and their cost with it.
std::vector<DiagnosisFlight> refitTable(const std::vector<DiagnosisFlight>& flights, const DiagnosisOptions& opt,
                                        AeroRefit& out) {
  const aero::AeroTable& prior = flights[0].scenario.aero;
  AeroFitOptions a = refitOptions(opt, opt.threads);
  if (opt.progress) a.progress = [&opt](const std::string& s) { opt.progress("aero refit: " + s); };
  const AeroFitResult r = fitAeroTable(fitFlightsOf(flights), prior, refitBounds(prior, opt), a);
  out.done = true;
  out.cost_prior_table = r.initial_cost;
  out.cost_refitted = r.final_cost;
  out.table = r.table;
  out.simulations = r.simulations + static_cast<long>(flights.size());
  for (const CoefficientFit& c : r.coefficients)
    if (c.fitted_flag) out.coefficients.push_back(c.name);
  std::vector<DiagnosisFlight> refitted = flights;
  for (DiagnosisFlight& f : refitted) {
    f.scenario.aero = r.table;
    std::vector<double> res;
    if (!flightResiduals(f, {}, opt.compare, res))
      throw std::runtime_error("the model with the refitted table diverges on flight " + f.target.name);
    f.cost_before = sumSquares(res);
  }
  return refitted;
}

// The flights scored in the segmented view: their cost_before anew, in that view.
std::vector<DiagnosisFlight> inSegmentedView(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt) {
  std::vector<DiagnosisFlight> out = given;
  for (DiagnosisFlight& f : out) {
    validateSegmentWindows({opt.segment_window_s, {}}, f.scenario);
    f.segment_window_s = opt.segment_window_s;
    f.segment_rel_pitch_rad = estimateRestartRelPitch(f.scenario, f.target, opt.compare, opt.segment_window_s, opt.threads);
    std::vector<double> r;
    if (!flightResiduals(f, {}, opt.compare, r))
      throw std::runtime_error("the base model diverges in a segment of flight " + f.target.name + ": nothing to diagnose against");
    f.cost_before = sumSquares(r);
  }
  return out;
}

}  // namespace

std::vector<FitFlight> fitFlightsOf(const std::vector<DiagnosisFlight>& flights) {
  std::vector<FitFlight> out;
  for (const DiagnosisFlight& f : flights) out.push_back(fitFlightFor(f.target, f.scenario));
  return out;
}

FitBounds refitBounds(const aero::AeroTable& table, const DiagnosisOptions& opt) {
  FitBounds b = relativeFitBounds(table, opt.refit_relative, opt.refit_absolute_min);
  if (!opt.refit_coefficients.empty()) restrictFitBounds(b, table, opt.refit_coefficients);
  return b;
}

AeroFitOptions refitOptions(const DiagnosisOptions& opt, int threads) {
  AeroFitOptions a;
  // One LM start, as before pds_fit's basin-keeping starts: the diagnosis reports the basin changes
  // a candidate causes itself (basin_changes), and its many joint fits would run up to 6 starts each.
  a.starts = 1;
  a.compare = opt.compare;
  a.lm = opt.lm;
  a.lm.threads = threads;
  a.lm.on_iteration = nullptr;
  return a;
}

void scoreCandidate(CandidateVerdict& v, const std::vector<std::vector<double>>& subset_estimates,
                    const DiagnosisOptions& opt) {
  // The residual-based standard error (with the start state's part) misses what differs from flight
  // to flight (wind, sensor biases, the model's mismatch): add the jackknife spread of the subset
  // fits (Efron & Stein 1981).
  const double g = static_cast<double>(subset_estimates.size());
  for (std::size_t i = 0; i < v.params.size() && g >= 2.0; ++i) {
    double mean = 0.0, ss = 0.0;
    for (const auto& e : subset_estimates) mean += e[i] / g;
    for (const auto& e : subset_estimates) ss += (e[i] - mean) * (e[i] - mean);
    const double jack_var = (g - 1.0) / g * ss;
    ParameterEstimate& pe = v.params[i];
    pe.std_error = std::sqrt(pe.std_error * pe.std_error + jack_var);
    if (std::isfinite(pe.z)) pe.z = std::abs(pe.value - pe.null_value) / std::max(pe.std_error, 1e-300);
  }
  double best_z = 0.0;
  for (const ParameterEstimate& pe : v.params)
    if (std::isfinite(pe.z)) best_z = std::max(best_z, pe.z);
  v.score = v.held_out_reduction_pct - opt.parameter_penalty_pct * static_cast<double>(v.candidate.fitted.size());
  if (opt.calibration) {
    const double g = clippedHeldOut(v.held_out_reduction_pct);
    const auto own = opt.calibration->held_out_pct.find(v.candidate.label);
    if (own != opt.calibration->held_out_pct.end()) v.null_probability = predictiveExceedance(own->second, g);
    v.null_probability_any = predictiveExceedance(opt.calibration->largest_held_out_pct, g);
    v.significant = v.null_probability_any <= opt.false_alarm_rate;
    return;
  }
  v.significant = best_z >= opt.significance_z && v.held_out_reduction_pct >= opt.min_held_out_reduction_pct;
}

namespace {
CandidateVerdict judge(const std::vector<DiagnosisFlight>& flights, const EffectCandidate& cand, double cost_before,
                       const DiagnosisOptions& opt) {
  CandidateVerdict v;
  v.candidate = cand;
  v.cost_before = cost_before;
  FlightSet all{&flights, {}, {}};
  for (std::size_t k = 0; k < flights.size(); ++k) all.use.push_back(k);
  LmOptions lm = opt.lm;
  lm.threads = 1;  // candidates run in parallel instead
  lm.on_iteration = nullptr;
  LmResult fit;
  long start_sims = 0;
  try {
    double largest_change = 0.0;
    const std::vector<double> start = bestStart(all, cand, opt.compare, start_sims, cost_before, largest_change);
    if (largest_change < kInertRelativeChange && !opt.refit_aero) {
      // Across its whole range the candidate leaves the cost as it is (e.g. a stage these flights'
      // effect-sensitive channels never see): nothing to fit, no gain to judge.
      v.simulations = start_sims;
      v.cost_after = cost_before;
      v.inert = true;
      for (std::size_t i = 0; i < cand.fitted.size(); ++i) {
        const FittedParameter& fp = cand.fitted[i];
        v.params.push_back({fp.name, fp.unit, start[i], NAN, fp.null_value, false, NAN});
      }
      scoreCandidate(v, {}, opt);
      return v;
    }
    if (opt.refit_aero) {
      fit = jointFit(flights, cand, start, opt, v);
    } else {
      fit = levenbergMarquardt(candidateProblem(all, cand, start, opt.compare), lm);
    }
  } catch (const std::exception& e) {
    v.failed = true;
    v.failure = errorText(e);
    v.cost_after = cost_before;
    return v;
  }
  v.simulations = (opt.refit_aero ? fit.evaluations : fit.evaluations * static_cast<long>(flights.size())) + start_sims;
  v.diverged_evaluations = fit.failed_evaluations;
  v.cost_after = fit.cost;
  v.lm_cost_history = fit.cost_history;
  v.cost_reduction_pct = cost_before > 0.0 ? 100.0 * (cost_before - fit.cost) / cost_before : 0.0;
  // The state each run starts from is the record's, noise and all; with the table refitted jointly
  // the Jacobian also holds the table's columns, and this part is not measured.
  std::vector<double> start_var;
  if (!opt.refit_aero) start_var = startStateVariance(flights, {cand.spec(fit.x)}, fit.jacobian, fit.residuals, opt.compare, v.simulations);
  for (std::size_t i = 0; i < cand.fitted.size(); ++i) {
    const FittedParameter& fp = cand.fitted[i];
    ParameterEstimate pe{fp.name, fp.unit, fit.x[i], fit.std_error[i], fp.null_value, fit.at_bound[i], NAN};
    if (i < start_var.size()) {
      pe.start_state_std_error = std::sqrt(start_var[i]);
      pe.std_error = std::hypot(pe.std_error, pe.start_state_std_error);
    }
    if (fp.tests_presence) pe.z = std::abs(pe.value - fp.null_value) / std::max(pe.std_error, 1e-300);
    v.params.push_back(pe);
  }
  std::vector<std::vector<double>> subset_estimates;
  // With the table refitted, the held-out fits keep the candidate's joint table (fitted, like the
  // base's, to all flights) and refit only the effect without the held-out flight; a table that
  // absorbed part of the effect would otherwise count the effect twice. "Before" stays the base's.
  std::vector<DiagnosisFlight> with_joint_table;
  if (v.aero_refitted) {
    with_joint_table = flights;
    for (DiagnosisFlight& f : with_joint_table) f.scenario.aero = v.table;
  }
  try {
    v.held_out_reduction_pct = heldOutReductionPct(v.aero_refitted ? with_joint_table : flights, flights, cand, fit.x,
                                                   opt, v.simulations, subset_estimates, v.diverged_evaluations);
  } catch (const std::exception& e) {  // a held-out fit the model cannot start: this candidate only
    v.failed = true;
    v.failure = std::string("held-out fit: ") + e.what();
    return v;
  }
  scoreCandidate(v, subset_estimates, opt);
  return v;
}

}  // namespace

std::vector<double> fittedValues(const CandidateVerdict& v) {
  std::vector<double> x;
  for (const ParameterEstimate& p : v.params) x.push_back(p.value);
  return x;
}

dynamics::EffectSpec fittedSpec(const CandidateVerdict& v) { return v.candidate.spec(fittedValues(v)); }

namespace {

WhereItActs whereItActs(const std::vector<DiagnosisFlight>& flights, const CandidateVerdict& v, const CompareOptions& o) {
  WhereItActs w;
  std::map<int, double> channel_change;
  double lo_t = INFINITY, hi_t = -INFINITY, lo_a = INFINITY, hi_a = -INFINITY;
  std::vector<int> stages;
  for (const DiagnosisFlight& f : flights) {
    const ModelTrack without = simulateTrack(f.scenario, {}, f.target, o, "without");
    dynamics::Scenario with_s = f.scenario;
    with_s.effects.push_back(fittedSpec(v));
    const ModelTrack with = simulateTrack(with_s, {}, f.target, o, "with");
    const std::size_t n = f.target.t_rel_s.size();
    std::vector<double> change(n, 0.0);
    for (const ChannelInfo& info : channelInfos()) {
      const std::size_t c = index(info.id);
      if (!(o.weight[c] > 0.0)) continue;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = residual(info.id, with.values[c][i], without.values[c][i]) / o.scale[c];
        if (!std::isfinite(d)) continue;
        change[i] += o.weight[c] * d * d;
        channel_change[static_cast<int>(c)] += o.weight[c] * d * d;
      }
    }
    const double peak = *std::max_element(change.begin(), change.end());
    if (!(peak > 0.0)) continue;
    for (std::size_t i = 0; i < n; ++i) {
      if (change[i] < kActsFraction * peak) continue;
      lo_t = std::min(lo_t, f.target.record.time_s[i]);
      hi_t = std::max(hi_t, f.target.record.time_s[i]);
      const double a = f.target.values[index(Channel::kAlphaParafoil)][i];
      if (std::isfinite(a)) {
        lo_a = std::min(lo_a, a);
        hi_a = std::max(hi_a, a);
      }
      if (std::find(stages.begin(), stages.end(), f.target.stage[i] + 1) == stages.end()) stages.push_back(f.target.stage[i] + 1);
    }
  }
  std::sort(stages.begin(), stages.end());
  w.stages = stages;
  w.t_start_s = std::isfinite(lo_t) ? lo_t : 0.0;
  w.t_end_s = std::isfinite(hi_t) ? hi_t : 0.0;
  w.alpha_lo_deg = std::isfinite(lo_a) ? lo_a * kRadToDeg : 0.0;
  w.alpha_hi_deg = std::isfinite(hi_a) ? hi_a * kRadToDeg : 0.0;
  std::vector<std::pair<double, int>> ranked;
  for (const auto& [c, s] : channel_change) ranked.emplace_back(-s, c);
  std::sort(ranked.begin(), ranked.end());
  for (const auto& [s, c] : ranked) w.channels.push_back(channelInfos()[static_cast<std::size_t>(c)].name);
  return w;
}

// |correlation| of the effect's Jacobian columns with each table coefficient's, at the fit.
std::vector<std::pair<std::string, double>> confounding(const std::vector<DiagnosisFlight>& flights,
                                                        const CandidateVerdict& v, const DiagnosisOptions& opt,
                                                        long& sims) {
  FlightSet all{&flights, {}, {}};
  for (std::size_t k = 0; k < flights.size(); ++k) all.use.push_back(k);
  const std::vector<double> x = fittedValues(v);
  std::vector<double> r0;
  if (!setResiduals(all, v.candidate, x, {}, opt.compare, r0, nullptr)) return {};
  const std::size_t m = r0.size(), np = x.size();
  Eigen::MatrixXd Je(m, np);
  const aero::AeroTable& table = flights[0].scenario.aero;
  const std::vector<aero::TableEntry> entries = table.entries();
  Eigen::MatrixXd Ja(m, entries.size());
  parallelFor(np + entries.size(), opt.threads, [&](std::size_t j) {
    std::vector<double> r;
    bool ok;
    if (j < np) {
      std::vector<double> xj = x;
      const FittedParameter& fp = v.candidate.fitted[j];
      const double h = (xj[j] + 1e-3 * (fp.upper - fp.lower) <= fp.upper ? 1.0 : -1.0) * 1e-3 * (fp.upper - fp.lower);
      xj[j] += h;
      ok = setResiduals(all, v.candidate, xj, {}, opt.compare, r, nullptr);
      for (std::size_t i = 0; i < m; ++i) Je(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = ok ? (r[i] - r0[i]) / h : 0.0;
    } else {
      aero::AeroTable t = table;
      const aero::TableEntry& e = entries[j - np];
      t.setValue(e, t.value(e) + kAeroStep);
      ok = setResiduals(all, v.candidate, x, {}, opt.compare, r, &t);
      for (std::size_t i = 0; i < m; ++i)
        Ja(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j - np)) = ok ? (r[i] - r0[i]) / kAeroStep : 0.0;
    }
  });
  sims += static_cast<long>((np + entries.size() + 1) * flights.size());
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    double best = 0.0;
    const double na = Ja.col(static_cast<Eigen::Index>(e)).norm();
    for (std::size_t j = 0; j < np; ++j) {
      const double ne = Je.col(static_cast<Eigen::Index>(j)).norm();
      if (na > 0.0 && ne > 0.0) best = std::max(best, std::abs(Ja.col(static_cast<Eigen::Index>(e)).dot(Je.col(static_cast<Eigen::Index>(j)))) / (na * ne));
    }
    out.emplace_back(entries[e].name, best);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  out.resize(std::min<std::size_t>(out.size(), 5));
  return out;
}

void signature(const std::vector<DiagnosisFlight>& flights, const CompareOptions& o, DiagnosisResult& res) {
  SignatureTally tally;
  for (const DiagnosisFlight& f : flights) {
    std::vector<double> r;
    if (!flightResiduals(f, {}, o, r)) continue;
    for (std::size_t i = 0; i < r.size() && i < f.r_channel.size(); ++i)
      tally.add(channelInfos()[static_cast<std::size_t>(f.r_channel[i])].name, f.r_stage[i], f.r_alpha_rad[i], r[i] * r[i]);
  }
  tally.into(res);
}
}  // namespace

void SignatureTally::add(const std::string& channel, int stage, double alpha_rad, double cost) {
  by_channel[channel] += cost;
  by_stage[stage < 0 ? std::string("before stage 1") : "stage " + std::to_string(stage + 1)] += cost;
  if (!std::isfinite(alpha_rad)) return;
  const double lo = kAlphaBin_deg * std::floor(alpha_rad * kRadToDeg / kAlphaBin_deg);
  std::ostringstream bin;
  bin << lo << ".." << lo + kAlphaBin_deg << " deg";
  by_alpha[bin.str()] += cost;
}

void SignatureTally::into(DiagnosisResult& res) const {
  auto sorted = [](const std::map<std::string, double>& m) {
    std::vector<std::pair<std::string, double>> v(m.begin(), m.end());
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return v;
  };
  res.channel_cost = sorted(by_channel);
  res.stage_cost = sorted(by_stage);
  res.alpha_bin_cost = sorted(by_alpha);
}

const char* domainName(DiagnosisDomain d) {
  switch (d) {
    case DiagnosisDomain::kTrajectory: return "trajectory";
    case DiagnosisDomain::kEquationError: return "equation_error";
    case DiagnosisDomain::kSegmented: return "segmented";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, DiagnosisDomain d) { return os << domainName(d); }

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kEffectFound: return "effect_found";
    case Verdict::kNoMissingEffect: return "no_missing_effect";
    case Verdict::kUnexplained: return "unexplained";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& os, Verdict v) { return os << verdictName(v); }

std::optional<DiagnosisDomain> domainByName(const std::string& name) {
  for (DiagnosisDomain d : {DiagnosisDomain::kTrajectory, DiagnosisDomain::kEquationError, DiagnosisDomain::kSegmented})
    if (name == domainName(d)) return d;
  return std::nullopt;
}

CompareOptions diagnosisCompareOptions() {
  CompareOptions o;
  o.exclude_unreliable_wind = false;
  return o;
}

bool flightResiduals(const DiagnosisFlight& f, const std::vector<dynamics::EffectSpec>& extra, const CompareOptions& o,
                     std::vector<double>& r, const aero::AeroTable* table, const StartStateOffset* offset) {
  throwIfInterrupted();
  dynamics::Scenario s = f.scenario;
  s.effects.insert(s.effects.end(), extra.begin(), extra.end());
  if (table) s.aero = *table;
  try {
    WeightedResiduals w;
    if (f.segment_window_s > 0.0) {
      const SegmentWindows windows{f.segment_window_s, f.segment_rel_pitch_rad};
      w = weightedResiduals(
          f.target, segmentedTrack(s, {}, f.target, o, windows, "model (segmented)", offset ? *offset : StartStateOffset{}), o);
    } else {
      if (offset) offset->applyTo(s.initial);
      w = evaluateModel(s, {}, f.target, o);
    }
    r = std::move(w.r);
    return true;
  } catch (const dynamics::SimulationError&) {
    return false;
  }
}

DiagnosisFlight prepareDiagnosisFlight(const dynamics::Scenario& base, replay::DropRecord record, const CompareOptions& o) {
  DiagnosisFlight f;
  f.target = prepareFlight(std::move(record), o);
  residualLayout(f, o);
  const WeightedResiduals noise = noiseFloor(f.target, o);
  f.noise_cost = noise.cost;
  for (std::size_t c = 0; c < kChannelCount; ++c) f.noise_channel_rms[c] = std::sqrt(noise.channel_nmse[c]) * o.scale[c];
  f.flight_trim = flightTrim(f.target, base.trim_split_alpha_rad);
  return rebaseDiagnosisFlight(f, base, o);
}

DiagnosisFlight rebaseDiagnosisFlight(DiagnosisFlight f, const dynamics::Scenario& base, const CompareOptions& o) {
  throwIfInterrupted();
  f.notes.clear();
  f.scenario = scenarioForRecord(base, f.target.record, f.target.reduction, &f.notes);
  std::vector<double> r;
  try {
    const ModelTrack track = simulateTrack(f.scenario, {}, f.target, o);
    f.model_trim = *track.trim;
    r = weightedResiduals(f.target, track, o).r;
  } catch (const dynamics::SimulationError&) {
    throw std::runtime_error("the base model diverges on flight " + f.target.name + ": nothing to diagnose against");
  }
  if (r.size() != f.r_time_s.size())
    throw std::logic_error("diagnosis: residual layout of flight " + f.target.name + " does not match the comparison");
  f.cost_before = sumSquares(r);
  return f;
}

std::vector<CandidateVerdict> judgeCandidates(const std::vector<EffectCandidate>& candidates, const DiagnosisOptions& opt,
                                              const std::function<CandidateVerdict(const EffectCandidate&)>& judge_one) {
  std::vector<CandidateVerdict> ranking(candidates.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallelFor(candidates.size(), opt.threads, [&](std::size_t i) {
    ranking[i] = judge_one(candidates[i]);
    if (opt.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      std::ostringstream s;
      s.precision(3);
      s << "[" << ++done << "/" << candidates.size() << "] " << candidates[i].label << ": cost " << ranking[i].cost_after
        << " (" << ranking[i].cost_reduction_pct << "% fitted, " << ranking[i].held_out_reduction_pct << "% held out)";
      opt.progress(s.str());
    }
  });
  rankCandidates(ranking);
  return ranking;
}

void rankCandidates(std::vector<CandidateVerdict>& ranking) {
  std::stable_sort(ranking.begin(), ranking.end(), [](const CandidateVerdict& a, const CandidateVerdict& b) {
    if (a.failed != b.failed) return !a.failed;
    return a.score > b.score;
  });
}

void concludeDiagnosis(DiagnosisResult& res, const DiagnosisOptions& opt) {
  // The equation-error view's floor (what it leaves on the model's own drops) is approximate: the
  // model's drops do not fly the flights' paths. There a significant candidate is reported even
  // under the floor, and the floor only decides between no missing effect and unexplained.
  const bool view = res.view_floor_cost > 0.0;
  const bool lead_significant = !res.ranking.empty() && res.ranking.front().significant;
  const bool at_noise = res.cost_before <= opt.noise_factor * (res.view_floor_cost + res.noise_cost);
  std::ostringstream why;
  why.precision(3);
  if (at_noise && !(view && lead_significant)) {
    res.verdict = Verdict::kNoMissingEffect;
    why << "the base model's cost " << res.cost_before << " is within " << opt.noise_factor << "x the noise floor "
        << res.noise_cost << " (the cost a perfect model would score against these flights' sensor noise)";
    if (view)
      why << " plus what this view leaves on the model's own simulated drops of these flights (" << res.view_floor_cost
          << "), and no candidate is significant";
  } else if (!res.ranking.empty() && res.ranking.front().significant) {
    res.verdict = Verdict::kEffectFound;
    const CandidateVerdict& lead = res.ranking.front();
    why << lead.candidate.label << " removes " << lead.cost_reduction_pct << "% of the cost (" << lead.held_out_reduction_pct
        << "% on held-out data)";
  } else {
    res.verdict = Verdict::kUnexplained;
    why << "the base model's cost " << res.cost_before << " is "
        << res.cost_before / std::max(res.noise_cost + res.view_floor_cost, 1e-300) << "x the noise floor"
        << (view ? " (with the view's own floor)" : "") << " and no candidate removes it significantly; the residual is carried by "
        << (res.channel_cost.empty() ? std::string("?") : res.channel_cost.front().first) << " in "
        << (res.stage_cost.empty() ? std::string("?") : res.stage_cost.front().first);
  }
  if (opt.calibration) {
    why << "; calibrated on " << opt.calibration->largest_held_out_pct.size() << " null pairs (" << opt.calibration->source
        << "): a held-out gain above " << predictiveBound(opt.calibration->largest_held_out_pct, opt.false_alarm_rate)
        << "% appears with no effect present with probability " << opt.false_alarm_rate;
    if (!res.ranking.empty() && std::isfinite(res.ranking.front().null_probability_any))
      why << ", the leader's " << res.ranking.front().held_out_reduction_pct << "% with probability "
          << res.ranking.front().null_probability_any;
  } else {
    why << "; uncalibrated: fixed thresholds (z >= " << opt.significance_z << ", held out >= "
        << opt.min_held_out_reduction_pct << "%) set on pds_sim's own flights";
  }
  if (res.aero_refit.done)
    why << " (judged against the table refitted alone: cost " << res.aero_refit.cost_prior_table << " with the prior table, "
        << res.aero_refit.cost_refitted << " refitted, " << res.aero_refit.coefficients.size() << " entries)";
  res.explanation = why.str();
}

void requireCalibrationFits(const DiagnosisOptions& opt) {
  if (!opt.calibration) return;
  const NullCalibration& c = *opt.calibration;
  if (c.domain != domainName(opt.domain))
    throw InputError(c.source, "key domain",
                     "measured in the " + c.domain + " domain; this run's is " + domainName(opt.domain) +
                         " (give a calibration of that domain or --calibration none)");
  if (opt.domain == DiagnosisDomain::kSegmented && c.segment_window_s != opt.segment_window_s)
    throw InputError(c.source, "key segment_window_s",
                     "measured with " + shortNumber(c.segment_window_s) + " s windows; this run's are " +
                         shortNumber(opt.segment_window_s) + " s (--segment-window-s or --calibration none)");
  if (c.parafoil_pitch != replay::name(opt.compare.parafoil_pitch))
    throw InputError(c.source, "key parafoil_pitch",
                     "measured on flights reduced with --parafoil-pitch " + c.parafoil_pitch + "; this run's is " +
                         replay::name(opt.compare.parafoil_pitch) + " (give a calibration made with it or --calibration none)");
}

DiagnosisResult diagnose(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt) {
  if (opt.domain == DiagnosisDomain::kEquationError) return diagnoseEquationError(given, opt);
  const auto t0 = std::chrono::steady_clock::now();
  if (given.empty()) throw std::invalid_argument("diagnose: no flight given");
  requireCalibrationFits(opt);
  DiagnosisResult res;
  res.domain = opt.domain;
  std::vector<DiagnosisFlight> in_view;
  if (opt.domain == DiagnosisDomain::kSegmented) in_view = inSegmentedView(given, opt);
  const std::vector<DiagnosisFlight>& viewed = opt.domain == DiagnosisDomain::kSegmented ? in_view : given;
  std::vector<DiagnosisFlight> refitted;
  if (opt.refit_aero) refitted = refitTable(viewed, opt, res.aero_refit);
  const std::vector<DiagnosisFlight>& flights = opt.refit_aero ? refitted : viewed;
  std::size_t stages = 0;
  for (const DiagnosisFlight& f : flights) {
    res.cost_before += f.cost_before;
    res.noise_cost += f.noise_cost;
    res.flight_cost_before.push_back(f.cost_before);
    stages = std::max(stages, f.target.stage_count);
  }
  signature(flights, opt.compare, res);
  const std::vector<EffectCandidate> candidates = enumerateCandidates(stages, opt.only_effects, flights[0].scenario.effects);
  if (opt.progress) {
    std::ostringstream s;
    s << "base model: cost " << res.cost_before << " (noise floor " << res.noise_cost << ") over " << flights.size()
      << " flight(s); trying " << candidates.size() << " candidate effects";
    opt.progress(s.str());
  }
  res.ranking = judgeCandidates(candidates, opt, [&](const EffectCandidate& c) {
    return judge(flights, c, res.cost_before, opt);
  });
  res.simulations = res.aero_refit.simulations;
  for (const CandidateVerdict& v : res.ranking) res.simulations += v.simulations;
  concludeDiagnosis(res, opt);
  if (res.verdict == Verdict::kEffectFound) {
    CandidateVerdict& lead = res.ranking.front();
    if (opt.progress) opt.progress("leader " + lead.candidate.label + ": locating it and its confounding with the table");
    lead.acts = whereItActs(flights, lead, opt.compare);
    if (!lead.aero_refitted) lead.confounded = confounding(flights, lead, opt, res.simulations);
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace pds::analysis
