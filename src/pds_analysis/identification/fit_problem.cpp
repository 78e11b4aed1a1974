#include "pds_analysis/identification/fit_problem.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "pds_dynamics/effect_registry.hpp"

namespace pds::analysis {

FitProblem::FitProblem(const ResidualView& view, std::vector<std::size_t> flights, std::vector<const std::vector<char>*> masks)
    : view_(&view), flights_(std::move(flights)), masks_(std::move(masks)), evaluations_(std::make_shared<std::atomic<long>>(0)) {
  if (!masks_.empty() && masks_.size() != flights_.size())
    throw std::invalid_argument("FitProblem: one mask per used flight, or none");
  for (std::size_t k : flights_)
    if (k >= view.flightCount()) throw std::invalid_argument("FitProblem: no flight " + std::to_string(k) + " in the view");
}

std::size_t FitProblem::size() const {
  std::size_t n = table.size();
  for (const FittedEffect& e : effects) n += e.fitted.size();
  return n;
}

namespace {
// One value per parameter, in the problem's order: the table's, then each effect's.
template <class T, class OfTable, class OfEffect>
std::vector<T> perParameter(const std::vector<TableParameter>& table, const std::vector<FittedEffect>& effects,
                            OfTable of_table, OfEffect of_effect) {
  std::vector<T> out;
  for (const TableParameter& t : table) out.push_back(of_table(t));
  for (const FittedEffect& e : effects)
    for (const FittedEffectParameter& p : e.fitted) out.push_back(of_effect(e, p));
  return out;
}
}  // namespace

std::vector<std::string> FitProblem::names() const {
  return perParameter<std::string>(table, effects, [](const TableParameter& t) { return t.entry.name; },
                                   [](const FittedEffect& e, const FittedEffectParameter& p) { return e.id + "." + p.name; });
}

std::vector<double> FitProblem::start() const {
  return perParameter<double>(table, effects, [](const TableParameter& t) { return t.start; },
                              [](const FittedEffect&, const FittedEffectParameter& p) { return p.start; });
}

std::vector<double> FitProblem::lower() const {
  return perParameter<double>(table, effects, [](const TableParameter& t) { return t.lower; },
                              [](const FittedEffect&, const FittedEffectParameter& p) { return p.lower; });
}

std::vector<double> FitProblem::upper() const {
  return perParameter<double>(table, effects, [](const TableParameter& t) { return t.upper; },
                              [](const FittedEffect&, const FittedEffectParameter& p) { return p.upper; });
}

std::vector<double> FitProblem::fdSteps() const {
  const double fraction = view_->effectStepOfSpan();
  return perParameter<double>(table, effects, [](const TableParameter& t) { return t.fd_step; },
                              [fraction](const FittedEffect&, const FittedEffectParameter& p) { return fraction * (p.upper - p.lower); });
}

aero::AeroTable FitProblem::tableAt(const std::vector<double>& x) const {
  aero::AeroTable t = base_table ? *base_table : view_->table();
  for (std::size_t k = 0; k < table.size(); ++k) t.setValue(table[k].entry, x[k]);
  return t;
}

std::vector<dynamics::EffectSpec> FitProblem::effectsAt(const std::vector<double>& x) const {
  std::vector<dynamics::EffectSpec> out = held;
  std::size_t at = table.size();
  for (const FittedEffect& e : effects) {
    out.push_back(e.spec(x.data() + at));
    at += e.fitted.size();
  }
  return out;
}

std::vector<std::optional<std::vector<double>>> FitProblem::flightResiduals(const std::vector<double>& x, int threads) const {
  if (x.size() != size()) throw std::logic_error("FitProblem: " + std::to_string(x.size()) + " values for " + std::to_string(size()) + " parameters");
  // The table is built only where the problem changes it: else each flight keeps its own.
  const bool own_table = !table.empty() || base_table;
  std::optional<aero::AeroTable> t;
  if (own_table) t = tableAt(x);
  const std::vector<dynamics::EffectSpec> extra = effectsAt(x);
  std::vector<std::optional<std::vector<double>>> per(flights_.size());
  parallelFor(flights_.size(), threads, [&](std::size_t k) {
    std::vector<double> r;
    if (view_->residuals(flights_[k], extra, t ? &*t : nullptr, r)) per[k] = std::move(r);
  });
  *evaluations_ += static_cast<long>(flights_.size());
  return per;
}

void appendMasked(const std::vector<double>& r, const std::vector<char>* mask, std::vector<double>& out) {
  if (mask && mask->size() != r.size()) throw std::logic_error("FitProblem: a mask of another length than its flight's residuals");
  for (std::size_t i = 0; i < r.size(); ++i) out.push_back(!mask || (*mask)[i] ? r[i] : 0.0);
}

bool FitProblem::residuals(const std::vector<double>& x, std::vector<double>& r, int threads) const {
  const std::vector<std::optional<std::vector<double>>> per = flightResiduals(x, threads);
  r.clear();
  for (std::size_t k = 0; k < flights_.size(); ++k) {
    if (!per[k]) return false;
    appendMasked(*per[k], masks_.empty() ? nullptr : masks_[k], r);
  }
  return true;
}

double FitProblem::cost(const std::vector<double>& x) const {
  std::vector<double> r;
  if (!residuals(x, r)) return INFINITY;
  double c = 0.0;
  for (double v : r) c += v * v;
  return c;
}

LmProblem FitProblem::lm(const std::vector<double>& x0) const {
  LmProblem p;
  p.names = names();
  p.lower = lower();
  p.upper = upper();
  p.fd_step = fdSteps();
  p.x0 = x0;
  p.residuals = [this](const std::vector<double>& x, std::vector<double>& r) {
    if (!residuals(x, r)) return false;
    for (std::size_t k = 0; k < table.size(); ++k)
      if (table[k].prior_sigma > 0.0) r.push_back((x[k] - table[k].start) / table[k].prior_sigma);
    return true;
  };
  return p;
}

FittedEffect fittedEffectOf(const EffectCandidate& c) {
  FittedEffect e{c.effect, c.settings, {}};
  for (const FittedParameter& p : c.fitted) e.fitted.push_back({p.name, p.lower, p.upper, p.start});
  return e;
}

EffectCandidate candidateOf(const FittedEffect& e) {
  const std::unique_ptr<dynamics::Effect> proto = dynamics::EffectRegistry::instance().create(e.id);
  EffectCandidate c;
  c.effect = e.id;
  c.description = proto->description();
  c.settings = e.fixed;
  c.label = candidateLabel(e.id, e.fixed);
  for (const FittedEffectParameter& f : e.fitted)
    for (const dynamics::EffectParameter& p : proto->parameters())
      if (p.name == f.name) c.fitted.push_back({f.name, f.start, f.lower, f.upper, p.null_value, p.tests_presence, p.unit});
  return c;
}

}  // namespace pds::analysis
