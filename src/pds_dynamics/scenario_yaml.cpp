#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>

#include "pds_common/angles.hpp"
#include "pds_common/input_file.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_common/yaml_fields.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

namespace {
namespace fs = std::filesystem;
constexpr const char* kFormat = "pds-scenario/1";
constexpr int kMaxBaseDepth = 8;

// Maps merge key by key; anything else in `over` replaces what `base` had.
YAML::Node deepMerge(const YamlFields& f, const YAML::Node& base, const YAML::Node& over, const std::string& path) {
  if (!base || !base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = f.key(kv.first, path);
    if (key == "effects" && out[key] && out[key].IsSequence() && kv.second.IsSequence()) {
      // Effects accumulate (an overlay adds an effect); parseEffects merges repeats by id.
      YAML::Node both = YAML::Clone(out[key]);
      for (const auto& e : kv.second) both.push_back(YAML::Clone(e));
      out[key] = both;
      continue;
    }
    out[key] = deepMerge(f, out[key], kv.second, YamlFields::join(path, key));
  }
  return out;
}

// Loads a file and its chain of `base:` files into one tree; relative file names inside a file
// (aero.table) are made absolute against the file that names them.
YAML::Node loadMerged(const fs::path& path, int depth) {
  const YamlFields f(path.string());
  if (depth > kMaxBaseDepth) f.fail("base", "scenario bases nest deeper than 8 levels (a cycle?)");
  YAML::Node node = f.loadFile(path.string());
  if (!node.IsMap()) f.fail("", "expected a mapping of scenario keys");
  if (node["aero"] && node["aero"].IsMap() && node["aero"]["table"] && node["aero"]["table"].IsScalar()) {
    const fs::path t = node["aero"]["table"].Scalar();
    node["aero"]["table"] = (t.is_absolute() ? t : path.parent_path() / t).lexically_normal().string();
  }
  if (!node["base"]) return node;
  const fs::path base_rel = f.text(node, "base", "");
  const fs::path base_path = base_rel.is_absolute() ? base_rel : path.parent_path() / base_rel;
  if (const std::string why = whyNotAnInputFile(base_path); !why.empty())
    f.fail("base", "base scenario '" + base_path.string() + "' " + why);
  YAML::Node base = loadMerged(base_path, depth + 1);
  node.remove("base");
  return deepMerge(f, base, node, "");
}

void readOptional(const YamlFields& f, const YAML::Node& n, const std::string& key, const std::string& path, double& dst) {
  if (const auto v = f.optionalNumber(n, key, path)) dst = *v;
}
void readPositive(const YamlFields& f, const YAML::Node& n, const std::string& key, const std::string& path, double& dst) {
  if (n[key]) dst = f.positive(n, key, path);
}
// A physical input within its range (physical_bounds.hpp); `positive`: and > 0 (for ranges from 0).
void readBounded(const YamlFields& f, const YAML::Node& n, const std::string& key, const std::string& path,
                 const PhysicalRange& range, double& dst, bool positive = false) {
  if (!n[key]) return;
  dst = positive ? f.positive(n, key, path) : f.number(n, key, path);
  if (const std::string why = rangeProblem(range, dst); !why.empty()) f.fail(YamlFields::join(path, key), why);
}
void readBoundedDeg(const YamlFields& f, const YAML::Node& n, const std::string& key, const std::string& path,
                    const PhysicalRange& range, double& dst_rad) {
  if (const auto v = f.optionalInRange(n, key, path, range)) dst_rad = *v * kDegToRad;
}
void checkEach(const YamlFields& f, const std::string& path, const std::vector<double>& v, const PhysicalRange& range) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (const std::string why = rangeProblem(range, v[i]); !why.empty())
      f.fail(path + "[" + std::to_string(i) + "]", why);
}

