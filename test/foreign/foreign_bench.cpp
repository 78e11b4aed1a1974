#include "foreign_bench.hpp"

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <stdexcept>

namespace pds_foreign {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& key, const std::string& what) {
  throw std::runtime_error(path.string() + ": key '" + key + "': " + what);
}

double number(const YAML::Node& n, const std::filesystem::path& path, const std::string& key) {
  if (!n || !n.IsScalar()) fail(path, key, "expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, key, "expected a number, got '" + n.Scalar() + "'");
  }
}

std::string text(const YAML::Node& n, const std::filesystem::path& path, const std::string& key) {
  if (!n || !n.IsScalar()) fail(path, key, "expected a string");
  return n.Scalar();
}

// The effect fields the manifest may set, by name.
double* effectField(Effects& e, const std::string& name) {
  static const std::map<std::string, double Effects::*> fields = {
      {"stage1_lift_factor", &Effects::stage1_lift_factor},
      {"stage2_drag_peak", &Effects::stage2_drag_peak},
      {"drag_bump_s", &Effects::drag_bump_s},
      {"line_twist_deg", &Effects::line_twist_deg},
      {"twist_period_s", &Effects::twist_period_s},
      {"twist_decay_s", &Effects::twist_decay_s},
      {"side_drag_ratio", &Effects::side_drag_ratio},
      {"normal_added_mass_factor", &Effects::normal_added_mass_factor},
      {"fill_delay_s", &Effects::fill_delay_s},
      {"fads_wind_bias_mps", &Effects::fads_wind_bias_mps},
      {"fads_alpha_deg", &Effects::fads_alpha_deg},
      {"rotational_damping", &Effects::rotational_damping},
      {"cm_shift", &Effects::cm_shift},
  };
  auto it = fields.find(name);
  return it == fields.end() ? nullptr : &(e.*(it->second));
}

// A flow mapping {k: v, ...} of a manifest map, for the truth file.
std::string flowMap(const std::map<std::string, double>& m) {
  std::ostringstream s;
  s.precision(10);
  s << "{";
  for (auto it = m.begin(); it != m.end(); ++it) s << (it == m.begin() ? "" : ", ") << it->first << ": " << it->second;
  s << "}";
  return s.str();
}
}  // namespace

bool inTrimBand(const std::string& trim, double a) {
  if (trim == "low") return a >= kLowTrimMinDeg && a <= kLowTrimMaxDeg;
  if (trim == "high") return a >= kHighTrimMinDeg && a <= kHighTrimMaxDeg;
  return false;
}

