#include "pds_analysis/identification/candidate_judge.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "pds_common/angles.hpp"
#include "pds_common/error_text.hpp"

namespace pds::analysis {

namespace {
// Held-out fits of a simulated view stop after this many iterations.
constexpr int kHeldOutIterations = 8;
// A candidate whose start scan moves the cost by less than this fraction does not act on the flights.
constexpr double kInertRelativeChange = 1e-7;
// Start scans: intervals across a parameter's bounds. A simulated view scans the first presence
// parameter (a trim flip makes the cost jump: a local fit from one start can miss the basin where
// the effect explains the data); a view evaluated along the record, cheap, scans a grid over every
// parameter (a window's length is as multimodal as its size).
constexpr int kSimulatedScanPoints = 8;
constexpr int kGridScanPoints = 4;
constexpr double kActsFraction = 0.05;  // where it acts: change above this fraction of the flight's largest
constexpr double kTableStep = 0.01;     // finite-difference step of a table entry (confounding)
constexpr std::size_t kConfoundedShown = 5;

LmOptions quietLm(const DiagnosisOptions& opt) {
  LmOptions lm = opt.lm;
  lm.threads = 1;  // candidates run in parallel instead
  lm.on_iteration = nullptr;
  return lm;
}

std::vector<const std::vector<char>*> pointers(const std::vector<std::vector<char>>& masks) {
  std::vector<const std::vector<char>*> out;
  for (const auto& m : masks) out.push_back(&m);
  return out;
}

std::vector<double> withNuisance(const std::vector<TableParameter>& table, const std::vector<double>& theta) {
  std::vector<double> x;
  for (const TableParameter& t : table) x.push_back(t.start);
  x.insert(x.end(), theta.begin(), theta.end());
  return x;
}

std::vector<std::vector<double>> startsToScan(const EffectCandidate& cand, bool simulated) {
  std::vector<std::vector<double>> starts{cand.startValues()};
  if (simulated) {
    for (std::size_t i = 0; i < cand.fitted.size(); ++i) {
      const FittedParameter& fp = cand.fitted[i];
      if (!fp.tests_presence) continue;
      for (int k = 0; k <= kSimulatedScanPoints; ++k) {
        std::vector<double> x = cand.startValues();
        x[i] = fp.lower + (fp.upper - fp.lower) * k / kSimulatedScanPoints;
        starts.push_back(x);
      }
      std::vector<double> x = cand.startValues();
      x[i] = std::clamp(fp.null_value, fp.lower, fp.upper);
      starts.push_back(x);
      break;
    }
    return starts;
  }
  std::vector<std::vector<double>> axes;
  for (const FittedParameter& fp : cand.fitted) {
    std::vector<double> a{fp.start};
    for (int k = 0; k <= kGridScanPoints; ++k) a.push_back(fp.lower + (fp.upper - fp.lower) * k / kGridScanPoints);
    axes.push_back(a);
  }
  starts.clear();
  std::vector<std::size_t> idx(axes.size(), 0);
  while (true) {
    std::vector<double> x(axes.size());
    for (std::size_t i = 0; i < axes.size(); ++i) x[i] = axes[i][idx[i]];
    starts.push_back(x);
    std::size_t d = 0;
    while (d < idx.size() && ++idx[d] == axes[d].size()) idx[d++] = 0;
    if (d == idx.size()) break;
  }
  return starts;
}

// A start scan: its starts and, per start, each of the problem's flights' residuals, unmasked (the
// nuisance entries at their priors). Run once on all flights: a held-out split's training part
// picks its own best start from the same runs.
struct StartScan {
  std::vector<std::vector<double>> starts;
  std::vector<std::vector<std::optional<std::vector<double>>>> runs;  // [start][flight of the problem]
};

StartScan scanStarts(const FitProblem& p, const EffectCandidate& cand) {
  StartScan s;
  s.starts = startsToScan(cand, p.view().simulationsPerEvaluation() > 0);
  for (const auto& x : s.starts) s.runs.push_back(p.flightResiduals(withNuisance(p.table, x)));
  return s;
}

// Start i's cost over some of the scanned problem's flights (positions in its flights), each with
// its mask or none; infinite where one of them diverges.
double scanCost(const StartScan& s, std::size_t i, const std::vector<std::size_t>& flights, const std::vector<std::vector<char>>& masks) {
  std::vector<double> rows;
  for (std::size_t j = 0; j < flights.size(); ++j) {
    const std::optional<std::vector<double>>& r = s.runs[i].at(flights[j]);
    if (!r) return INFINITY;
    appendMasked(*r, masks.empty() ? nullptr : &masks[j], rows);
  }
  double c = 0.0;
  for (double v : rows) c += v * v;
  return c;
}

// The flights whose cost is the same at every start of the scan (none where a start diverges on it).
std::vector<std::size_t> blindFlights(const StartScan& s) {
  std::vector<std::size_t> blind;
  const std::size_t n = s.runs.empty() ? 0 : s.runs.front().size();
  for (std::size_t f = 0; f < n; ++f) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < s.starts.size(); ++i) {
      const double c = scanCost(s, i, {f}, {});
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    if (std::isfinite(hi) && hi - lo <= kInertRelativeChange * std::max(hi, 1e-300)) blind.push_back(f);
  }
  return blind;
}

// The best of the scan's starts over those flights. `largest_change`: the largest relative change of
// the cost against `base_cost` over the starts (infinite where one diverges).
std::vector<double> bestStart(const StartScan& s, const std::vector<std::size_t>& flights, const std::vector<std::vector<char>>& masks,
                              double base_cost, double& largest_change) {
  std::vector<double> best = s.starts.front();
  double best_cost = INFINITY;
  largest_change = 0.0;
  for (std::size_t i = 0; i < s.starts.size(); ++i) {
    const double c = scanCost(s, i, flights, masks);
    if (!std::isfinite(c)) {
      largest_change = INFINITY;
      continue;
    }
    largest_change = std::max(largest_change, std::abs(c - base_cost) / std::max(base_cost, 1e-300));
    if (c < best_cost) {
      best_cost = c;
      best = s.starts[i];
    }
  }
  return best;
}

std::vector<std::size_t> allFlights(const ResidualView& view) {
  std::vector<std::size_t> all(view.flightCount());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return all;
}

bool allResiduals(const ResidualView& view, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                  std::vector<double>& r) {
  r.clear();
  std::vector<double> rf;
  for (std::size_t k = 0; k < view.flightCount(); ++k) {
    if (!view.residuals(k, extra, table, rf)) return false;
    r.insert(r.end(), rf.begin(), rf.end());
  }
  return true;
}

// The joint fit starts from the scan's best start and can stop in a local minimum that a held-out
// fit, from its own flights' best start, went past. Restarts it (nuisance entries where it left
// them) from the held-out estimate that costs all of its flights least, when that is below the
// fit's cost by more than lm's tolerance, and keeps lm's end when its objective ends lower.
// Returns the restart's diverged evaluations.
long restartFromHeldOut(const FitProblem& joint, const std::vector<CandidateVerdict::HeldOutEstimate>& estimates, const LmOptions& lm,
                        LmResult& fit, bool& restarted) {
  const auto nt = static_cast<long>(joint.table.size());
  const double fit_cost = nt > 0 ? joint.cost(fit.x) : fit.cost;
  std::vector<double> best_start;
  double best_cost = fit_cost * (1.0 - lm.relative_cost_tolerance);
  for (const CandidateVerdict::HeldOutEstimate& e : estimates) {
    std::vector<double> x(fit.x.begin(), fit.x.begin() + nt);
    x.insert(x.end(), e.values.begin(), e.values.end());
    const double c = joint.cost(x);
    if (c < best_cost) {
      best_cost = c;
      best_start = std::move(x);
    }
  }
  if (best_start.empty()) return 0;
  LmResult again = levenbergMarquardt(joint.lm(best_start), lm);
  const long failed = again.failed_evaluations;
  if (again.cost < fit.cost) {
    fit = std::move(again);
    restarted = true;
  }
  return failed;
}

// The in-sample part of the verdict from the joint fit (with pds_fit's table: v.table, the joint
// table): the view's cost after, the estimates with the start state's part of their errors, and
// with nuisance entries their table and confounding.
void recordInSample(const JudgeSetup& s, const EffectCandidate& cand, const LmResult& fit, FitProblem& joint,
                    CandidateVerdict& v, long& sims) {
  const std::size_t nt = s.nuisance_table.size(), ne = cand.fitted.size();
  const std::size_t at = s.joint_fit ? 0 : nt;  // the effect's parameters in fit.x
  const std::vector<double> theta(fit.x.begin() + static_cast<long>(at), fit.x.begin() + static_cast<long>(at + ne));
  if (s.joint_fit) {
    // pds_fit's cost is the free flight's: the view's is taken with the joint table.
    joint.base_table = &v.table;
    v.cost_after = joint.cost(theta);
  } else {
    v.cost_after = nt > 0 ? joint.cost(fit.x) : fit.cost;  // the data's cost: lm's includes the priors' rows
  }
  v.lm_cost_history = fit.cost_history;
  v.cost_reduction_pct = s.cost_before > 0.0 ? 100.0 * (s.cost_before - v.cost_after) / s.cost_before : 0.0;
  // The state each run starts from is the record's, noise and all; with the table fitted jointly
  // the Jacobian also holds the table's columns, and this part is not measured.
  std::vector<double> start_var;
  if (s.start_state_variance && nt == 0 && !s.joint_fit) start_var = s.start_state_variance(cand.spec(theta), fit, sims);
  for (std::size_t i = 0; i < ne; ++i) {
    const FittedParameter& fp = cand.fitted[i];
    ParameterEstimate pe{fp.name, fp.unit, theta[i], fit.std_error[at + i], fp.null_value, fit.at_bound[at + i], NAN};
    if (i < start_var.size()) {
      pe.start_state_std_error = std::sqrt(start_var[i]);
      pe.std_error = std::hypot(pe.std_error, pe.start_state_std_error);
    }
    if (fp.tests_presence) pe.z = std::abs(pe.value - fp.null_value) / std::max(pe.std_error, 1e-300);
    v.params.push_back(pe);
  }
  if (nt > 0) {
    // The nuisance table stays the view's: not flagged aero_refitted, so the overlay adds only the
    // effect and the simulated before/after keeps the scenario's table.
    v.table = joint.tableAt(fit.x);
    std::vector<std::string> names;
    for (const TableParameter& t : s.nuisance_table) names.push_back(t.entry.name);
    v.confounded = confoundingFromCovariance(fit.covariance, names);
  }
}

}  // namespace