Eigen::Vector3d vec3(const YamlFields& f, const YAML::Node& n, const std::string& key, const std::string& path) {
  const std::vector<double> v = f.numbers(n, key, path);
  if (v.size() != 3) f.fail(YamlFields::join(path, key), "expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

// vehicle.aero: alpha_deg (strictly increasing, at least two) and a column of the same length for
// each of drag_area_m2 (required), lift_area_m2 and pitch_moment_m3 (zero when left out).
VehicleAero parseVehicleAero(const YamlFields& f, const YAML::Node& n) {
  const std::string path = "vehicle.aero";
  f.onlyKeys(n, {"alpha_deg", "drag_area_m2", "lift_area_m2", "pitch_moment_m3"}, path);
  const std::vector<double> alpha_deg = f.numbers(n, "alpha_deg", path);
  if (alpha_deg.size() < 2) f.fail(path + ".alpha_deg", "expected at least two breakpoints");
  std::vector<double> alpha_rad;
  for (std::size_t i = 0; i < alpha_deg.size(); ++i) {
    if (i > 0 && !(alpha_deg[i] > alpha_deg[i - 1]))
      f.fail(path + ".alpha_deg[" + std::to_string(i) + "]", "breakpoints must strictly increase");
    alpha_rad.push_back(alpha_deg[i] * kDegToRad);
  }
  if (!n["drag_area_m2"]) f.fail(path, "expected drag_area_m2 (the vehicle's C_D S at each alpha_deg)");
  auto column = [&](const char* key) {
    std::vector<double> v = n[key] ? f.numbers(n, key, path) : std::vector<double>(alpha_deg.size(), 0.0);
    if (v.size() != alpha_deg.size())
      f.fail(YamlFields::join(path, key), "expected " + std::to_string(alpha_deg.size()) + " values (one per alpha_deg), got " +
                                              std::to_string(v.size()));
    return aero::PiecewiseLinearTable(key, alpha_rad, std::move(v));
  };
  VehicleAero a{column("drag_area_m2"), column("lift_area_m2"), column("pitch_moment_m3")};
  checkEach(f, path + ".drag_area_m2", a.drag_area_m2.values(), bounds::kDragArea_m2);
  return a;
}

void parseVehicle(const YamlFields& f, const YAML::Node& n, VehicleParams& v) {
  f.onlyKeys(n, {"mass_kg", "inertia_kgm2", "drag_area_m2", "confluence_to_cg_m", "hanging_angle_deg", "aero",
                 "yaw_moment_m3_per_rad", "yaw_damping_m4"}, "vehicle");
  readBounded(f, n, "mass_kg", "vehicle", bounds::kVehicleMass_kg, v.mass_kg, true);
  if (n["inertia_kgm2"]) {
    v.inertia_kgm2 = vec3(f, n, "inertia_kgm2", "vehicle");
    if ((v.inertia_kgm2.array() <= 0.0).any()) f.fail("vehicle.inertia_kgm2", "expected three positive moments of inertia");
    checkEach(f, "vehicle.inertia_kgm2", {v.inertia_kgm2.x(), v.inertia_kgm2.y(), v.inertia_kgm2.z()}, bounds::kInertia_kgm2);
  }
  readBounded(f, n, "drag_area_m2", "vehicle", bounds::kDragArea_m2, v.drag_area_m2);
  readBounded(f, n, "confluence_to_cg_m", "vehicle", bounds::kLength_m, v.confluence_to_cg_m);
  readBoundedDeg(f, n, "hanging_angle_deg", "vehicle", bounds::kMountingAngle_deg, v.hanging_angle_rad);
  if (n["aero"]) v.aero = parseVehicleAero(f, f.requireMap(n, "aero", "vehicle"));
  if (n["yaw_moment_m3_per_rad"]) v.yaw_moment_m3_per_rad = f.nonNegative(n, "yaw_moment_m3_per_rad", "vehicle");
  if (n["yaw_damping_m4"]) v.yaw_damping_m4 = f.nonNegative(n, "yaw_damping_m4", "vehicle");
}

void parseParafoil(const YamlFields& f, const YAML::Node& n, ParafoilParams& p) {
  f.onlyKeys(n, {"mass_kg", "final_area_m2", "span_m", "chord_m", "line_length_m", "rigging_angle_deg",
                 "enclosed_volume_per_area_m", "enclosed_air_momentum", "apparent_mass_tensor", "thickness_ratio",
                 "arc_ratio", "table_includes_munk_moment"}, "parafoil");
  readBounded(f, n, "mass_kg", "parafoil", bounds::kParafoilMass_kg, p.structural_mass_kg, true);
  readBounded(f, n, "final_area_m2", "parafoil", bounds::kArea_m2, p.final_area_m2, true);
  readBounded(f, n, "span_m", "parafoil", bounds::kLength_m, p.span_m);
  readBounded(f, n, "chord_m", "parafoil", bounds::kLength_m, p.chord_m);
  readBounded(f, n, "line_length_m", "parafoil", bounds::kLength_m, p.line_length_m);
  readBoundedDeg(f, n, "rigging_angle_deg", "parafoil", bounds::kMountingAngle_deg, p.rigging_angle_rad);
  if (n["enclosed_volume_per_area_m"]) p.enclosed_volume_per_area_m = f.nonNegative(n, "enclosed_volume_per_area_m", "parafoil");
  if (n["enclosed_air_momentum"]) p.enclosed_air_momentum = f.flag(n, "enclosed_air_momentum", "parafoil");
  if (n["apparent_mass_tensor"]) p.apparent_mass_tensor = f.flag(n, "apparent_mass_tensor", "parafoil");
  readBounded(f, n, "thickness_ratio", "parafoil", bounds::kThicknessRatio, p.thickness_ratio);
  readBounded(f, n, "arc_ratio", "parafoil", bounds::kArcRatio, p.arc_ratio);
  if (n["table_includes_munk_moment"])
    p.table_includes_munk_moment = f.flag(n, "table_includes_munk_moment", "parafoil");
}

void parseDerivatives(const YamlFields& f, const YAML::Node& n, CanopyDerivatives& d) {
  const std::string p = "canopy_derivatives";
  f.onlyKeys(n, {"CY_beta", "Cl_beta", "Cl_p", "Cn_beta", "Cn_r", "Cm_q"}, p);
  readOptional(f, n, "CY_beta", p, d.CY_beta);
  readOptional(f, n, "Cl_beta", p, d.Cl_beta);
  readOptional(f, n, "Cl_p", p, d.Cl_p);
  readOptional(f, n, "Cn_beta", p, d.Cn_beta);
  readOptional(f, n, "Cn_r", p, d.Cn_r);
  readOptional(f, n, "Cm_q", p, d.Cm_q);
}

void parseJoint(const YamlFields& f, const YAML::Node& n, JointParams& j) {
  f.onlyKeys(n, {"pitch_stiffness_nm_per_rad", "pitch_damping_nms_per_rad", "yaw_stiffness_nm_per_rad",
                 "yaw_damping_nms_per_rad", "yaw_torsion_m", "vehicle_roll", "roll_stiffness_nm_per_rad",
                 "roll_damping_nms_per_rad"}, "joint");
  if (n["pitch_stiffness_nm_per_rad"]) j.pitch_stiffness_nm_per_rad = f.nonNegative(n, "pitch_stiffness_nm_per_rad", "joint");
  if (n["pitch_damping_nms_per_rad"]) j.pitch_damping_nms_per_rad = f.nonNegative(n, "pitch_damping_nms_per_rad", "joint");
  if (n["yaw_stiffness_nm_per_rad"]) j.yaw_stiffness_nm_per_rad = f.nonNegative(n, "yaw_stiffness_nm_per_rad", "joint");
  if (n["yaw_damping_nms_per_rad"]) j.yaw_damping_nms_per_rad = f.nonNegative(n, "yaw_damping_nms_per_rad", "joint");
  if (n["yaw_torsion_m"]) j.yaw_torsion_m = f.nonNegative(n, "yaw_torsion_m", "joint");
  if (n["vehicle_roll"]) j.vehicle_roll = f.flag(n, "vehicle_roll", "joint");
  if (n["roll_stiffness_nm_per_rad"]) j.roll_stiffness_nm_per_rad = f.nonNegative(n, "roll_stiffness_nm_per_rad", "joint");
  if (n["roll_damping_nms_per_rad"]) j.roll_damping_nms_per_rad = f.nonNegative(n, "roll_damping_nms_per_rad", "joint");
}

void parseLines(const YamlFields& f, const YAML::Node& n, LineParams& l) {
  f.onlyKeys(n, {"stiffness_n_per_m", "damping_ns_per_m"}, "lines");
  if (n["stiffness_n_per_m"]) l.stiffness_n_per_m = f.nonNegative(n, "stiffness_n_per_m", "lines");
  if (n["damping_ns_per_m"]) l.damping_ns_per_m = f.nonNegative(n, "damping_ns_per_m", "lines");
}

void checkProfile(const YamlFields& f, const std::string& path, const std::vector<double>& x,
                  const std::vector<std::vector<double>*>& ys, const std::vector<std::string>& names) {
  if (x.empty()) f.fail(path + ".alt_m", "expected at least one altitude");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1])) f.fail(path + ".alt_m[" + std::to_string(i) + "]", "altitudes must strictly increase");
  for (std::size_t k = 0; k < ys.size(); ++k)
    if (ys[k]->size() != x.size())
      f.fail(path + "." + names[k], "expected " + std::to_string(x.size()) + " values (one per alt_m), got " +
                                        std::to_string(ys[k]->size()));
}

