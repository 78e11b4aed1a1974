// Bounds of the aero fit (format pds-fit-bounds/1) and which table entries it fits.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/fit_effects.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_common/yaml_fields.hpp"

namespace pds::analysis {

namespace {
constexpr const char* kBoundsFormat = "pds-fit-bounds/1";

std::size_t entryIndex(const std::vector<aero::TableEntry>& entries, const std::string& name) {
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].name == name) return i;
  return entries.size();
}

std::string knownNames(const std::vector<aero::TableEntry>& entries) {
  std::string s;
  for (const auto& e : entries) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}
}  // namespace

FitBounds relativeFitBounds(const aero::AeroTable& prior, double relative, double absolute_min) {
  FitBounds b;
  for (const aero::TableEntry& e : prior.entries()) {
    const double v = prior.value(e);
    const double h = std::max(relative * std::abs(v), absolute_min);
    b.selected.push_back(true);
    b.lower.push_back(v - h);
    b.upper.push_back(v + h);
  }
  return b;
}

FitBounds parseFitBounds(const std::string& yaml_text, const std::string& source, const aero::AeroTable& prior) {
  const YamlFields f(source);
  const YAML::Node root = f.loadText(yaml_text);
  if (!root.IsMap()) f.fail("", "expected a mapping with keys format, default, coefficients and/or effects");
  f.onlyKeys(root, {"format", "default", "coefficients", "effects"}, "");
  const std::string format = f.text(root, "format", "");
  if (format != kBoundsFormat) f.fail("format", std::string("expected '") + kBoundsFormat + "', got " + quoteInput(format));
  if (!root["default"] && !root["coefficients"] && !root["effects"])
    f.fail("", "expected a 'default', 'coefficients' or 'effects' key: nothing to fit");
  const std::vector<aero::TableEntry> entries = prior.entries();
  FitBounds b;
  b.selected.assign(entries.size(), false);
  b.lower.assign(entries.size(), 0.0);
  b.upper.assign(entries.size(), 0.0);
  if (root["default"]) {
    const YAML::Node d = f.requireMap(root, "default", "");
    f.onlyKeys(d, {"relative", "absolute_min"}, "default");
    const double rel = f.nonNegative(d, "relative", "default");
    const double abs_min = d["absolute_min"] ? f.nonNegative(d, "absolute_min", "default") : 0.0;
    if (!(rel > 0.0) && !(abs_min > 0.0)) f.fail("default", "relative and absolute_min are both zero: every bound would be empty");
    b = relativeFitBounds(prior, rel, abs_min);
  }
  if (root["coefficients"]) {
    const YAML::Node c = f.requireMap(root, "coefficients", "");
    for (const auto& kv : c) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = "coefficients." + name;
      const std::size_t i = entryIndex(entries, name);
      if (i == entries.size()) f.fail(path, "unknown coefficient '" + name + "'; expected one of " + knownNames(entries));
      if (!kv.second.IsMap()) f.fail(path, "expected a mapping {lower: .., upper: ..}");
      f.onlyKeys(kv.second, {"lower", "upper"}, path);
      const double lo = f.number(kv.second, "lower", path);
      const double hi = f.number(kv.second, "upper", path);
      if (!(lo < hi)) {
        std::ostringstream m;
        m << "expected lower < upper, got lower " << lo << ", upper " << hi;
        f.fail(path, m.str());
      }
      const double v = prior.value(entries[i]);
      if (v < lo || v > hi) {
        std::ostringstream m;
        m << "the prior value " << v << " lies outside its bounds [" << lo << ", " << hi << "]";
        f.fail(path, m.str());
      }
      b.selected[i] = true;
      b.lower[i] = lo;
      b.upper[i] = hi;
    }
  }
  if (root["effects"]) b.effects = parseFittedEffects(f, root["effects"], "effects");
  return b;
}

FitBounds loadFitBounds(const std::string& path, const aero::AeroTable& prior) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the bounds file");
  std::ostringstream s;
  s << in.rdbuf();
  return parseFitBounds(s.str(), path, prior);
}

void restrictFitBounds(FitBounds& b, const aero::AeroTable& prior, const std::vector<std::string>& names) {
  const std::vector<aero::TableEntry> entries = prior.entries();
  std::vector<bool> keep(entries.size(), false);
  for (const std::string& n : names) {
    const std::size_t i = entryIndex(entries, n);
    if (i == entries.size()) throw InputError("--coefficients", n, "unknown coefficient; expected one of " + knownNames(entries));
    keep[i] = true;
  }
  for (std::size_t i = 0; i < entries.size(); ++i) b.selected[i] = b.selected[i] && keep[i];
}

}  // namespace pds::analysis