void keepLargestConfounding(std::vector<std::pair<std::string, double>>& v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  v.resize(std::min(v.size(), kConfoundedShown));
}

std::vector<std::pair<std::string, double>> confoundingFromCovariance(const Eigen::MatrixXd& cov,
                                                                      const std::vector<std::string>& table_names) {
  std::vector<std::pair<std::string, double>> out;
  const auto nt = static_cast<Eigen::Index>(table_names.size());
  if (cov.rows() <= nt || cov.cols() != cov.rows()) return out;
  for (Eigen::Index a = 0; a < nt; ++a) {
    double best = 0.0;
    for (Eigen::Index b = nt; b < cov.rows(); ++b) {
      const double c = std::abs(cov(a, b)) / std::sqrt(cov(a, a) * cov(b, b));
      if (std::isfinite(c)) best = std::max(best, c);
    }
    out.emplace_back(table_names[static_cast<std::size_t>(a)], best);
  }
  keepLargestConfounding(out);
  return out;
}

double nuisanceBaseCost(const FitProblem& base, const DiagnosisOptions& opt, aero::AeroTable* fitted) {
  if (base.table.empty()) {
    if (fitted) *fitted = base.tableAt({});
    return base.cost({});
  }
  const LmResult r = levenbergMarquardt(base.lm(base.start()), quietLm(opt));
  if (fitted) *fitted = base.tableAt(r.x);
  return base.cost(r.x);
}