void parseWind(const YamlFields& f, const YAML::Node& n, WindProfile& w) {
  f.onlyKeys(n, {"steady_n_mps", "steady_e_mps", "profile"}, "wind");
  readBounded(f, n, "steady_n_mps", "wind", bounds::kSpeed_mps, w.steady_n_mps);
  readBounded(f, n, "steady_e_mps", "wind", bounds::kSpeed_mps, w.steady_e_mps);
  if (n["profile"]) {
    const YAML::Node p = f.requireMap(n, "profile", "wind");
    f.onlyKeys(p, {"alt_m", "n_mps", "e_mps"}, "wind.profile");
    w.alt_m = f.numbers(p, "alt_m", "wind.profile");
    w.n_mps = f.numbers(p, "n_mps", "wind.profile");
    w.e_mps = f.numbers(p, "e_mps", "wind.profile");
    checkProfile(f, "wind.profile", w.alt_m, {&w.n_mps, &w.e_mps}, {"n_mps", "e_mps"});
    checkEach(f, "wind.profile.alt_m", w.alt_m, bounds::kAltitude_m);
    checkEach(f, "wind.profile.n_mps", w.n_mps, bounds::kSpeed_mps);
    checkEach(f, "wind.profile.e_mps", w.e_mps, bounds::kSpeed_mps);
  }
}