Bench readBench(const std::filesystem::path& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  if (!root.IsMap() || !root["format"] || root["format"].Scalar() != "pds-foreign-bench/1")
    fail(path, "format", "expected 'pds-foreign-bench/1'");
  Bench b;
  if (root["duration_s"]) b.duration_s = number(root["duration_s"], path, "duration_s");
  if (root["rate_hz"]) b.rate_hz = number(root["rate_hz"], path, "rate_hz");
  const YAML::Node st = root["stagings"];
  if (!st || !st.IsMap()) fail(path, "stagings", "expected a mapping of named stage lists");
  for (const auto& kv : st) {
    const std::string name = kv.first.Scalar();
    std::vector<Stage> stages;
    std::size_t i = 0;
    for (const auto& s : kv.second) {
      const std::string key = "stagings." + name + "[" + std::to_string(i++) + "]";
      stages.push_back({number(s["start_s"], path, key + ".start_s"), number(s["area_m2"], path, key + ".area_m2"),
                        number(s["inflate_s"], path, key + ".inflate_s")});
    }
    if (stages.empty()) fail(path, "stagings." + name, "expected at least one stage");
    b.stagings[name] = stages;
  }
  const YAML::Node cases = root["cases"];
  if (!cases || !cases.IsSequence()) fail(path, "cases", "expected a list");
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const YAML::Node cn = cases[ci];
    const std::string ck = "cases[" + std::to_string(ci) + "]";
    BenchCase c;
    c.id = text(cn["id"], path, ck + ".id");
    if (!cn["expect"] || !cn["expect"].IsSequence()) fail(path, ck + ".expect", "expected a list of candidate ids or [none]");
    for (const auto& e : cn["expect"]) c.expect.push_back(e.Scalar());
    Effects probe;
    if (cn["effects"]) {
      for (const auto& kv : cn["effects"]) {
        const std::string name = kv.first.Scalar();
        if (!effectField(probe, name)) fail(path, ck + ".effects." + name, "unknown foreign effect parameter");
        c.effects[name] = number(kv.second, path, ck + ".effects." + name);
      }
    }
    if (cn["cm_shift_stage"]) c.effects["cm_shift_stage"] = number(cn["cm_shift_stage"], path, ck + ".cm_shift_stage");
    if (cn["comparable"])
      for (const auto& kv : cn["comparable"])
        c.comparable[kv.first.Scalar()] = number(kv.second, path, ck + ".comparable." + kv.first.Scalar());
    const YAML::Node dn = cn["drops"];
    if (!dn || !dn.IsSequence() || dn.size() != 2) fail(path, ck + ".drops", "expected a low and a high drop");
    for (std::size_t di = 0; di < dn.size(); ++di) {
      const std::string dk = ck + ".drops[" + std::to_string(di) + "]";
      BenchDrop d;
      d.trim = text(dn[di]["trim"], path, dk + ".trim");
      if (d.trim != "low" && d.trim != "high") fail(path, dk + ".trim", "expected low or high");
      d.initial_pitch_deg = number(dn[di]["initial_pitch_deg"], path, dk + ".initial_pitch_deg");
      d.staging = text(dn[di]["staging"], path, dk + ".staging");
      if (!b.stagings.count(d.staging)) fail(path, dk + ".staging", "no staging named '" + d.staging + "'");
      d.seed = static_cast<std::uint64_t>(number(dn[di]["seed"], path, dk + ".seed"));
      c.drops.push_back(d);
    }
    b.cases.push_back(c);
  }
  return b;
}

Params dropParams(const Bench& bench, const BenchCase& c, const BenchDrop& d) {
  Params p;
  p.stages = bench.stagings.at(d.staging);
  for (const auto& [name, v] : c.effects) {
    if (name == "cm_shift_stage") {
      p.effects.cm_shift_stage = static_cast<int>(v);
      continue;
    }
    *effectField(p.effects, name) = v;
  }
  return p;
}

Initial dropInitial(const BenchDrop& d) {
  Initial i;
  i.vehicle_pitch_deg = d.initial_pitch_deg;
  return i;
}

Sensors dropSensors(const BenchDrop& d) {
  Sensors s;
  s.seed = d.seed;
  return s;
}

std::vector<GeneratedDrop> generateCase(const Bench& bench, const BenchCase& c, const std::filesystem::path& dir) {
  std::vector<GeneratedDrop> out;
  for (const BenchDrop& d : c.drops) {
    const Params p = dropParams(bench, c, d);
    const Initial init = dropInitial(d);
    const Sensors sn = dropSensors(d);
    const Run run = simulate(p, init, bench.duration_s, bench.rate_hz, sn.skew_s);
    std::ostringstream truth;
    truth << "case: " << c.id << "\ntrim: " << d.trim << "\nexpect: [";
    for (std::size_t i = 0; i < c.expect.size(); ++i) truth << (i ? ", " : "") << c.expect[i];
    truth << "]\neffects: " << flowMap(c.effects) << "\ncomparable: " << flowMap(c.comparable) << "\n";
    const std::string name = c.id + "_" + d.trim;
    writeForeignRecord(dir, name, "foreign truth model, bench case " + c.id + " (" + d.trim + " trim)", p, init, run,
                       sn, Nominal{}, truth.str());
    out.push_back({name, run.settled_alpha_deg, run.settled_vehicle_alpha_deg});
  }
  return out;
}

}  // namespace pds_foreign
