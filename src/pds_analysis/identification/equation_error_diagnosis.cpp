// The diagnosis in the equation-error view (equation_error.hpp): each candidate's parameters, with
// the table's C_L and C_D entries when --refit-aero is given, fitted to the flights' C_L and C_D
// along their own trajectories; judged by the one candidate judge (candidate_judge.hpp) in this view.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "pds_analysis/identification/candidate_judge.hpp"
#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/comparison/equation_error.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"

namespace pds::analysis {

namespace {
constexpr double kTableStep = 1e-3;
constexpr double kPriorBoundSigmas = 3.0;

// The table entries refitted with the candidates: C_L and C_D entries whose alpha interval the
// flights' used samples visit (C_M is not seen in C_L and C_D). Each has a Gaussian prior, its
// value with sigma = max(refit_relative |value|, refit_absolute_min) (a residual row of the fit),
// and bounds at 3 sigma: the residual is linear in the entries, and a clamped Gauss-Newton step
// against hard bounds alone stalls where the flights would pull an entry far.
std::vector<TableParameter> tableParams(const std::vector<EquationErrorFlight>& flights, const aero::AeroTable& table,
                                         const DiagnosisOptions& opt) {
  std::vector<TableParameter> tp;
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
    tp.push_back({e, v, v - kPriorBoundSigmas * sigma, v + kPriorBoundSigmas * sigma, kTableStep, sigma});
  }
  return tp;
}

// The base model's own simulated drops of the flights, in this view, with the table refitted to
// them together as it is to the flights: what a model that lacks nothing still scores here (the
// view is quasi-steady and point-mass; the model is not).
double viewFloor(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt) {
  std::vector<EquationErrorFlight> own;
  std::vector<std::size_t> all;
  for (const DiagnosisFlight& d : given) {
    const dynamics::SimulationResult sim = dynamics::Simulator(d.scenario).run();
    own.push_back(prepareEquationErrorFlight(recordFromSimulation(d.scenario, sim), d.scenario, opt.compare));
    all.push_back(all.size());
  }
  const EquationErrorView view(own, given[0].scenario.aero);
  FitProblem own_drops(view, all);
  own_drops.table = tableParams(own, given[0].scenario.aero, opt);
  return nuisanceBaseCost(own_drops, opt);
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
  const EquationErrorView view(flights, prior);
  const std::vector<TableParameter> tp = tableParams(flights, prior, opt);

  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < flights.size(); ++k) all.push_back(k);
  if (opt.progress && opt.refit_aero)
    opt.progress("equation error: refitting " + std::to_string(tp.size()) + " C_L and C_D entries alone");
  FitProblem base(view, all);
  const double prior_cost = base.cost({});
  base.table = tp;
  aero::AeroTable base_table = prior;
  res.cost_before = nuisanceBaseCost(base, opt, &base_table);
  if (opt.refit_aero) {
    res.aero_refit.done = true;
    res.aero_refit.cost_prior_table = prior_cost;
    res.aero_refit.cost_refitted = res.cost_before;
    res.aero_refit.table = base_table;
    for (const TableParameter& e : tp) res.aero_refit.coefficients.push_back(e.entry.name);
  }
  std::size_t stages = 0;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    std::vector<double> r;
    view.residuals(k, {}, &base_table, r);
    double c = 0.0;
    for (double x : r) c += x * x;
    res.flight_cost_before.push_back(c);
    res.flight_names.push_back(given[k].target.name);
    res.noise_cost += flights[k].noise_cost;
    stages = std::max(stages, flights[k].stage_count);
  }
  if (opt.progress) opt.progress("equation error: what the view leaves on the model's own drops of these flights");
  try {
    res.view_floor_cost = viewFloor(given, opt);
    res.simulations = static_cast<long>(given.size());  // the floor's drops; nothing else is simulated
  } catch (const dynamics::SimulationError& e) {
    throw std::runtime_error(std::string("the base model diverges on a flight's own drop, which the equation-error view's "
                                         "floor needs: ") + e.what());
  }
  residualSignature(view, &base_table, res);

  const std::vector<EffectCandidate> candidates =
      opt.candidates.empty() ? enumerateCandidates(stages, opt.only_effects, given[0].scenario.effects) : opt.candidates;
  if (opt.progress) {
    std::ostringstream s;
    s << "equation error: base cost " << res.cost_before << " (on the model's own drops " << res.view_floor_cost
      << ", noise floor " << res.noise_cost << ") over "
      << flights.size() << " flight(s); trying " << candidates.size() << " candidate effects";
    opt.progress(s.str());
  }
  JudgeSetup setup;
  setup.view = &view;
  setup.cost_before = res.cost_before;
  setup.nuisance_table = tp;
  setup.splits = heldOutSplits(view, opt.window_s, tp, opt);
  res.ranking = judgeCandidates(candidates, opt, [&](const EffectCandidate& c) { return judgeCandidate(setup, c, opt); });
  concludeDiagnosis(res, opt);
  if (res.verdict == Verdict::kEffectFound) {
    CandidateVerdict& lead = res.ranking.front();
    lead.acts = whereItActs(view, lead, tp.empty() ? nullptr : &lead.table);
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace pds::analysis