void parseAtmosphere(const YamlFields& f, const YAML::Node& n, AtmosphereSpec& a) {
  f.onlyKeys(n, {"model", "table"}, "atmosphere");
  const std::string model = f.text(n, "model", "atmosphere");
  if (model == "us1976") {
    a.model = AtmosphereSpec::Model::kUs1976;
  } else if (model == "table") {
    a.model = AtmosphereSpec::Model::kTable;
    const YAML::Node t = f.requireMap(n, "table", "atmosphere");
    a.alt_m = f.numbers(t, "alt_m", "atmosphere.table");
    a.rho_kgpm3 = f.numbers(t, "rho_kgpm3", "atmosphere.table");
    checkProfile(f, "atmosphere.table", a.alt_m, {&a.rho_kgpm3}, {"rho_kgpm3"});
    checkEach(f, "atmosphere.table.alt_m", a.alt_m, bounds::kAltitude_m);
    checkEach(f, "atmosphere.table.rho_kgpm3", a.rho_kgpm3, bounds::kDensity_kgpm3);
    for (std::size_t i = 0; i < a.rho_kgpm3.size(); ++i)
      if (!(a.rho_kgpm3[i] > 0.0)) f.fail("atmosphere.table.rho_kgpm3[" + std::to_string(i) + "]", "expected a positive density");
  } else {
    f.fail("atmosphere.model", "expected 'us1976' or 'table', got " + quoteInput(model));
  }
}

