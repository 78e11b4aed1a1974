#include "pds_analysis/identification/effect_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pds::analysis {

dynamics::EffectSpec EffectCandidate::spec(const std::vector<double>& values) const {
  dynamics::EffectSpec s;
  s.id = effect;
  s.params = settings;
  for (std::size_t i = 0; i < fitted.size(); ++i) s.params.emplace_back(fitted[i].name, values[i]);
  return s;
}

std::vector<double> EffectCandidate::startValues() const {
  std::vector<double> x;
  for (const FittedParameter& p : fitted) x.push_back(p.start);
  return x;
}

std::string candidateLabel(const std::string& effect, const std::vector<std::pair<std::string, double>>& shown) {
  std::ostringstream label;
  label << effect;
  for (std::size_t i = 0; i < shown.size(); ++i) label << (i ? ", " : "(") << shown[i].first << "=" << shown[i].second;
  if (!shown.empty()) label << ")";
  return label.str();
}

namespace {
bool sameSettings(const dynamics::EffectSpec& have, const EffectCandidate& c) {
  if (have.id != c.effect) return false;
  for (const auto& setting : c.settings) {
    const std::string& name = setting.first;
    const double value = setting.second;
    const std::optional<double> given = have.given(name);
    // The scenario's effect uses the default when it does not name the parameter.
    const double v = given ? *given : dynamics::EffectRegistry::instance().create(c.effect)->parameter(name);
    if (v != value) return false;
  }
  return true;
}
}  // namespace

std::vector<EffectCandidate> enumerateCandidates(std::size_t stage_count, const std::vector<std::string>& only,
                                                 const std::vector<dynamics::EffectSpec>& exclude) {
  const dynamics::EffectRegistry& reg = dynamics::EffectRegistry::instance();
  std::vector<EffectCandidate> out;
  for (const std::string& id : reg.ids()) {
    if (!only.empty() && std::find(only.begin(), only.end(), id) == only.end()) continue;
    const std::unique_ptr<dynamics::Effect> proto = reg.create(id);
    EffectCandidate base;
    base.effect = id;
    base.description = proto->description();
    std::vector<std::string> discrete;
    for (const dynamics::EffectParameter& p : proto->parameters()) {
      if (p.discrete)
        discrete.push_back(p.name);
      else if (p.fixed)
        base.settings.emplace_back(p.name, p.value);
      else
        base.fitted.push_back({p.name, p.value, p.lower, p.upper, p.null_value, p.tests_presence, p.unit});
    }
    // Discrete parameters are stage numbers: one candidate per stage the flights have.
    std::vector<EffectCandidate> expanded{base};
    for (const std::string& d : discrete) {
      std::vector<EffectCandidate> next;
      for (const EffectCandidate& c : expanded)
        for (std::size_t k = 1; k <= stage_count; ++k) {
          EffectCandidate e = c;
          e.settings.emplace_back(d, static_cast<double>(k));
          next.push_back(std::move(e));
        }
      expanded = std::move(next);
    }
    for (EffectCandidate& c : expanded) {
      std::vector<std::pair<std::string, double>> shown;
      for (const auto& setting : c.settings)
        if (std::find(discrete.begin(), discrete.end(), setting.first) != discrete.end()) shown.push_back(setting);
      c.label = candidateLabel(c.effect, shown);
      const bool already = std::any_of(exclude.begin(), exclude.end(), [&](const auto& e) { return sameSettings(e, c); });
      if (!already && !c.fitted.empty()) out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace pds::analysis