std::vector<HeldOutSplit> heldOutSplits(const ResidualView& view, double window_s,
                                        const std::vector<TableParameter>& nuisance_table, const DiagnosisOptions& opt,
                                        const TrainingTable& training_table) {
  std::vector<HeldOutSplit> splits;
  const std::size_t n = view.flightCount();
  if (n >= 2) {
    for (std::size_t k = 0; k < n; ++k) {
      HeldOutSplit s;
      for (std::size_t j = 0; j < n; ++j)
        if (j != k) s.train.push_back(j);
      s.test = {k};
      splits.push_back(std::move(s));
    }
  } else {
    const ResidualLayout& l = view.layout(0);
    std::vector<char> even(l.size()), odd(l.size());
    for (std::size_t i = 0; i < l.size(); ++i) {
      even[i] = static_cast<long>(std::floor(l.t_rel_s[i] / window_s)) % 2 == 0;
      odd[i] = !even[i];
    }
    splits.push_back({{0}, {0}, {even}, {odd}, 0.0, 0.0, std::nullopt});
    splits.push_back({{0}, {0}, {odd}, {even}, 0.0, 0.0, std::nullopt});
  }
  for (HeldOutSplit& s : splits) {
    if (training_table) s.train_table = training_table(s);
    const aero::AeroTable* table = s.train_table ? &*s.train_table : nullptr;
    FitProblem base(view, s.test, pointers(s.test_masks));
    base.table = nuisance_table;
    base.base_table = table;
    s.base_cost = nuisanceBaseCost(base, opt);
    FitProblem train(view, s.train, pointers(s.train_masks));
    train.table = nuisance_table;
    train.base_table = table;
    s.train_base_cost = train.cost(withNuisance(train.table, {}));
  }
  return splits;
}