void parseStaging(const YamlFields& f, const YAML::Node& n, staging::StageSchedule& s) {
  f.onlyKeys(n, {"initial_area_m2", "stages", "combine", "combine_inflation"}, "staging");
  if (n["initial_area_m2"]) s.initial_area_m2 = f.nonNegative(n, "initial_area_m2", "staging");
  if (n["combine_inflation"]) {
    const std::string rule = f.text(n, "combine_inflation", "staging");
    if (rule == "fill_distance")
      s.combined_inflation = staging::CombinedInflation::kFillDistance;
    else if (rule == "sum_of_times")
      s.combined_inflation = staging::CombinedInflation::kSumOfTimes;
    else
      f.fail("staging.combine_inflation", "expected 'fill_distance' or 'sum_of_times', got " + quoteInput(rule));
  }
  if (n["stages"]) {
    const YAML::Node st = n["stages"];
    if (!st.IsSequence() || st.size() == 0) f.fail("staging.stages", "expected a non-empty list of stages");
    s.stages.clear();
    s.triggers.clear();
    bool any_condition = false;
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::string p = "staging.stages[" + std::to_string(i) + "]";
      f.onlyKeys(st[i], {"start_s", "area_m2", "inflate_s", "trigger"}, p);
      staging::Stage stage{f.inRange(st[i], "start_s", p, bounds::kTime_s), f.positive(st[i], "area_m2", p),
                           f.inRange(st[i], "inflate_s", p, bounds::kInflation_s)};
      if (const std::string why = rangeProblem(bounds::kArea_m2, stage.area_m2); !why.empty()) f.fail(p + ".area_m2", why);
      staging::Trigger trig;
      if (st[i]["trigger"]) {
        const YAML::Node t = f.requireMap(st[i], "trigger", p);
        f.onlyKeys(t, {"dynamic_pressure_below_pa"}, p + ".trigger");
        trig.kind = staging::TriggerKind::kDynamicPressureBelow;
        trig.q_threshold_pa = f.positive(t, "dynamic_pressure_below_pa", p + ".trigger");
        any_condition = true;
      }
      s.stages.push_back(stage);
      s.triggers.push_back(trig);
    }
    if (!any_condition) s.triggers.clear();
  }
  staging::validateSchedule(s, f.file(), "staging.");
  if (n["combine"]) {
    const std::vector<double> firsts = f.numbers(n, "combine", "staging");
    // Applied from the last so the 1-based stage numbers of the file keep their meaning.
    for (auto it = firsts.rbegin(); it != firsts.rend(); ++it) {
      const double k = *it;
      if (k != std::floor(k) || k < 1 || k >= static_cast<double>(s.stages.size()))
        f.fail("staging.combine", "expected stage numbers from 1 to " + std::to_string(s.stages.size() - 1) +
                                      " (a stage combined with the one after it), got " + std::to_string(k));
      s = staging::combineStages(s, static_cast<std::size_t>(k) - 1);
    }
  }
}

