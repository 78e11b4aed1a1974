#include "pds_sweep/study.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pds_common/quoted_text.hpp"
#include "pds_common/yaml_fields.hpp"

namespace pds::sweep {

namespace {
constexpr const char* kFormat = "pds-study/1";
constexpr double kMaxRuns = 1e8;

const YAML::Node mapAt(const YamlFields& f, const YAML::Node& parent, const std::string& key, const std::string& path) {
  return f.requireMap(parent, key, path);
}

// A whole number in [lo, hi] (YAML gives doubles; "21" and "21.0" are both fine).
long wholeNumber(const YamlFields& f, const YAML::Node& parent, const std::string& key, const std::string& path,
                 double lo, double hi) {
  const double v = f.number(parent, key, path);
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream o;
    o << "expected a whole number from " << lo << " to " << hi << ", got " << v;
    f.fail(YamlFields::join(path, key), o.str());
  }
  return static_cast<long>(v);
}

std::uint64_t seedValue(const YamlFields& f, const YAML::Node& mc, const std::string& path) {
  const YAML::Node n = f.require(mc, "seed", path);
  const std::string text = n.IsScalar() ? n.Scalar() : "";
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE || *end != '\0')
    f.fail(path + ".seed", "expected a whole number from 0 to 18446744073709551615, got " + quoteInput(text));
  return v;
}

ParameterPath parsePath(const YamlFields& f, const std::string& name, const std::string& key,
                        const dynamics::Scenario& scenario) {
  try {
    return ParameterPath::parse(name, scenario);
  } catch (const std::invalid_argument& e) {
    f.fail(key, e.what());
  }
}

void checkValue(const YamlFields& f, const ParameterPath& p, double v, const std::string& key) {
  try {
    p.checkValue(v);
  } catch (const std::invalid_argument& e) {
    f.fail(key, e.what());
  }
}

GridAxis parseAxis(const YamlFields& f, const std::string& name, const YAML::Node& spec, const dynamics::Scenario& sc) {
  const std::string key = "grid." + name;
  GridAxis axis{parsePath(f, name, key, sc), {}};
  if (!spec.IsMap()) f.fail(key, "expected {from: A, to: B, steps: N} or {values: [...]}");
  if (spec["values"]) {
    f.onlyKeys(spec, {"values"}, key);
    axis.values = f.numbers(spec, "values", key);
    if (axis.values.empty()) f.fail(key + ".values", "expected at least one value");
  } else {
    f.onlyKeys(spec, {"from", "to", "steps"}, key);
    const double from = f.number(spec, "from", key);
    const double to = f.number(spec, "to", key);
    const long steps = wholeNumber(f, spec, "steps", key, 1, kMaxRuns);
    if (steps == 1 && from != to) f.fail(key + ".steps", "steps: 1 needs from == to (or give values: [...])");
    for (long k = 0; k < steps; ++k)
      axis.values.push_back(k == steps - 1 ? to : from + (to - from) * static_cast<double>(k) / static_cast<double>(steps - 1));
  }
  for (std::size_t i = 0; i < axis.values.size(); ++i)
    checkValue(f, axis.path, axis.values[i], key + (spec["values"] ? ".values[" + std::to_string(i) + "]" : ""));
  return axis;
}

Dispersion parseDispersion(const YamlFields& f, const std::string& name, const YAML::Node& spec,
                           const dynamics::Scenario& sc) {
  const std::string key = "monte_carlo.parameters." + name;
  Dispersion d{parsePath(f, name, key, sc), {}};
  if (d.path.isCombine()) f.fail(key, "staging.combine is a choice of stage: put it in grid, not monte_carlo");
  if (!spec.IsMap()) f.fail(key, "expected {distribution: normal|uniform|lognormal, ...}");
  const std::string kind = f.text(spec, "distribution", key);
  Distribution& dist = d.distribution;
  auto positiveSigma = [&](const char* k) {
    const double s = f.number(spec, k, key);
    if (!(s > 0.0)) f.fail(key + "." + k, "expected a positive sigma, got " + std::to_string(s));
    return s;
  };
  if (kind == "normal") {
    f.onlyKeys(spec, {"distribution", "mean", "sigma"}, key);
    dist = {Distribution::Kind::kNormal, f.number(spec, "mean", key), positiveSigma("sigma")};
    checkValue(f, d.path, dist.a, key + ".mean");
  } else if (kind == "uniform") {
    f.onlyKeys(spec, {"distribution", "low", "high"}, key);
    dist = {Distribution::Kind::kUniform, f.number(spec, "low", key), f.number(spec, "high", key)};
    if (!(dist.a < dist.b)) f.fail(key, "expected low < high, got low " + std::to_string(dist.a) + " and high " + std::to_string(dist.b));
    checkValue(f, d.path, dist.a, key + ".low");
    checkValue(f, d.path, dist.b, key + ".high");
  } else if (kind == "lognormal") {
    f.onlyKeys(spec, {"distribution", "mu", "sigma"}, key);
    dist = {Distribution::Kind::kLognormal, f.number(spec, "mu", key), positiveSigma("sigma")};
    checkValue(f, d.path, std::exp(dist.a), key + ".mu");
  } else {
    f.fail(key + ".distribution", "expected normal, uniform or lognormal, got " + quoteInput(kind));
  }
  return d;
}

std::vector<std::string> names(const YAML::Node& map) {
  std::vector<std::string> out;
  for (const auto& kv : map) out.push_back(kv.first.as<std::string>());
  return out;
}
}  // namespace

const std::vector<std::string>& recordableQuantities() {
  static const std::vector<std::string> q{"settled_alpha", "trim",     "min_alpha", "peak_line_load", "peak_q_area",
                                          "peak_vehicle_accel", "diverged", "ended_by"};
  return q;
}