CandidateVerdict judgeCandidate(const JudgeSetup& s, const EffectCandidate& cand, const DiagnosisOptions& opt) {
  CandidateVerdict v;
  v.candidate = cand;
  v.cost_before = s.cost_before;
  const ResidualView& view = *s.view;
  const std::size_t nt = s.nuisance_table.size(), ne = cand.fitted.size();
  FitProblem joint(view, allFlights(view));
  joint.table = s.nuisance_table;
  joint.effects = {fittedEffectOf(cand)};
  long sims = 0;  // beyond the problems' own: pds_fit's joint fit, the start-state runs
  // A step the model cannot take fails this candidate only, with the cost left as it was.
  auto failed = [&](std::string why) {
    v.failed = true;
    v.failure = std::move(why);
    v.cost_after = s.cost_before;
    v.simulations = joint.simulations() + sims;
    return v;
  };
  LmResult fit;
  StartScan joint_scan;
  try {
    joint_scan = scanStarts(joint, cand);
    double largest_change = 0.0;
    const std::vector<double> start = bestStart(joint_scan, joint.flights(), {}, s.cost_before, largest_change);
    if (largest_change < kInertRelativeChange && nt == 0 && !s.joint_fit) {
      // Across its whole range the candidate leaves the cost as it is (e.g. a stage these flights'
      // effect-sensitive channels never see): nothing to fit, no gain to judge.
      v.simulations = joint.simulations();
      v.cost_after = s.cost_before;
      v.inert = true;
      for (std::size_t i = 0; i < ne; ++i) {
        const FittedParameter& fp = cand.fitted[i];
        v.params.push_back({fp.name, fp.unit, start[i], NAN, fp.null_value, false, NAN});
      }
      scoreCandidate(v, opt);
      return v;
    }
    // Listed only when some flights are blind, not all (then the candidate acts on none).
    if (const std::vector<std::size_t> blind = blindFlights(joint_scan); blind.size() < joint.flights().size())
      v.blind_flights = blind;
    if (s.joint_fit) {
      TableJointFit jf = s.joint_fit(cand, start, joint.flights(), view.table());
      fit = std::move(jf.fit);
      sims += fit.evaluations;
      v.aero_refitted = true;
      v.table = std::move(jf.table);
      v.confounded = std::move(jf.confounded);
    } else {
      fit = levenbergMarquardt(joint.lm(withNuisance(joint.table, start)), quietLm(opt));
    }
  } catch (const std::exception& e) {  // pds::Interrupted is not one: Ctrl-C still unwinds
    return failed(errorText(e));
  }
  v.diverged_evaluations = fit.failed_evaluations;
  // Held out: the candidate fitted (with the nuisance entries) without the test part, then the test
  // part scored with the candidate held at those values (the nuisance entries refitted there alone),
  // against the base model's score there. With pds_fit's table (--refit-aero), a split that holds out
  // a whole flight refits the table with the candidate on the training flights, from the base's table
  // refitted there alone (sp.train_table): nothing the test part is scored with has seen it. The
  // windows of a single flight cannot be held out of pds_fit's table fit: there the held-out fits
  // keep the candidate's joint table and refit only the effect (a table that absorbed part of the
  // effect would otherwise count it twice), and the score leaks (doc/diagnosis.md).
  const aero::AeroTable* joint_table = s.joint_fit ? &v.table : nullptr;
  LmOptions lm = quietLm(opt);
  if (view.simulationsPerEvaluation() > 0) lm.max_iterations = std::min(kHeldOutIterations, opt.lm.max_iterations);
  double reduction_sum = 0.0;
  try {
    for (const HeldOutSplit& sp : s.splits) {
      const bool table_refit = s.joint_fit && sp.train_table;
      const aero::AeroTable* train_table = table_refit ? &*sp.train_table : joint_table;
      FitProblem train(view, sp.train, pointers(sp.train_masks));
      train.table = s.nuisance_table;
      train.effects = joint.effects;
      train.base_table = train_table;
      // The training part starts from its own best start, not from the joint fit, which has seen
      // the test part: along a direction the training flights do not see, a fit started there keeps
      // the test part's value, and the "held-out" gain is in-sample. A training part that cannot
      // see the candidate at all gives it no value: the test part is predicted without it (no gain,
      // no subset estimate). Its start comes from the joint scan's runs of its flights (the joint
      // problem flies every flight in order: a flight's index is its position there), except on a
      // table the joint scan did not fly.
      std::optional<StartScan> own_scan;
      std::vector<std::size_t> positions = sp.train;
      if (train_table) {
        own_scan = scanStarts(train, cand);
        std::iota(positions.begin(), positions.end(), std::size_t{0});
      }
      double train_change = 0.0;
      const std::vector<double> train_start =
          bestStart(own_scan ? *own_scan : joint_scan, positions, sp.train_masks, sp.train_base_cost, train_change);
      if (train_change < kInertRelativeChange) {
        sims += train.simulations();
        continue;
      }
      std::vector<double> th;
      std::optional<aero::AeroTable> trained_table;
      if (table_refit) {
        TableJointFit tf = s.joint_fit(cand, train_start, sp.train, *sp.train_table);
        th = tf.fit.x;
        sims += tf.fit.evaluations;
        v.diverged_evaluations += tf.fit.failed_evaluations;
        trained_table = std::move(tf.table);
      } else {
        const LmResult ft = levenbergMarquardt(train.lm(withNuisance(train.table, train_start)), lm);
        th.assign(ft.x.begin() + static_cast<long>(nt), ft.x.end());
        v.diverged_evaluations += ft.failed_evaluations;
      }
      v.held_out_estimates.push_back({sp.train, th});
      FitProblem test(view, sp.test, pointers(sp.test_masks));
      test.table = s.nuisance_table;
      test.held = {cand.spec(th)};
      test.base_table = trained_table ? &*trained_table : joint_table;
      const double after = nuisanceBaseCost(test, opt);
      reduction_sum += sp.base_cost > 0.0 ? 100.0 * (sp.base_cost - after) / sp.base_cost : 0.0;
      sims += train.simulations() + test.simulations();
    }
  } catch (const std::exception& e) {  // a held-out fit the model cannot start
    return failed(std::string("held-out fit: ") + e.what());
  }
  // The in-sample estimate is the lowest cost the judge found (not with pds_fit's table: each
  // restart there would be another table fit).
  if (!s.joint_fit) {
    try {
      v.diverged_evaluations += restartFromHeldOut(joint, v.held_out_estimates, quietLm(opt), fit, v.restarted_from_held_out);
    } catch (const std::exception& e) {
      return failed(std::string("restart from a held-out estimate: ") + e.what());
    }
  }
  recordInSample(s, cand, fit, joint, v, sims);
  v.held_out_reduction_pct = s.splits.empty() ? 0.0 : reduction_sum / static_cast<double>(s.splits.size());
  v.simulations = joint.simulations() + sims;
  scoreCandidate(v, opt);
  return v;
}