void parseInitial(const YamlFields& f, const YAML::Node& n, InitialConditions& ic) {
  const std::string p = "initial";
  f.onlyKeys(n, {"alt_m", "vel_ned_mps", "roll_deg", "pitch_deg", "yaw_deg", "body_rates_dps", "rel_yaw_deg",
                 "rel_yaw_rate_dps", "rel_pitch_deg", "rel_roll_deg", "line_stretch_rate_mps"}, p);
  readBounded(f, n, "alt_m", p, bounds::kAltitude_m, ic.alt_m, true);
  if (n["vel_ned_mps"]) {
    ic.vel_ned_mps = vec3(f, n, "vel_ned_mps", p);
    checkEach(f, "initial.vel_ned_mps", {ic.vel_ned_mps.x(), ic.vel_ned_mps.y(), ic.vel_ned_mps.z()}, bounds::kSpeed_mps);
  }
  readBoundedDeg(f, n, "roll_deg", p, bounds::kEulerAngle_deg, ic.roll_rad);
  readBoundedDeg(f, n, "pitch_deg", p, bounds::kEulerAngle_deg, ic.pitch_rad);
  readBoundedDeg(f, n, "yaw_deg", p, bounds::kEulerAngle_deg, ic.yaw_rad);
  if (n["body_rates_dps"]) {
    const Eigen::Vector3d rates_dps = vec3(f, n, "body_rates_dps", p);
    checkEach(f, "initial.body_rates_dps", {rates_dps.x(), rates_dps.y(), rates_dps.z()}, bounds::kBodyRate_dps);
    ic.body_rates_radps = rates_dps * kDegToRad;
  }
  readBoundedDeg(f, n, "rel_yaw_deg", p, bounds::kEulerAngle_deg, ic.rel_yaw_rad);
  readBoundedDeg(f, n, "rel_yaw_rate_dps", p, bounds::kBodyRate_dps, ic.rel_yaw_rate_radps);
  readBoundedDeg(f, n, "rel_pitch_deg", p, bounds::kEulerAngle_deg, ic.rel_pitch_rad);
  readBoundedDeg(f, n, "rel_roll_deg", p, bounds::kEulerAngle_deg, ic.rel_roll_rad);
  readBounded(f, n, "line_stretch_rate_mps", p, bounds::kSpeed_mps, ic.line_stretch_rate_mps);
}

void parseIntegrator(const YamlFields& f, const YAML::Node& n, IntegratorSettings& s) {
  const std::string p = "integrator";
  f.onlyKeys(n, {"method", "rel_tol", "abs_tol", "max_step_s", "max_steps_per_output"}, p);
  if (n["method"]) {
    const std::string m = f.text(n, "method", p);
    if (m == "adams")
      s.method = IntegratorSettings::Method::kAdams;
    else if (m == "bdf")
      s.method = IntegratorSettings::Method::kBdf;
    else
      f.fail("integrator.method", "expected 'adams' or 'bdf', got " + quoteInput(m));
  }
  readPositive(f, n, "rel_tol", p, s.rel_tol);
  readPositive(f, n, "abs_tol", p, s.abs_tol);
  if (n["max_step_s"]) s.max_step_s = f.nonNegative(n, "max_step_s", p);
  if (n["max_steps_per_output"]) s.max_steps_per_output = static_cast<long>(f.positive(n, "max_steps_per_output", p));
}

// Whether `later` names the same effect instance as `earlier`: the same id and the same choice in
// every discrete parameter (stage_lift_loss in stage 3 is not the one in stage 1).
bool sameInstance(const EffectSpec& earlier, const EffectSpec& later) {
  if (earlier.id != later.id) return false;
  const EffectRegistry& reg = EffectRegistry::instance();
  if (!reg.has(later.id)) return true;  // createEffects names the unknown id
  const std::unique_ptr<Effect> kind = reg.create(later.id);  // owns the parameter list below
  for (const EffectParameter& p : kind->parameters())
    if (p.discrete && earlier.given(p.name).value_or(p.value) != later.given(p.name).value_or(p.value)) return false;
  return true;
}

