#include "pds_analysis/identification/fit_effects.hpp"

#include <algorithm>
#include <sstream>

#include "pds_dynamics/effect_registry.hpp"

namespace pds::analysis {

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string parameterNames(const dynamics::Effect& e) {
  std::string s;
  for (const auto& p : e.parameters()) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

const dynamics::EffectParameter* declared(const dynamics::Effect& e, const std::string& name) {
  for (const auto& p : e.parameters())
    if (p.name == name) return &p;
  return nullptr;
}
}  // namespace

dynamics::EffectSpec FittedEffect::spec(const double* values) const {
  dynamics::EffectSpec s;
  s.id = id;
  s.params = fixed;
  for (std::size_t k = 0; k < fitted.size(); ++k) s.params.emplace_back(fitted[k].name, values[k]);
  return s;
}

std::vector<FittedEffect> parseFittedEffects(const YamlFields& f, const YAML::Node& list, const std::string& path) {
  if (!list.IsSequence()) f.fail(path, "expected a list of {id, params, fit}");
  const dynamics::EffectRegistry& registry = dynamics::EffectRegistry::instance();
  std::vector<FittedEffect> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    const YAML::Node n = list[i];
    if (!n.IsMap()) f.fail(at, "expected a mapping {id, params, fit}");
    f.onlyKeys(n, {"id", "params", "fit"}, at);
    FittedEffect fe;
    fe.id = f.text(n, "id", at);
    if (!registry.has(fe.id)) {
      std::string known;
      for (const auto& id : registry.ids()) known += (known.empty() ? "" : ", ") + id;
      f.fail(at + ".id", "unknown effect '" + fe.id + "'; expected one of " + known);
    }
    const std::unique_ptr<dynamics::Effect> effect = registry.create(fe.id);
    if (n["params"]) {
      const YAML::Node p = f.requireMap(n, "params", at);
      for (const auto& kv : p) {
        const std::string name = f.key(kv.first, at + ".params");
        const std::string key = at + ".params." + name;
        const dynamics::EffectParameter* d = declared(*effect, name);
        if (!d) f.fail(key, "unknown parameter of " + fe.id + "; expected one of " + parameterNames(*effect));
        const double v = f.number(kv.second, key);
        if (v < d->lower || v > d->upper) f.fail(key, "expected a value in [" + num(d->lower) + ", " + num(d->upper) + "], got " + num(v));
        fe.fixed.emplace_back(name, v);
      }
    }
    const YAML::Node fit = f.requireMap(n, "fit", at);
    if (fit.size() == 0) f.fail(at + ".fit", "expected at least one parameter to fit");
    for (const auto& kv : fit) {
      const std::string name = f.key(kv.first, at + ".fit");
      const std::string key = at + ".fit." + name;
      const dynamics::EffectParameter* d = declared(*effect, name);
      if (!d) f.fail(key, "unknown parameter of " + fe.id + "; expected one of " + parameterNames(*effect));
      if (d->discrete) f.fail(key, "is a discrete choice (" + d->unit + "): hold it under params instead of fitting it");
      if (std::any_of(fe.fixed.begin(), fe.fixed.end(), [&](const auto& h) { return h.first == name; }))
        f.fail(key, "is also held under params: hold it or fit it, not both");
      if (!kv.second.IsMap() && !kv.second.IsNull()) f.fail(key, "expected a mapping {lower, upper, start} (each optional)");
      FittedEffectParameter p{name, d->lower, d->upper, d->value};
      if (kv.second.IsMap()) {
        f.onlyKeys(kv.second, {"lower", "upper", "start"}, key);
        if (kv.second["lower"]) p.lower = f.number(kv.second, "lower", key);
        if (kv.second["upper"]) p.upper = f.number(kv.second, "upper", key);
        if (kv.second["start"]) p.start = f.number(kv.second, "start", key);
      }
      if (!(p.lower < p.upper)) f.fail(key, "expected lower < upper, got lower " + num(p.lower) + ", upper " + num(p.upper));
      if (p.lower < d->lower || p.upper > d->upper)
        f.fail(key, "bounds [" + num(p.lower) + ", " + num(p.upper) + "] reach beyond the effect's own [" + num(d->lower) +
                        ", " + num(d->upper) + "]");
      if (p.start < p.lower || p.start > p.upper)
        f.fail(key, "the start " + num(p.start) + " lies outside the bounds [" + num(p.lower) + ", " + num(p.upper) +
                        "] (give start:)");
      fe.fitted.push_back(p);
    }
    out.push_back(std::move(fe));
  }
  return out;
}

}  // namespace pds::analysis
