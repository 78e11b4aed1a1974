#include "pds_analysis/identification/diagnosis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <sstream>

#include "pds_common/angles.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/candidate_judge.hpp"
#include "pds_analysis/identification/fit_problem.hpp"
#include "pds_analysis/comparison/noise_floor.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/segmented_track.hpp"
#include "pds_analysis/identification/start_state_error.hpp"
#include "pds_analysis/identification/view_combination.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"

namespace pds::analysis {

namespace {
constexpr double kAlphaBin_deg = 10.0;

double sumSquares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

// A table refit stops restarting when a restart gains less than this fraction of the cost.
constexpr double kRefitRestartGain = 0.01;
constexpr int kMaxRefitRuns = 8;

// The candidate's parameters and the table together, from `start` and the flights' table, within
// the refit's bounds around the prior (bounds around the flights' refitted table would let every
// candidate carry the table further than its base could go, and call that its gain).
TableJointFit jointFit(const std::vector<DiagnosisFlight>& flights, const EffectCandidate& cand, const std::vector<double>& start,
                       const aero::AeroTable& prior, const DiagnosisOptions& opt) {
  const aero::AeroTable& table = flights[0].scenario.aero;
  FitBounds b = refitBounds(prior, opt);
  FittedEffect fe = fittedEffectOf(cand);
  for (std::size_t i = 0; i < fe.fitted.size(); ++i) fe.fitted[i].start = start[i];
  b.effects = {fe};
  const AeroFitResult r = fitAeroTable(fitFlightsOf(flights), table, b, refitOptions(opt, 1));
  TableJointFit out;
  out.fit.cost = r.final_cost;
  out.fit.evaluations = r.simulations + static_cast<long>(flights.size());
  out.fit.failed_evaluations = r.diverged_trials;
  for (const CostPoint& p : r.cost_history) out.fit.cost_history.push_back(p.cost);
  for (const EffectParameterFit& p : r.effect_parameters) {
    out.fit.x.push_back(p.fitted);
    out.fit.std_error.push_back(p.std_error);
    out.fit.at_bound.push_back(p.at_bound);
  }
  out.table = r.table;
  const std::vector<std::string> table_names(r.fitted_names.begin(),
                                             r.fitted_names.end() - static_cast<long>(r.effect_parameters.size()));
  out.confounded = confoundingFromCovariance(r.covariance, table_names);
  return out;
}

// The names of some of the flights, comma-separated.
std::string flightNames(const std::vector<DiagnosisFlight>& flights, const std::vector<std::size_t>& which) {
  std::string out;
  for (std::size_t k : which) out += (out.empty() ? "" : ", ") + flights.at(k).target.name;
  return out;
}

// Some of the flights, each flying `table`.
std::vector<DiagnosisFlight> flightsWith(const std::vector<DiagnosisFlight>& flights, const std::vector<std::size_t>& which,
                                         const aero::AeroTable& table) {
  std::vector<DiagnosisFlight> out;
  for (std::size_t k : which) {
    out.push_back(flights.at(k));
    out.back().scenario.aero = table;
  }
  return out;
}

// The table alone on the flights (each flying the prior; `prepared`: their fitFlightsOf), lm
// restarted from its own result until a restart gains less than kRefitRestartGain: one run can stop
// at its iteration cap while the cost still falls (on the bench's null pair a restart took it from
// 41.89 to 41.70), and each candidate's joint fit, which starts from this table, would take the
// rest of that descent as its own gain. The result is the last run's, with the first run's initial
// cost and every run's simulations (plus one run per flight for each restart's preparation).
AeroFitResult refitTableAlone(const std::vector<DiagnosisFlight>& flights, const std::vector<FitFlight>& prepared,
                              const DiagnosisOptions& opt, const std::string& label) {
  const aero::AeroTable& prior = flights[0].scenario.aero;
  const FitBounds b = refitBounds(prior, opt);
  AeroFitOptions a = refitOptions(opt, opt.threads);
  int run = 1;
  if (opt.progress) a.progress = [&opt, &label, &run](const std::string& s) { opt.progress(label + " (run " + std::to_string(run) + "): " + s); };
  AeroFitResult r = fitAeroTable(prepared, prior, b, a);
  const double initial = r.initial_cost;
  long sims = r.simulations;
  std::vector<DiagnosisFlight> at = flights;
  while (run < kMaxRefitRuns) {
    for (DiagnosisFlight& f : at) f.scenario.aero = r.table;
    ++run;
    AeroFitResult next = fitAeroTable(fitFlightsOf(at), r.table, b, a);
    sims += next.simulations + static_cast<long>(flights.size());
    const bool gained = next.final_cost < r.final_cost;
    const bool enough = r.final_cost - next.final_cost >= kRefitRestartGain * r.final_cost;
    if (gained) r = std::move(next);
    if (!enough) break;
  }
  r.initial_cost = initial;
  r.simulations = sims;
  return r;
}

// --refit-aero's first step: the table alone, jointly over the flights; the flights then carry the
// refitted table and their cost with it.
std::vector<DiagnosisFlight> refitTable(const std::vector<DiagnosisFlight>& flights, const DiagnosisOptions& opt,
                                        AeroRefit& out) {
  const AeroFitResult r = refitTableAlone(flights, fitFlightsOf(flights), opt, "aero refit");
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

// --refit-aero with whole flights held out: a split's base table, refitted on its training flights
// alone from the prior (the prior where they visit none of the refitted entries); none for the
// windows of one flight, which pds_fit's table fit cannot leave out. Its simulations into
// `simulations`.
std::optional<aero::AeroTable> splitTable(const HeldOutSplit& sp, const std::vector<DiagnosisFlight>& prior_flights,
                                          const DiagnosisOptions& opt, long& simulations) {
  if (!sp.train_masks.empty() || !sp.test_masks.empty()) return std::nullopt;
  const aero::AeroTable& prior = prior_flights[0].scenario.aero;
  const std::string left_out = flightNames(prior_flights, sp.test);
  const std::vector<DiagnosisFlight> train = flightsWith(prior_flights, sp.train, prior);
  const std::vector<FitFlight> prepared = fitFlightsOf(train);
  simulations += static_cast<long>(train.size());
  if (fittedEntries(visitedEntries(prepared, prior, refitOptions(opt, opt.threads)), refitBounds(prior, opt)).empty()) {
    if (opt.progress) opt.progress("aero refit without " + left_out + ": the other flights visit none of its entries (the prior kept)");
    return prior;
  }
  const AeroFitResult r = refitTableAlone(train, prepared, opt, "aero refit without " + left_out);
  simulations += r.simulations;
  return r.table;
}

}  // namespace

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

std::vector<FitFlight> fitFlightsOf(const std::vector<DiagnosisFlight>& flights) {
  std::vector<FitFlight> out;
  for (const DiagnosisFlight& f : flights) out.push_back(fitFlightFor(f.target, f.scenario));
  return out;
}

FitBounds refitBounds(const aero::AeroTable& table, const DiagnosisOptions& opt) {
  if (opt.refit_bounds) {
    FitBounds b = *opt.refit_bounds;
    b.effects.clear();
    return b;
  }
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

void scoreCandidate(CandidateVerdict& v, const DiagnosisOptions& opt) {
  // The residual-based standard error (with the start state's part) misses what differs from flight
  // to flight (wind, sensor biases, the model's mismatch): add the jackknife spread of the held-out
  // estimates (Efron & Stein 1981).
  const double g = static_cast<double>(v.held_out_estimates.size());
  for (std::size_t i = 0; i < v.params.size() && g >= 2.0; ++i) {
    double mean = 0.0, ss = 0.0;
    for (const auto& e : v.held_out_estimates) mean += e.values[i] / g;
    for (const auto& e : v.held_out_estimates) ss += (e.values[i] - mean) * (e.values[i] - mean);
    const double jack_var = (g - 1.0) / g * ss;
    ParameterEstimate& pe = v.params[i];
    pe.std_error = std::sqrt(pe.std_error * pe.std_error + jack_var);
    if (std::isfinite(pe.z)) pe.z = std::abs(pe.value - pe.null_value) / std::max(pe.std_error, 1e-300);
  }
  // Nor does it see how the model's form biases the estimate: with a calibration that measured it,
  // the presence parameter's mean square offset on the null pairs is added.
  for (ParameterEstimate& pe : v.params) {
    if (!opt.calibration || !std::isfinite(pe.std_error)) continue;
    const double var = modelFormVariance(*opt.calibration, v.candidate.label, pe.name);
    if (!std::isfinite(var)) continue;
    pe.model_form_std_error = std::sqrt(var);
    pe.std_error = std::hypot(pe.std_error, pe.model_form_std_error);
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

std::vector<double> fittedValues(const CandidateVerdict& v) {
  std::vector<double> x;
  for (const ParameterEstimate& p : v.params) x.push_back(p.value);
  return x;
}

dynamics::EffectSpec fittedSpec(const CandidateVerdict& v) { return v.candidate.spec(fittedValues(v)); }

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

OutputErrorFlight DiagnosisFlight::outputError() const {
  return {&target, &scenario, &layout, segment_window_s, &segment_rel_pitch_rad};
}

bool flightResiduals(const DiagnosisFlight& f, const std::vector<dynamics::EffectSpec>& extra, const CompareOptions& o,
                     std::vector<double>& r, const aero::AeroTable* table, const StartStateOffset* offset) {
  return outputErrorResiduals(f.outputError(), extra, o, r, table, offset);
}

DiagnosisFlight prepareDiagnosisFlight(const dynamics::Scenario& base, replay::DropRecord record, const CompareOptions& o) {
  DiagnosisFlight f;
  f.target = prepareFlight(std::move(record), o);
  f.layout = outputErrorLayout(f.target, o);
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
  if (r.size() != f.layout.size())
    throw std::logic_error("diagnosis: residual layout of flight " + f.target.name + " does not match the comparison");
  f.cost_before = sumSquares(r);
  return f;
}

std::vector<CandidateVerdict> judgeCandidates(const std::vector<EffectCandidate>& candidates, const DiagnosisOptions& opt,
                                              const std::function<CandidateVerdict(const EffectCandidate&)>& judge_one,
                                              const std::vector<double>& work) {
  std::vector<CandidateVerdict> ranking(candidates.size());
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (work.size() == candidates.size())
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  std::mutex progress_mutex;
  std::size_t done = 0;
  parallelFor(candidates.size(), opt.threads, [&](std::size_t j) {
    const std::size_t i = order[j];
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

std::vector<double> segmentedWork(const std::vector<EffectCandidate>& candidates, const std::vector<DiagnosisFlight>& flights,
                                  const CompareOptions& o) {
  std::vector<dynamics::EffectList> effects;
  for (const EffectCandidate& c : candidates) effects.push_back(dynamics::createEffects({c.spec(c.startValues())}, "candidate"));
  std::vector<double> work(candidates.size(), 0.0);
  for (const DiagnosisFlight& f : flights) {
    if (!(f.segment_window_s > 0.0)) continue;
    const SegmentWindows w{f.segment_window_s, {}};
    for (double t : segmentStarts(w, f.scenario.duration_s)) {
      const dynamics::Scenario run = restartedScenario(f.scenario, f.target, t, segmentRunSpan_s(w, o));
      for (std::size_t i = 0; i < candidates.size(); ++i) work[i] += mayActInRun(effects[i], run) ? 1.0 : 0.0;
    }
  }
  return work;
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
    const bool both = res.combined_with.has_value();
    const std::string gain = both ? std::string("combined held-out gain (") + domainName(res.domain) + " and " +
                                        domainName(*res.combined_with) + " views)"
                                  : "held-out gain";
    why << "; calibrated on " << opt.calibration->largest_held_out_pct.size() << " null pairs (" << opt.calibration->source
        << "): a " << gain << " above " << predictiveBound(verdictNull(*opt.calibration, both), opt.false_alarm_rate)
        << "% appears with no effect present with probability " << opt.false_alarm_rate;
    if (!res.ranking.empty() && std::isfinite(res.ranking.front().null_probability_any)) {
      const CandidateVerdict& lead = res.ranking.front();
      why << ", the leader's " << (both ? lead.combined_held_out_pct : lead.held_out_reduction_pct) << "%";
      if (both) why << " (" << lead.held_out_reduction_pct << "% and " << lead.second_view_held_out_pct << "%)";
      why << " with probability " << lead.null_probability_any;
    }
  } else {
    why << "; uncalibrated: fixed thresholds (z >= " << opt.significance_z << ", held out >= "
        << opt.min_held_out_reduction_pct << "%) set on pds_sim's own flights";
  }
  if (res.aero_refit.done) {
    why << " (judged against the table refitted alone: cost " << res.aero_refit.cost_prior_table << " with the prior table, "
        << res.aero_refit.cost_refitted << " refitted, " << res.aero_refit.coefficients.size() << " entries";
    if (res.domain != DiagnosisDomain::kEquationError && res.flight_names.size() < 2)
      why << "; with one flight the held-out windows keep each candidate's joint table, fitted to the whole flight, "
             "so they overstate its gain: doc/diagnosis.md";
    why << ")";
  }
  if (res.verdict == Verdict::kUnexplained) {
    // Held out, a flight a candidate cannot act on cannot confirm what it does on the others: say
    // which of those candidates removes most in sample, and which flights cannot see it.
    const CandidateVerdict* partial = nullptr;
    for (const CandidateVerdict& v : res.ranking)
      if (!v.failed && !v.blind_flights.empty() && v.cost_reduction_pct > 0.0 &&
          (!partial || v.cost_reduction_pct > partial->cost_reduction_pct))
        partial = &v;
    if (partial) {
      why << "; " << partial->candidate.label << " removes " << partial->cost_reduction_pct
          << "% of the cost in sample but cannot act on";
      for (std::size_t k : partial->blind_flights) why << " " << res.flight_names.at(k);
      why << ": held out, no other flight can confirm it (a drop that reaches where it acts on the others could)";
    }
  }
  res.explanation = why.str();
}

void requireCalibrationFits(const DiagnosisOptions& opt) {
  if (!opt.calibration) return;
  const NullCalibration& c = *opt.calibration;
  if (c.domain != opt.domain)
    throw InputError(c.source, "key domain",
                     std::string("measured in the ") + domainName(c.domain) + " domain; this run's is " + domainName(opt.domain) +
                         " (give a calibration of that domain or --calibration none)");
  if (opt.domain == DiagnosisDomain::kSegmented && c.segment_window_s != opt.segment_window_s)
    throw InputError(c.source, "key segment_window_s",
                     "measured with " + shortNumber(c.segment_window_s) + " s windows; this run's are " +
                         shortNumber(opt.segment_window_s) + " s (--segment-window-s or --calibration none)");
  // A judge that refits the table scores other gains (doc/foreign_bench.md: after the refit one
  // candidate absorbs what remains on every null pair).
  if (c.refit_aero != opt.refit_aero)
    throw InputError(c.source, "key refit_aero",
                     std::string("measured ") + (c.refit_aero ? "with" : "without") + " the table refitted in the judge; this run " +
                         (opt.refit_aero ? "refits it (--refit-aero)" : "does not") +
                         " (give a calibration measured that way or --calibration none)");
  if (c.parafoil_pitch != opt.compare.parafoil_pitch)
    throw InputError(c.source, "key parafoil_pitch",
                     std::string("measured on flights reduced with --parafoil-pitch ") + replay::name(c.parafoil_pitch) + "; this run's is " +
                         replay::name(opt.compare.parafoil_pitch) + " (give a calibration made with it or --calibration none)");
}

DiagnosisResult diagnose(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt, DiagnosisResult* second_view) {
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
    res.flight_names.push_back(f.target.name);
    stages = std::max(stages, f.target.stage_count);
  }
  std::vector<OutputErrorFlight> seen;
  for (const DiagnosisFlight& f : flights) seen.push_back(f.outputError());
  const TrajectoryView view(seen, opt.compare);
  residualSignature(view, nullptr, res);
  const std::vector<EffectCandidate> candidates =
      opt.candidates.empty() ? enumerateCandidates(stages, opt.only_effects, flights[0].scenario.effects) : opt.candidates;
  if (opt.progress) {
    std::ostringstream s;
    s << "base model: cost " << res.cost_before << " (noise floor " << res.noise_cost << ") over " << flights.size()
      << " flight(s); trying " << candidates.size() << " candidate effects";
    opt.progress(s.str());
  }
  JudgeSetup setup;
  setup.view = &view;
  setup.cost_before = res.cost_before;
  TrainingTable training_table;
  if (opt.refit_aero)
    training_table = [&](const HeldOutSplit& sp) { return splitTable(sp, viewed, opt, res.aero_refit.simulations); };
  setup.splits = heldOutSplits(view, opt.window_s, {}, opt, training_table);
  for (const HeldOutSplit& sp : setup.splits)
    if (sp.train_table && !std::isfinite(sp.base_cost))
      throw std::runtime_error("the model with the table refitted without " + flightNames(viewed, sp.test) +
                               " diverges on it: no held-out score (refit fewer entries, --refit-coefficients, or drop --refit-aero)");
  if (opt.refit_aero) {
    setup.joint_fit = [&](const EffectCandidate& c, const std::vector<double>& start, const std::vector<std::size_t>& which,
                          const aero::AeroTable& from) {
      return jointFit(flightsWith(viewed, which, from), c, start, viewed[0].scenario.aero, opt);
    };
  } else
    setup.start_state_variance = [&](const dynamics::EffectSpec& fitted, const LmResult& fit, long& sims) {
      std::vector<const ModelTrack*> as_given;
      for (std::size_t k = 0; k < flights.size(); ++k) as_given.push_back(view.segmentedBase(k));
      return startStateVariance(flights, {fitted}, fit.jacobian, fit.residuals, opt.compare, sims, as_given);
    };
  res.ranking = judgeCandidates(
      candidates, opt, [&](const EffectCandidate& c) { return judgeCandidate(setup, c, opt); },
      segmentedWork(candidates, flights, opt.compare));
  res.simulations = res.aero_refit.simulations;
  for (const CandidateVerdict& v : res.ranking) res.simulations += v.simulations;
  if (combinesViews(opt)) {
    if (opt.progress) opt.progress(std::string("the same candidates in the ") + domainName(*opt.witness) + " view (the verdict combines both)");
    DiagnosisResult second = diagnose(given, secondViewOptions(opt));
    combineViews(res, second, opt);
    if (second_view) *second_view = std::move(second);
  }
  concludeDiagnosis(res, opt);
  if (res.verdict == Verdict::kEffectFound && opt.locate_leader) {
    CandidateVerdict& lead = res.ranking.front();
    if (opt.progress) opt.progress("leader " + lead.candidate.label + ": locating it and its confounding with the table");
    lead.acts = whereItActs(view, lead, lead.aero_refitted ? &lead.table : nullptr);
    if (!lead.aero_refitted) lead.confounded = tableConfounding(view, lead, opt.threads, res.simulations);
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace pds::analysis