std::vector<std::string> Study::parameterNames() const {
  std::vector<std::string> out;
  if (monte_carlo)
    for (const auto& d : monte_carlo->parameters) out.push_back(d.path.text());
  else
    for (const auto& a : grid) out.push_back(a.path.text());
  return out;
}

long Study::pointCount() const {
  if (monte_carlo) return monte_carlo->samples;
  long n = 1;
  for (const auto& a : grid) n *= static_cast<long>(a.values.size());
  return n;
}

bool Study::records(const std::string& q) const { return std::find(record.begin(), record.end(), q) != record.end(); }

Study parseStudy(const std::string& text, const std::string& source, const dynamics::Scenario& sc) {
  const YamlFields f(source);
  const YAML::Node root = f.loadText(text);
  if (!root.IsMap()) f.fail("", "expected a mapping of study keys (format: pds-study/1)");
  f.onlyKeys(root, {"format", "name", "description", "duration_s", "output_rate_hz", "grid", "monte_carlo",
                    "compare_combined", "record"}, "");
  const std::string format = f.text(root, "format", "");
  if (format != kFormat) f.fail("format", std::string("expected '") + kFormat + "', got " + quoteInput(format));
  Study s;
  s.source = source;
  s.text = text;
  s.name = root["name"] ? f.text(root, "name", "") : std::filesystem::path(source).stem().string();
  if (root["duration_s"]) s.duration_s = f.inRange(root, "duration_s", "", bounds::kDuration_s);
  if (root["output_rate_hz"]) s.output_rate_hz = f.inRange(root, "output_rate_hz", "", bounds::kOutputRate_hz);
  if (s.duration_s || s.output_rate_hz)  // the runs simulate the scenario with these overrides
    if (const std::string why = sampleCountProblem(s.duration_s.value_or(sc.duration_s),
                                                   s.output_rate_hz.value_or(sc.output_rate_hz));
        !why.empty())
      f.fail(s.duration_s ? "duration_s" : "output_rate_hz", why);

  if (root["grid"] && root["monte_carlo"])
    f.fail("monte_carlo", "a study is either a grid or a Monte Carlo study, not both: split it in two");
  if (!root["grid"] && !root["monte_carlo"]) f.fail("", "expected a grid: or a monte_carlo: section");
  if (root["grid"]) {
    const YAML::Node g = mapAt(f, root, "grid", "");
    if (g.size() == 0) f.fail("grid", "expected at least one parameter");
    for (const std::string& name : names(g)) s.grid.push_back(parseAxis(f, name, g[name], sc));
  } else {
    const YAML::Node m = mapAt(f, root, "monte_carlo", "");
    f.onlyKeys(m, {"samples", "seed", "parameters"}, "monte_carlo");
    MonteCarlo mc;
    mc.samples = wholeNumber(f, m, "samples", "monte_carlo", 1, kMaxRuns);
    mc.seed = seedValue(f, m, "monte_carlo");
    const YAML::Node params = mapAt(f, m, "parameters", "monte_carlo");
    if (params.size() == 0) f.fail("monte_carlo.parameters", "expected at least one parameter");
    for (const std::string& name : names(params)) mc.parameters.push_back(parseDispersion(f, name, params[name], sc));
    s.monte_carlo = std::move(mc);
  }
  if (root["compare_combined"]) {
    const YAML::Node c = root["compare_combined"];
    const std::vector<double> v = c.IsSequence() ? f.numbers(root, "compare_combined", "")
                                                 : std::vector<double>{f.number(root, "compare_combined", "")};
    const double last = static_cast<double>(sc.schedule.stages.size()) - 1.0;
    for (double k : v) {
      if (k != std::floor(k) || k < 1 || k > last)
        f.fail("compare_combined", "expected stage numbers from 1 to " + std::to_string(static_cast<int>(last)) +
                                       " (a stage combined with the one after it), got " + std::to_string(k));
      s.compare_combined.push_back(static_cast<int>(k));
    }
    if (s.compare_combined.empty()) f.fail("compare_combined", "expected at least one stage number");
    staging::StageSchedule probe = sc.schedule;
    try {
      combineStagesNumbered(probe, s.compare_combined);
    } catch (const std::invalid_argument& e) {
      f.fail("compare_combined", e.what());
    }
  }
  const auto& known = recordableQuantities();
  if (root["record"]) {
    const YAML::Node r = root["record"];
    if (!r.IsSequence() || r.size() == 0) f.fail("record", "expected a list of quantities");
    std::vector<std::string> asked;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::string q = r[i].IsScalar() ? r[i].Scalar() : "";
      if (std::find(known.begin(), known.end(), q) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        f.fail("record[" + std::to_string(i) + "]", "unknown quantity '" + q + "' (expected one of: " + list + ")");
      }
      asked.push_back(q);
    }
    for (const auto& k : known)
      if (std::find(asked.begin(), asked.end(), k) != asked.end()) s.record.push_back(k);
  } else {
    s.record = known;
  }
  double runs = s.monte_carlo ? static_cast<double>(s.monte_carlo->samples) : 1.0;
  for (const auto& a : s.grid) runs *= static_cast<double>(a.values.size());
  if (runs * s.variantCount() > kMaxRuns)
    f.fail(s.monte_carlo ? "monte_carlo.samples" : "grid", "more than 1e8 runs: split the study");
  return s;
}

Study loadStudy(const std::filesystem::path& path, const dynamics::Scenario& scenario) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the study file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseStudy(text.str(), path.string(), scenario);
}

}  // namespace pds::sweep