// Adds the listed effects to `effects`. An entry naming an instance already present (sameInstance)
// gives it the entry's parameter values, unless the entry says `add: true`: then it is a further
// instance acting beside it (the overlays pds_diagnose and pds_fit write say so, because their
// models add what they found to the scenario's own effects).
void parseEffects(const YamlFields& f, const YAML::Node& n, std::vector<EffectSpec>& effects) {
  if (!n.IsSequence()) f.fail("effects", "expected a list of {id: NAME, params: {...}, add: BOOL}");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = "effects[" + std::to_string(i) + "]";
    f.onlyKeys(n[i], {"id", "params", "add"}, p);
    EffectSpec e;
    e.id = f.text(n[i], "id", p);
    if (n[i]["params"]) {
      const YAML::Node params = f.requireMap(n[i], "params", p);
      for (const auto& kv : params) {
        const std::string name = f.key(kv.first, p + ".params");
        e.params.emplace_back(name, f.number(kv.second, p + ".params." + name));
      }
    }
    const bool add = n[i]["add"] && f.flag(n[i], "add", p);
    auto same = add ? effects.end()
                    : std::find_if(effects.begin(), effects.end(), [&](const EffectSpec& x) { return sameInstance(x, e); });
    if (same == effects.end()) {
      effects.push_back(std::move(e));
      continue;
    }
    for (const auto& [name, value] : e.params) same->set(name, value);
  }
}

void parseInto(const YamlFields& f, const YAML::Node& root, Scenario& s) {
  f.onlyKeys(root, {"format", "name", "description", "release_time_s", "duration_s", "output_rate_hz", "gravity_mps2",
                    "vehicle", "parafoil", "canopy_derivatives", "joint", "lines", "wind", "atmosphere", "aero", "staging",
                    "initial", "integrator", "effects", "trim_split_alpha_deg"}, "");
  if (root["format"]) {
    const std::string format = f.text(root, "format", "");
    if (format != kFormat) f.fail("format", std::string("expected '") + kFormat + "', got " + quoteInput(format));
  }
  if (root["name"]) s.name = f.text(root, "name", "");
  readBounded(f, root, "release_time_s", "", bounds::kTime_s, s.release_time_s);
  readBounded(f, root, "duration_s", "", bounds::kDuration_s, s.duration_s);
  readBounded(f, root, "output_rate_hz", "", bounds::kOutputRate_hz, s.output_rate_hz);
  readBounded(f, root, "gravity_mps2", "", bounds::kGravity_mps2, s.gravity_mps2);
  readBoundedDeg(f, root, "trim_split_alpha_deg", "", bounds::kMountingAngle_deg, s.trim_split_alpha_rad);
  if (root["duration_s"] || root["output_rate_hz"])
    if (const std::string why = sampleCountProblem(s.duration_s, s.output_rate_hz); !why.empty())
      f.fail(root["duration_s"] ? "duration_s" : "output_rate_hz", why);
  if (root["vehicle"]) parseVehicle(f, f.requireMap(root, "vehicle", ""), s.vehicle);
  if (root["parafoil"]) parseParafoil(f, f.requireMap(root, "parafoil", ""), s.parafoil);
  if (root["canopy_derivatives"]) parseDerivatives(f, f.requireMap(root, "canopy_derivatives", ""), s.derivatives);
  if (root["joint"]) parseJoint(f, f.requireMap(root, "joint", ""), s.joint);
  if (root["lines"]) parseLines(f, f.requireMap(root, "lines", ""), s.lines);
  if (root["wind"]) parseWind(f, f.requireMap(root, "wind", ""), s.wind);
  if (root["atmosphere"]) parseAtmosphere(f, f.requireMap(root, "atmosphere", ""), s.atmosphere);
  if (root["aero"]) {
    const YAML::Node a = f.requireMap(root, "aero", "");
    f.onlyKeys(a, {"table"}, "aero");
    const fs::path table = f.text(a, "table", "aero");
    if (const std::string why = whyNotAnInputFile(table); !why.empty())
      f.fail("aero.table", "aero table file '" + table.string() + "' " + why);
    s.aero = aero::loadAeroTable(table);
  }
  if (root["staging"]) parseStaging(f, f.requireMap(root, "staging", ""), s.schedule);
  if (root["initial"]) parseInitial(f, f.requireMap(root, "initial", ""), s.initial);
  if (root["integrator"]) parseIntegrator(f, f.requireMap(root, "integrator", ""), s.integrator);
  if (root["effects"]) parseEffects(f, root["effects"], s.effects);
}
}  // namespace