WhereItActs whereItActs(const ResidualView& view, const CandidateVerdict& v, const aero::AeroTable* table) {
  WhereItActs w;
  std::map<int, double> channel_change;
  double lo_t = INFINITY, hi_t = -INFINITY, lo_a = INFINITY, hi_a = -INFINITY;
  const std::vector<dynamics::EffectSpec> with{fittedSpec(v)};
  std::vector<std::string> names;
  for (std::size_t k = 0; k < view.flightCount(); ++k) {
    std::vector<double> r0, r1;
    if (!view.residuals(k, {}, table, r0) || !view.residuals(k, with, table, r1) || r0.size() != r1.size()) continue;
    const ResidualLayout& l = view.layout(k);
    names = l.channel_names;
    // The change per record sample, over its channels; the first entry of each sample locates it.
    std::map<std::size_t, std::pair<double, std::size_t>> by_sample;
    for (std::size_t i = 0; i < r0.size() && i < l.size(); ++i) {
      const double d = (r1[i] - r0[i]) * (r1[i] - r0[i]);
      auto [it, fresh] = by_sample.try_emplace(l.sample[i], 0.0, i);
      it->second.first += d;
      channel_change[l.channel[i]] += d;
    }
    double peak = 0.0;
    for (const auto& [sample, change] : by_sample) peak = std::max(peak, change.first);
    if (!(peak > 0.0)) continue;
    for (const auto& [sample, change] : by_sample) {
      if (change.first < kActsFraction * peak) continue;
      const std::size_t i = change.second;
      lo_t = std::min(lo_t, l.time_s[i]);
      hi_t = std::max(hi_t, l.time_s[i]);
      if (std::isfinite(l.alpha_rad[i])) {
        lo_a = std::min(lo_a, l.alpha_rad[i]);
        hi_a = std::max(hi_a, l.alpha_rad[i]);
      }
      if (std::find(w.stages.begin(), w.stages.end(), l.stage[i] + 1) == w.stages.end()) w.stages.push_back(l.stage[i] + 1);
    }
  }
  std::sort(w.stages.begin(), w.stages.end());
  w.t_start_s = std::isfinite(lo_t) ? lo_t : 0.0;
  w.t_end_s = std::isfinite(hi_t) ? hi_t : 0.0;
  w.alpha_lo_deg = std::isfinite(lo_a) ? lo_a * kRadToDeg : 0.0;
  w.alpha_hi_deg = std::isfinite(hi_a) ? hi_a * kRadToDeg : 0.0;
  std::vector<std::pair<double, int>> ranked;
  for (const auto& [c, change] : channel_change)
    if (change > 0.0) ranked.emplace_back(-change, c);
  std::sort(ranked.begin(), ranked.end());
  for (const auto& [change, c] : ranked) w.channels.push_back(names.at(static_cast<std::size_t>(c)));
  return w;
}

