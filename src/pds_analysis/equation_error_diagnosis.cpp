// The diagnosis in the equation-error view (equation_error.hpp): each candidate's parameters, with
// the table's C_L and C_D entries when --refit-aero is given, fitted to the flights' C_L and C_D
// along their own trajectories; judged, like the trajectory diagnosis, by the error it removes on
// a flight it was not fitted to.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "pds_common/angles.hpp"
#include "pds_analysis/diagnosis.hpp"
#include "pds_analysis/equation_error.hpp"
#include "pds_analysis/simulated_record.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/interruption.hpp"
#include "pds_dynamics/effect_registry.hpp"

namespace pds::analysis {

namespace {
constexpr double kActsFraction = 0.05;
constexpr double kEffectStepOfSpan = 1e-2;  // a window edge must cross samples to change anything
constexpr double kTableStep = 1e-3;
constexpr int kScanPoints = 4;  // intervals per fitted parameter of the start scan

constexpr double kPriorBoundSigmas = 3.0;

// The table entries refitted with the candidates: C_L and C_D entries whose alpha interval the
// flights' used samples visit (C_M is not seen in C_L and C_D). Each has a Gaussian prior, its
// value with sigma = max(refit_relative |value|, refit_absolute_min) (a residual row of the fit),
// and bounds at 3 sigma: the residual is linear in the entries, and a clamped Gauss-Newton step
// against hard bounds alone stalls where the flights would pull an entry far.
struct TableParams {
  std::vector<aero::TableEntry> entries;
  std::vector<double> x0, sigma, lower, upper;
};

TableParams tableParams(const std::vector<EquationErrorFlight>& flights, const aero::AeroTable& table,
                        const DiagnosisOptions& opt) {
  TableParams tp;
  if (!opt.refit_aero) return tp;
  const std::vector<aero::TableEntry> all = table.entries();
  for (const std::string& name : opt.refit_coefficients) {
    const auto e = std::find_if(all.begin(), all.end(), [&](const aero::TableEntry& x) { return x.name == name; });
    if (e == all.end()) throw std::invalid_argument("--refit-coefficients: no table entry " + name);
    if (e->coefficient == aero::Coefficient::kCM)
      throw std::invalid_argument("--refit-coefficients " + name +
                                  ": the equation-error view compares C_L and C_D only, C_M is not seen there");
  }
  for (std::size_t k = 0; k < all.size(); ++k) {
    const aero::TableEntry& e = all[k];
    if (e.coefficient == aero::Coefficient::kCM) continue;
    if (!opt.refit_coefficients.empty() &&
        std::find(opt.refit_coefficients.begin(), opt.refit_coefficients.end(), e.name) == opt.refit_coefficients.end())
      continue;
    const std::vector<double>& bp = table.table(e.coefficient).alphaRad();
    const double lo = e.index > 0 ? bp[e.index - 1] : -INFINITY, hi = e.index + 1 < bp.size() ? bp[e.index + 1] : INFINITY;
    bool visited = false;
    for (const EquationErrorFlight& f : flights)
      for (std::size_t i : f.used) {
        const double a = f.reduction.alpha_parafoil_rad[i];
        if (a > lo && a < hi) {
          visited = true;
          break;
        }
      }
    if (!visited) continue;
    const double v = table.value(e), sigma = std::max(opt.refit_relative * std::abs(v), opt.refit_absolute_min);
    tp.entries.push_back(e);
    tp.x0.push_back(v);
    tp.sigma.push_back(sigma);
    tp.lower.push_back(v - kPriorBoundSigmas * sigma);
    tp.upper.push_back(v + kPriorBoundSigmas * sigma);
  }
  return tp;
}

// One fit problem: a candidate's fitted parameters (maybe none), then the table entries (maybe
// none), over some flights, each with an optional mask of its used samples.
struct Fit {
  const std::vector<EquationErrorFlight>* flights;
  std::vector<std::size_t> use;
  std::vector<const std::vector<char>*> masks;  // per used flight or empty
  const EffectCandidate* candidate = nullptr;   // null: no candidate
  std::vector<double> candidate_fixed;          // candidate values when it is not fitted
  const dynamics::EffectList* base_effects;
  const aero::AeroTable* table;
  const TableParams* table_params;  // null: the table held
  std::size_t fittedEffectCount() const { return candidate && candidate_fixed.empty() ? candidate->fitted.size() : 0; }
};

dynamics::EffectList effectsFor(const Fit& p, const std::vector<double>& theta) {
  dynamics::EffectList e = *p.base_effects;
  if (p.candidate) {
    const dynamics::EffectList c = dynamics::createEffects({p.candidate->spec(theta)}, "candidate " + p.candidate->label);
    e.insert(e.end(), c.begin(), c.end());
  }
  return e;
}

bool fitResiduals(const Fit& p, const std::vector<double>& x, std::vector<double>& r) {
  throwIfInterrupted();
  const std::size_t ne = p.fittedEffectCount();
  const std::vector<double> theta = ne > 0 ? std::vector<double>(x.begin(), x.begin() + static_cast<long>(ne)) : p.candidate_fixed;
  aero::AeroTable table = *p.table;
  if (p.table_params)
    for (std::size_t k = 0; k < p.table_params->entries.size(); ++k) table.setValue(p.table_params->entries[k], x[ne + k]);
  const dynamics::EffectList effects = effectsFor(p, theta);
  r.clear();
  std::vector<double> rf;
  for (std::size_t k = 0; k < p.use.size(); ++k) {
    if (!equationErrorResiduals((*p.flights)[p.use[k]], table, effects, rf)) return false;
    const std::vector<char>* mask = p.masks.empty() ? nullptr : p.masks[k];
    for (std::size_t i = 0; i < rf.size(); ++i) r.push_back(!mask || (*mask)[i / 2] ? rf[i] : 0.0);
  }
  return true;
}

double costOf(const Fit& p, const std::vector<double>& x) {
  std::vector<double> r;
  if (!fitResiduals(p, x, r)) return INFINITY;
  double c = 0.0;
  for (double v : r) c += v * v;
  return c;
}

LmProblem problemOf(const Fit& p, const std::vector<double>& x0) {
  LmProblem lp;
  const std::size_t ne = p.fittedEffectCount();
  for (std::size_t i = 0; i < ne; ++i) {
    const FittedParameter& fp = p.candidate->fitted[i];
    lp.names.push_back(fp.name);
    lp.lower.push_back(fp.lower);
    lp.upper.push_back(fp.upper);
    lp.fd_step.push_back(kEffectStepOfSpan * (fp.upper - fp.lower));
  }
  if (p.table_params)
    for (std::size_t k = 0; k < p.table_params->entries.size(); ++k) {
      lp.names.push_back(p.table_params->entries[k].name);
      lp.lower.push_back(p.table_params->lower[k]);
      lp.upper.push_back(p.table_params->upper[k]);
      lp.fd_step.push_back(kTableStep);
    }
  lp.x0 = x0;
  lp.residuals = [&p, ne](const std::vector<double>& x, std::vector<double>& r) {
    if (!fitResiduals(p, x, r)) return false;
    if (p.table_params)
      for (std::size_t k = 0; k < p.table_params->entries.size(); ++k)
        r.push_back((x[ne + k] - p.table_params->x0[k]) / p.table_params->sigma[k]);
    return true;
  };
  return lp;
}

std::vector<double> withTable(std::vector<double> theta, const TableParams* tp) {
  if (tp) theta.insert(theta.end(), tp->x0.begin(), tp->x0.end());
  return theta;
}

// The best start of a grid over every fitted parameter's bounds (and its default), the table at
// its prior: evaluations are cheap here, and a window's length is as multimodal as its size.
std::vector<double> bestStart(const Fit& p) {
  const std::vector<FittedParameter>& fitted = p.candidate->fitted;
  std::vector<std::vector<double>> axes;
  for (const FittedParameter& fp : fitted) {
    std::vector<double> a{fp.start};
    for (int k = 0; k <= kScanPoints; ++k) a.push_back(fp.lower + (fp.upper - fp.lower) * k / kScanPoints);
    axes.push_back(a);
  }
  std::vector<double> best, x(fitted.size());
  double best_cost = INFINITY;
  std::vector<std::size_t> idx(fitted.size(), 0);
  while (true) {
    for (std::size_t i = 0; i < fitted.size(); ++i) x[i] = axes[i][idx[i]];
    const double c = costOf(p, withTable(x, p.table_params));
    if (c < best_cost || best.empty()) {
      best_cost = c;
      best = x;
    }
    std::size_t d = 0;
    while (d < idx.size() && ++idx[d] == axes[d].size()) idx[d++] = 0;
    if (d == idx.size()) break;
  }
  return best;
}

LmOptions quietLm(const DiagnosisOptions& opt) {
  LmOptions lm = opt.lm;
  lm.threads = 1;  // candidates run in parallel instead
  lm.on_iteration = nullptr;
  return lm;
}

// The base on some flights: the table alone refitted (or held), no candidate.
double baseCost(const std::vector<EquationErrorFlight>& flights, std::vector<std::size_t> use,
                std::vector<const std::vector<char>*> masks, const dynamics::EffectList& base_effects,
                const aero::AeroTable& table, const TableParams* tp, const DiagnosisOptions& opt, aero::AeroTable* fitted) {
  Fit p{&flights, std::move(use), std::move(masks), nullptr, {}, &base_effects, &table, tp};
  if (!tp || tp->entries.empty()) {
    if (fitted) *fitted = table;
    return costOf(p, {});
  }
  const LmResult r = levenbergMarquardt(problemOf(p, tp->x0), quietLm(opt));
  if (fitted) {
    *fitted = table;
    for (std::size_t k = 0; k < tp->entries.size(); ++k) fitted->setValue(tp->entries[k], r.x[k]);
  }
  return costOf(p, r.x);
}

// With the candidate's parameters held at `theta`: the table refitted on these flights alone.
double costWithCandidateHeld(const std::vector<EquationErrorFlight>& flights, std::vector<std::size_t> use,
                             std::vector<const std::vector<char>*> masks, const EffectCandidate& cand,
                             const std::vector<double>& theta, const dynamics::EffectList& base_effects,
                             const aero::AeroTable& table, const TableParams* tp, const DiagnosisOptions& opt) {
  Fit p{&flights, std::move(use), std::move(masks), &cand, theta, &base_effects, &table, tp};
  if (!tp || tp->entries.empty()) return costOf(p, {});
  const LmResult r = levenbergMarquardt(problemOf(p, tp->x0), quietLm(opt));
  return costOf(p, r.x);
}

struct Context {
  const std::vector<EquationErrorFlight>* flights;
  const dynamics::EffectList* base_effects;
  const aero::AeroTable* table;
  const TableParams* tp;  // null: table held
  std::vector<double> flight_base_cost;  // per flight, the table refitted on that flight alone
  std::vector<std::vector<char>> even, odd;  // one flight: alternate windows
  double even_base = 0.0, odd_base = 0.0;
  // The base model's own simulated drops of the flights, and their table entries: the view's floor.
  std::vector<EquationErrorFlight> own;
  TableParams own_tp;
};

// The base model's own simulated drops of the flights, in this view, with the table refitted to
// them together as it is to the flights: what a model that lacks nothing still scores here (the
// view is quasi-steady and point-mass; the model is not).
double viewFloor(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt, Context& cx) {
  std::vector<std::size_t> all;
  for (const DiagnosisFlight& d : given) {
    const dynamics::SimulationResult sim = dynamics::Simulator(d.scenario).run();
    cx.own.push_back(prepareEquationErrorFlight(recordFromSimulation(d.scenario, sim), d.scenario, opt.compare));
    all.push_back(all.size());
  }
  cx.own_tp = tableParams(cx.own, given[0].scenario.aero, opt);
  return baseCost(cx.own, all, {}, *cx.base_effects, given[0].scenario.aero, opt.refit_aero ? &cx.own_tp : nullptr, opt,
                  nullptr);
}

CandidateVerdict judge(const Context& cx, const EffectCandidate& cand, double cost_before, const DiagnosisOptions& opt) {
  CandidateVerdict v;
  v.candidate = cand;
  v.cost_before = cost_before;
  const std::vector<EquationErrorFlight>& flights = *cx.flights;
  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < flights.size(); ++k) all.push_back(k);
  const std::size_t ne = cand.fitted.size();
  try {
    Fit p{&flights, all, {}, &cand, {}, cx.base_effects, cx.table, cx.tp};
    const LmResult fit = levenbergMarquardt(problemOf(p, withTable(bestStart(p), cx.tp)), quietLm(opt));
    v.cost_after = costOf(p, fit.x);  // the data's cost: lm's includes the table's prior rows
    v.lm_cost_history = fit.cost_history;
    v.cost_reduction_pct = cost_before > 0.0 ? 100.0 * (cost_before - v.cost_after) / cost_before : 0.0;
    for (std::size_t i = 0; i < ne; ++i) {
      const FittedParameter& fp = cand.fitted[i];
      ParameterEstimate pe{fp.name, fp.unit, fit.x[i], fit.std_error[i], fp.null_value, fit.at_bound[i], NAN};
      if (fp.tests_presence) pe.z = std::abs(fit.x[i] - fp.null_value) / std::max(fit.std_error[i], 1e-300);
      v.params.push_back(pe);
    }
    if (cx.tp) {
      // The joint table stays a nuisance of this view: not flagged aero_refitted, so the overlay adds
      // only the effect and the simulated before/after keeps the scenario's table.
      v.table = *cx.table;
      for (std::size_t k = 0; k < cx.tp->entries.size(); ++k) v.table.setValue(cx.tp->entries[k], fit.x[ne + k]);
      const Eigen::MatrixXd& cov = fit.covariance;
      for (std::size_t k = 0; k < cx.tp->entries.size() && cov.rows() == static_cast<Eigen::Index>(ne + cx.tp->entries.size()); ++k) {
        double best = 0.0;
        const auto a = static_cast<Eigen::Index>(ne + k);
        for (std::size_t j = 0; j < ne; ++j) {
          const auto b = static_cast<Eigen::Index>(j);
          const double c = std::abs(cov(a, b)) / std::sqrt(cov(a, a) * cov(b, b));
          if (std::isfinite(c)) best = std::max(best, c);
        }
        v.confounded.emplace_back(cx.tp->entries[k].name, best);
      }
      std::sort(v.confounded.begin(), v.confounded.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
      v.confounded.resize(std::min<std::size_t>(v.confounded.size(), 5));
    }

    // Held out: the candidate fitted (with the table) without a flight, then that flight scored
    // with the candidate held at those values and the table refitted on it alone, against the
    // table refitted on it alone without the candidate. The table is a nuisance each flight may
    // have its own of; the effect's parameters must carry over.
    std::vector<std::vector<double>> subset;
    double before = 0.0, after = 0.0;
    const std::vector<double> start = withTable(std::vector<double>(fit.x.begin(), fit.x.begin() + static_cast<long>(ne)), cx.tp);
    auto holdOut = [&](const Fit& train, std::vector<std::size_t> test, std::vector<const std::vector<char>*> test_masks,
                       double test_base) {
      const LmResult ft = levenbergMarquardt(problemOf(train, start), quietLm(opt));
      const std::vector<double> theta(ft.x.begin(), ft.x.begin() + static_cast<long>(ne));
      subset.push_back(theta);
      after += costWithCandidateHeld(flights, std::move(test), std::move(test_masks), cand, theta, *cx.base_effects,
                                     *cx.table, cx.tp, opt);
      before += test_base;
    };
    if (flights.size() >= 2) {
      for (std::size_t k = 0; k < flights.size(); ++k) {
        std::vector<std::size_t> train;
        for (std::size_t j = 0; j < flights.size(); ++j)
          if (j != k) train.push_back(j);
        holdOut(Fit{&flights, train, {}, &cand, {}, cx.base_effects, cx.table, cx.tp}, {k}, {}, cx.flight_base_cost[k]);
      }
    } else {
      holdOut(Fit{&flights, {0}, {&cx.even[0]}, &cand, {}, cx.base_effects, cx.table, cx.tp}, {0}, {&cx.odd[0]}, cx.odd_base);
      holdOut(Fit{&flights, {0}, {&cx.odd[0]}, &cand, {}, cx.base_effects, cx.table, cx.tp}, {0}, {&cx.even[0]}, cx.even_base);
    }
    v.held_out_reduction_pct = before > 0.0 ? 100.0 * (before - after) / before : 0.0;
    scoreCandidate(v, subset, opt);
  } catch (const std::exception& e) {  // pds::Interrupted is not one: Ctrl-C still unwinds
    v.failed = true;
    v.failure = errorText(e);
    v.cost_after = cost_before;
  }
  return v;
}

// Where the leader changes the predicted C_L and C_D (its fitted values, its joint table).
WhereItActs whereItActs(const Context& cx, const CandidateVerdict& v) {
  WhereItActs w;
  const aero::AeroTable& table = cx.tp ? v.table : *cx.table;
  dynamics::EffectList with = *cx.base_effects;
  const dynamics::EffectList c = dynamics::createEffects({fittedSpec(v)}, "leader");
  with.insert(with.end(), c.begin(), c.end());
  double lo_t = INFINITY, hi_t = -INFINITY, lo_a = INFINITY, hi_a = -INFINITY;
  double lift = 0.0, drag = 0.0;
  for (const EquationErrorFlight& f : *cx.flights) {
    const EquationErrorPrediction a = predictEquationError(f, table, *cx.base_effects);
    const EquationErrorPrediction b = predictEquationError(f, table, with);
    std::vector<double> change(a.CL.size());
    for (std::size_t k = 0; k < change.size(); ++k) {
      const double dl = (b.CL[k] - a.CL[k]) * a.q_area_n[k], dd = (b.CD[k] - a.CD[k]) * a.q_area_n[k];
      change[k] = dl * dl + dd * dd;
      lift += dl * dl;
      drag += dd * dd;
    }
    const double peak = change.empty() ? 0.0 : *std::max_element(change.begin(), change.end());
    if (!(peak > 0.0)) continue;
    for (std::size_t k = 0; k < change.size(); ++k) {
      if (change[k] < kActsFraction * peak) continue;
      const std::size_t i = f.used[k];
      lo_t = std::min(lo_t, f.record.time_s[i]);
      hi_t = std::max(hi_t, f.record.time_s[i]);
      lo_a = std::min(lo_a, a.alpha_rad[k]);
      hi_a = std::max(hi_a, a.alpha_rad[k]);
      const int stage = staging::stageIndexAt(f.scenario.schedule, f.record.time_s[i]) + 1;
      if (std::find(w.stages.begin(), w.stages.end(), stage) == w.stages.end()) w.stages.push_back(stage);
    }
  }
  std::sort(w.stages.begin(), w.stages.end());
  w.t_start_s = std::isfinite(lo_t) ? lo_t : 0.0;
  w.t_end_s = std::isfinite(hi_t) ? hi_t : 0.0;
  w.alpha_lo_deg = std::isfinite(lo_a) ? lo_a * kRadToDeg : 0.0;
  w.alpha_hi_deg = std::isfinite(hi_a) ? hi_a * kRadToDeg : 0.0;
  if (lift > 0.0 || drag > 0.0) w.channels = lift >= drag ? std::vector<std::string>{"CL", "CD"} : std::vector<std::string>{"CD", "CL"};
  return w;
}

void signature(const Context& cx, const aero::AeroTable& table, DiagnosisResult& res) {
  SignatureTally tally;
  for (const EquationErrorFlight& f : *cx.flights) {
    std::vector<double> r;
    if (!equationErrorResiduals(f, table, *cx.base_effects, r)) continue;
    for (std::size_t k = 0; k < f.used.size(); ++k) {
      const std::size_t i = f.used[k];
      const int stage = staging::stageIndexAt(f.scenario.schedule, f.record.time_s[i]);
      tally.add("CL", stage, f.reduction.alpha_parafoil_rad[i], r[2 * k] * r[2 * k]);
      tally.add("CD", stage, f.reduction.alpha_parafoil_rad[i], r[2 * k + 1] * r[2 * k + 1]);
    }
  }
  tally.into(res);
}
}  // namespace

DiagnosisResult diagnoseEquationError(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (given.empty()) throw std::invalid_argument("diagnose: no flight given");
  DiagnosisResult res;
  res.domain = DiagnosisDomain::kEquationError;
  std::vector<EquationErrorFlight> flights;
  for (const DiagnosisFlight& f : given) flights.push_back(prepareEquationErrorFlight(f.target.record, f.scenario, opt.compare));
  const aero::AeroTable& prior = given[0].scenario.aero;
  const dynamics::EffectList base_effects = dynamics::createEffects(given[0].scenario.effects, "the scenario");
  const TableParams tp = tableParams(flights, prior, opt);
  Context cx{&flights, &base_effects, &prior, opt.refit_aero ? &tp : nullptr, {}, {}, {}, 0.0, 0.0, {}, {}};

  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < flights.size(); ++k) all.push_back(k);
  aero::AeroTable base_table = prior;
  if (opt.progress && opt.refit_aero)
    opt.progress("equation error: refitting " + std::to_string(tp.entries.size()) + " C_L and C_D entries alone");
  const double prior_cost = baseCost(flights, all, {}, base_effects, prior, nullptr, opt, nullptr);
  res.cost_before = baseCost(flights, all, {}, base_effects, prior, cx.tp, opt, &base_table);
  if (opt.refit_aero) {
    res.aero_refit.done = true;
    res.aero_refit.cost_prior_table = prior_cost;
    res.aero_refit.cost_refitted = res.cost_before;
    res.aero_refit.table = base_table;
    for (const aero::TableEntry& e : tp.entries) res.aero_refit.coefficients.push_back(e.name);
  }
  std::size_t stages = 0;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    std::vector<double> r;
    equationErrorResiduals(flights[k], base_table, base_effects, r);
    double c = 0.0;
    for (double x : r) c += x * x;
    res.flight_cost_before.push_back(c);
    res.noise_cost += flights[k].noise_cost;
    stages = std::max(stages, flights[k].stage_count);
    cx.flight_base_cost.push_back(baseCost(flights, {k}, {}, base_effects, prior, cx.tp, opt, nullptr));
  }
  if (opt.progress) opt.progress("equation error: what the view leaves on the model's own drops of these flights");
  try {
    res.view_floor_cost = viewFloor(given, opt, cx);
    res.simulations = static_cast<long>(given.size());  // the floor's drops; nothing else is simulated
  } catch (const dynamics::SimulationError& e) {
    throw std::runtime_error(std::string("the base model diverges on a flight's own drop, which the equation-error view's "
                                         "floor needs: ") + e.what());
  }
  if (flights.size() == 1) {
    const EquationErrorFlight& f = flights[0];
    cx.even.assign(1, std::vector<char>(f.used.size()));
    cx.odd.assign(1, std::vector<char>(f.used.size()));
    for (std::size_t k = 0; k < f.used.size(); ++k) {
      cx.even[0][k] = static_cast<long>(std::floor(f.t_rel_s[f.used[k]] / opt.window_s)) % 2 == 0;
      cx.odd[0][k] = !cx.even[0][k];
    }
    cx.even_base = baseCost(flights, {0}, {&cx.even[0]}, base_effects, prior, cx.tp, opt, nullptr);
    cx.odd_base = baseCost(flights, {0}, {&cx.odd[0]}, base_effects, prior, cx.tp, opt, nullptr);
  }
  signature(cx, base_table, res);

  const std::vector<EffectCandidate> candidates = enumerateCandidates(stages, opt.only_effects, given[0].scenario.effects);
  if (opt.progress) {
    std::ostringstream s;
    s << "equation error: base cost " << res.cost_before << " (on the model's own drops " << res.view_floor_cost
      << ", noise floor " << res.noise_cost << ") over "
      << flights.size() << " flight(s); trying " << candidates.size() << " candidate effects";
    opt.progress(s.str());
  }
  res.ranking = judgeCandidates(candidates, opt, [&](const EffectCandidate& c) { return judge(cx, c, res.cost_before, opt); });
  concludeDiagnosis(res, opt);
  if (res.verdict == Verdict::kEffectFound) res.ranking.front().acts = whereItActs(cx, res.ranking.front());
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace pds::analysis