void validateScenario(const Scenario& s) {
  const YamlFields f(s.source);
  if (s.aero.table(aero::Coefficient::kCL).values().empty()) f.fail("aero.table", "no aero table was given");
  if (s.schedule.stages.empty()) f.fail("staging.stages", "no stage schedule was given");
  staging::validateSchedule(s.schedule, s.source, "staging.");
  createEffects(s.effects, s.source);  // unknown effects or parameters are refused at load
  if (s.schedule.stages.back().area_m2 > s.parafoil.final_area_m2 * (1.0 + 1e-9))
    f.fail("staging.stages", "the last stage's area exceeds parafoil.final_area_m2");
  if (const std::string why = sampleCountProblem(s.duration_s, s.output_rate_hz); !why.empty()) f.fail("duration_s", why);
  if (s.schedule.stages.front().start_s < s.release_time_s)
    f.fail("staging.stages[0].start_s", "stage 1 starts before release_time_s");
  if (!s.lines.elastic() && s.lines.damping_ns_per_m > 0.0)
    f.fail("lines.damping_ns_per_m", "damps the lines' stretch, which needs lines.stiffness_n_per_m > 0 (rigid lines do not stretch)");
  if (!s.lines.elastic() && s.initial.line_stretch_rate_mps != 0.0)
    f.fail("initial.line_stretch_rate_mps", "needs elastic lines (lines.stiffness_n_per_m > 0): rigid lines do not stretch");
  const std::string locked = "needs joint.vehicle_roll: true (without it the vehicle's roll is locked to the lines)";
  if (!s.joint.vehicle_roll && s.joint.roll_stiffness_nm_per_rad > 0.0) f.fail("joint.roll_stiffness_nm_per_rad", locked);
  if (!s.joint.vehicle_roll && s.joint.roll_damping_nms_per_rad > 0.0) f.fail("joint.roll_damping_nms_per_rad", locked);
  if (!s.joint.vehicle_roll && s.initial.rel_roll_rad != 0.0) f.fail("initial.rel_roll_deg", locked);
}

Scenario loadScenario(const fs::path& path) {
  if (const std::string why = whyNotAnInputFile(path); !why.empty())
    throw InputError(path.string(), "", "scenario file " + why);
  const YAML::Node merged = loadMerged(path, 0);
  Scenario s;
  s.source = path.string();
  parseInto(YamlFields(path.string()), merged, s);
  validateScenario(s);
  return s;
}

void applyScenarioOverlay(Scenario& base, const fs::path& overlay_path) {
  if (const std::string why = whyNotAnInputFile(overlay_path); !why.empty())
    throw InputError(overlay_path.string(), "", "overlay file " + why);
  const YAML::Node over = loadMerged(overlay_path, 0);
  const YamlFields f(overlay_path.string());
  if (over.IsMap() && over["effects"]) {
    // Checked alone first, so an unknown effect or parameter is named by its index in the overlay.
    std::vector<EffectSpec> own;
    parseEffects(f, over["effects"], own);
    createEffects(own, overlay_path.string());
  }
  Scenario merged = base;
  parseInto(f, over, merged);
  merged.source = overlay_path.string();  // what fails now, the overlay made fail
  validateScenario(merged);
  merged.source = base.source;
  base = std::move(merged);
}

void writeEffectEntry(std::ostream& o, const EffectSpec& e, bool add) {
  o << "  - id: " << e.id << "\n    params: {";
  for (std::size_t k = 0; k < e.params.size(); ++k) o << (k ? ", " : "") << e.params[k].first << ": " << e.params[k].second;
  o << "}\n";
  if (add) o << "    add: true\n";
}

}  // namespace pds::dynamics