std::vector<std::pair<std::string, double>> tableConfounding(const ResidualView& view, const CandidateVerdict& v,
                                                             int threads, long& sims) {
  const std::vector<double> x = fittedValues(v);
  std::vector<double> r0;
  if (!allResiduals(view, {v.candidate.spec(x)}, nullptr, r0)) return {};
  const std::size_t m = r0.size(), np = x.size();
  const aero::AeroTable& table = view.table();
  const std::vector<aero::TableEntry> entries = table.entries();
  Eigen::MatrixXd Je(m, np), Ja(m, entries.size());
  parallelFor(np + entries.size(), threads, [&](std::size_t j) {
    std::vector<double> r;
    if (j < np) {
      std::vector<double> xj = x;
      const FittedParameter& fp = v.candidate.fitted[j];
      const double step = view.effectStepOfSpan() * (fp.upper - fp.lower);
      const double h = xj[j] + step <= fp.upper ? step : -step;
      xj[j] += h;
      const bool ok = allResiduals(view, {v.candidate.spec(xj)}, nullptr, r) && r.size() == m;
      for (std::size_t i = 0; i < m; ++i) Je(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = ok ? (r[i] - r0[i]) / h : 0.0;
    } else {
      aero::AeroTable t = table;
      const aero::TableEntry& e = entries[j - np];
      t.setValue(e, t.value(e) + kTableStep);
      const bool ok = allResiduals(view, {v.candidate.spec(x)}, &t, r) && r.size() == m;
      for (std::size_t i = 0; i < m; ++i)
        Ja(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j - np)) = ok ? (r[i] - r0[i]) / kTableStep : 0.0;
    }
  });
  sims += static_cast<long>(np + entries.size() + 1) * static_cast<long>(view.flightCount()) * view.simulationsPerEvaluation();
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    double best = 0.0;
    const double na = Ja.col(static_cast<Eigen::Index>(e)).norm();
    for (std::size_t j = 0; j < np; ++j) {
      const double nj = Je.col(static_cast<Eigen::Index>(j)).norm();
      if (na > 0.0 && nj > 0.0)
        best = std::max(best, std::abs(Ja.col(static_cast<Eigen::Index>(e)).dot(Je.col(static_cast<Eigen::Index>(j)))) / (na * nj));
    }
    out.emplace_back(entries[e].name, best);
  }
  keepLargestConfounding(out);
  return out;
}

void residualSignature(const ResidualView& view, const aero::AeroTable* table, DiagnosisResult& res) {
  SignatureTally tally;
  for (std::size_t k = 0; k < view.flightCount(); ++k) {
    std::vector<double> r;
    if (!view.residuals(k, {}, table, r)) continue;
    const ResidualLayout& l = view.layout(k);
    for (std::size_t i = 0; i < r.size() && i < l.size(); ++i)
      tally.add(l.channel_names[static_cast<std::size_t>(l.channel[i])], l.stage[i], l.alpha_rad[i], r[i] * r[i]);
  }
  tally.into(res);
}

}  // namespace pds::analysis
