// readDropRecordMeta: NAME.yaml of format pds-drop-record/1, checked key by key so that every
// refusal names the file, the key path (e.g. stages[2].area_m2), what was expected and what was found.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include "pds_common/input_error.hpp"
#include "pds_common/number_range.hpp"
#include "pds_common/physical_bounds.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/drop_record_columns.hpp"
#include "pds_replay/number_text.hpp"

namespace pds::replay {
namespace {

constexpr std::size_t kInertiaComponents = 3;
constexpr std::size_t kMinAtmosphereTableRows = 2;  // linear interpolation needs two points
constexpr const char* kModelUs1976 = "us1976";
constexpr const char* kModelTable = "table";

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing (the key is absent)";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Scalar:
      return quoteInput(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + " item(s)";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an undefined value";
  }
}

std::string lineOf(const YAML::Node& node) {
  // An empty document has no position (its mark is null).
  return node.IsDefined() && !node.Mark().is_null() ? " (line " + std::to_string(node.Mark().line + 1) + ")"
                                                    : std::string();
}

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexed(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

class MetaReader {
 public:
  explicit MetaReader(std::string file) : file_(std::move(file)) {}

  DropRecordMeta read(const YAML::Node& root) const {
    if (!root.IsMap())
      fail("", root,
           std::string("expected a mapping starting with 'format: ") + std::string(detail::kFormatTag) + "', found " +
               describe(root));
    checkKeysUnique(root, "");
    readFormat(root);
    // The spec lists every key; an unknown one is a typo (gravty_mps2) that would fall back to a default.
    onlyKeys(root, {"format", "name", "description", "release_time_s", "gravity_mps2", "vehicle", "parafoil", "stages",
                    "atmosphere"}, "");
    DropRecordMeta meta;
    meta.name = optionalText(root, "", "name");
    meta.description = optionalText(root, "", "description");
    meta.release_time_s = bounded(require(root, "", "release_time_s"), "release_time_s", bounds::kTime_s);
    if (const auto g = optional(root, "gravity_mps2")) meta.gravity_mps2 = bounded(g, "gravity_mps2", bounds::kGravity_mps2);
    readVehicle(require(root, "", "vehicle"), meta);
    readParafoil(require(root, "", "parafoil"), meta);
    readStages(require(root, "", "stages"), meta);
    if (const auto atmosphere = optional(root, "atmosphere")) readAtmosphere(atmosphere, meta);
    return meta;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const YAML::Node& at, const std::string& what) const {
    throw InputError(file_, key.empty() ? std::string() : "key " + key, what + lineOf(at));
  }

  // Undefined (false in a condition) when the key is absent.
  static YAML::Node optional(const YAML::Node& map, const char* key) { return map[key]; }

  YAML::Node require(const YAML::Node& map, const std::string& parent, const char* key) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined())
      fail(join(parent, key), map, "required key is missing" + std::string(parent.empty() ? "" : " in " + parent));
    return node;
  }

  void requireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) fail(path, node, "expected a mapping, found " + describe(node));
    checkKeysUnique(node, path);
  }

  // yaml-cpp keeps duplicate keys and answers lookups with the first; refuse them instead.
  void checkKeysUnique(const YAML::Node& map, const std::string& path) const {
    std::set<std::string> seen;
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      if (!key.empty() && !seen.insert(key).second)
        fail(join(path, key), entry.first, "duplicate key; each key may appear once");
    }
  }

  void onlyKeys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& path) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(join(path, key), entry.first, "unknown key (expected one of: " + list + ")");
    }
  }

  double number(const YAML::Node& node, const std::string& path) const {
    const auto value = node.IsScalar() ? detail::parseFiniteNumber(node.Scalar()) : std::nullopt;
    if (!value && node.IsScalar() && isOutOfDoubleRange(node.Scalar()))
      fail(path, node, outOfDoubleRangeMessage(node.Scalar()));
    if (!value) fail(path, node, "expected a finite number, found " + describe(node));
    return *value;
  }

  // A number within its physical range (physical_bounds.hpp); with `positive` also > 0 (said first).
  double bounded(const YAML::Node& node, const std::string& path, const PhysicalRange& range, bool positive = false) const {
    const double value = positive ? this->positive(node, path) : number(node, path);
    if (const std::string why = rangeProblem(range, value); !why.empty()) fail(path, node, why);
    return value;
  }

  double positive(const YAML::Node& node, const std::string& path) const {
    const double value = number(node, path);
    if (!(value > 0.0)) fail(path, node, "expected a number > 0, found " + describe(node));
    return value;
  }

  double nonNegative(const YAML::Node& node, const std::string& path) const {
    const double value = number(node, path);
    if (!(value >= 0.0)) fail(path, node, "expected a number >= 0, found " + describe(node));
    return value;
  }

  double mountingAngle(const YAML::Node& node, const std::string& path) const {
    const double value = number(node, path);
    if (!(value > bounds::kMountingAngle_deg.lo && value < bounds::kMountingAngle_deg.hi))
      fail(path, node, "expected an angle in degrees between -90 and 90, found " + describe(node));
    return value;
  }

  std::string optionalText(const YAML::Node& map, const std::string& parent, const char* key) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) return {};
    if (!node.IsScalar()) fail(join(parent, key), node, "expected text, found " + describe(node));
    return node.Scalar();
  }

  void readFormat(const YAML::Node& root) const {
    const YAML::Node node = require(root, "", "format");
    if (!node.IsScalar() || node.Scalar() != detail::kFormatTag)
      fail("format", node, "expected '" + std::string(detail::kFormatTag) + "', found " + describe(node));
  }

  void readVehicle(const YAML::Node& vehicle, DropRecordMeta& meta) const {
    const std::string at = "vehicle";
    requireMap(vehicle, at);
    onlyKeys(vehicle, {"mass_kg", "inertia_kgm2", "drag_area_m2", "confluence_to_cg_m"}, at);
    meta.vehicle_mass_kg = bounded(require(vehicle, at, "mass_kg"), join(at, "mass_kg"), bounds::kVehicleMass_kg, true);
    const std::string inertia_key = join(at, "inertia_kgm2");
    const YAML::Node inertia = require(vehicle, at, "inertia_kgm2");
    if (!inertia.IsSequence() || inertia.size() != kInertiaComponents)
      fail(inertia_key, inertia, "expected a list of 3 numbers [Ixx, Iyy, Izz], found " + describe(inertia));
    for (std::size_t i = 0; i < kInertiaComponents; ++i)
      meta.vehicle_inertia_kgm2[i] = bounded(inertia[i], indexed(inertia_key, i), bounds::kInertia_kgm2, true);
    meta.vehicle_drag_area_m2 =
        bounded(require(vehicle, at, "drag_area_m2"), join(at, "drag_area_m2"), bounds::kDragArea_m2, true);
    meta.confluence_to_cg_m =
        bounded(require(vehicle, at, "confluence_to_cg_m"), join(at, "confluence_to_cg_m"), bounds::kLength_m, true);
  }

  void readParafoil(const YAML::Node& parafoil, DropRecordMeta& meta) const {
    const std::string at = "parafoil";
    requireMap(parafoil, at);
    onlyKeys(parafoil, {"mass_kg", "final_area_m2", "span_m", "chord_m", "line_length_m", "rigging_angle_deg",
                        "hanging_angle_deg"}, at);
    const auto positiveKey = [&](const char* key, const PhysicalRange& range) {
      return bounded(require(parafoil, at, key), join(at, key), range, true);
    };
    meta.parafoil_mass_kg = positiveKey("mass_kg", bounds::kParafoilMass_kg);
    meta.final_area_m2 = positiveKey("final_area_m2", bounds::kArea_m2);
    meta.span_m = positiveKey("span_m", bounds::kLength_m);
    meta.chord_m = positiveKey("chord_m", bounds::kLength_m);
    meta.line_length_m = positiveKey("line_length_m", bounds::kLength_m);
    meta.rigging_angle_deg = mountingAngle(require(parafoil, at, "rigging_angle_deg"), join(at, "rigging_angle_deg"));
    meta.hanging_angle_deg = mountingAngle(require(parafoil, at, "hanging_angle_deg"), join(at, "hanging_angle_deg"));
  }

  void readStages(const YAML::Node& stages, DropRecordMeta& meta) const {
    if (!stages.IsSequence() || stages.size() == 0)
      fail("stages", stages, "expected a non-empty list of {start_s, area_m2, inflate_s}, found " + describe(stages));
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const std::string at = indexed("stages", i);
      const YAML::Node stage = stages[i];
      requireMap(stage, at);
      onlyKeys(stage, {"start_s", "area_m2", "inflate_s"}, at);
      staging::Stage s;
      s.start_s = bounded(require(stage, at, "start_s"), join(at, "start_s"), bounds::kTime_s);
      s.area_m2 = bounded(require(stage, at, "area_m2"), join(at, "area_m2"), bounds::kArea_m2, true);
      s.inflate_s = nonNegative(require(stage, at, "inflate_s"), join(at, "inflate_s"));
      if (const std::string why = rangeProblem(bounds::kInflation_s, s.inflate_s); !why.empty())
        fail(join(at, "inflate_s"), stage["inflate_s"], why);
      if (!meta.stages.empty() && !(s.start_s > meta.stages.back().start_s))
        fail(join(at, "start_s"), stage["start_s"],
             "stage starts must strictly increase: expected a start after " +
                 detail::formatNumber(meta.stages.back().start_s) + " s (" + indexed("stages", i - 1) +
                 ".start_s), found " + describe(stage["start_s"]));
      meta.stages.push_back(s);
    }
  }

  void readAtmosphere(const YAML::Node& atmosphere, DropRecordMeta& meta) const {
    const std::string at = "atmosphere";
    requireMap(atmosphere, at);
    onlyKeys(atmosphere, {"model", "table"}, at);
    const YAML::Node model = require(atmosphere, at, "model");
    const YAML::Node table = optional(atmosphere, "table");
    if (model.IsScalar() && model.Scalar() == kModelUs1976) {
      if (table) fail(join(at, "table"), table, "a table is only read with 'model: table', but the model is us1976");
      meta.atmosphere_model = kModelUs1976;
      return;
    }
    if (!model.IsScalar() || model.Scalar() != kModelTable)
      fail(join(at, "model"), model, "expected 'us1976' or 'table', found " + describe(model));
    meta.atmosphere_model = kModelTable;
    const std::string table_at = join(at, "table");
    requireMap(require(atmosphere, at, "table"), table_at);
    onlyKeys(table, {"alt_m", "rho_kgpm3"}, table_at);
    meta.atmosphere_table.alt_m = numberList(table["alt_m"], join(table_at, "alt_m"), table);
    meta.atmosphere_table.rho_kgpm3 = numberList(table["rho_kgpm3"], join(table_at, "rho_kgpm3"), table);
    const auto& alt = meta.atmosphere_table.alt_m;
    const auto& rho = meta.atmosphere_table.rho_kgpm3;
    if (rho.size() != alt.size())
      fail(join(table_at, "rho_kgpm3"), table["rho_kgpm3"],
           "expected as many densities as altitudes (" + std::to_string(alt.size()) + "), found " +
               std::to_string(rho.size()));
    for (std::size_t i = 0; i < alt.size(); ++i) {
      if (i > 0 && !(alt[i] > alt[i - 1]))
        fail(indexed(join(table_at, "alt_m"), i), table["alt_m"][i],
             "altitudes must strictly increase: expected more than " + detail::formatNumber(alt[i - 1]) + ", found " +
                 describe(table["alt_m"][i]));
      if (!(rho[i] > 0.0))
        fail(indexed(join(table_at, "rho_kgpm3"), i), table["rho_kgpm3"][i],
             "expected a density > 0, found " + describe(table["rho_kgpm3"][i]));
      if (const std::string why = rangeProblem(bounds::kAltitude_m, alt[i]); !why.empty())
        fail(indexed(join(table_at, "alt_m"), i), table["alt_m"][i], why);
      if (const std::string why = rangeProblem(bounds::kDensity_kgpm3, rho[i]); !why.empty())
        fail(indexed(join(table_at, "rho_kgpm3"), i), table["rho_kgpm3"][i], why);
    }
  }

  std::vector<double> numberList(const YAML::Node& node, const std::string& path, const YAML::Node& parent) const {
    if (!node.IsDefined()) fail(path, parent, "required key is missing");
    if (!node.IsSequence() || node.size() < kMinAtmosphereTableRows)
      fail(path, node, "expected a list of at least 2 numbers, found " + describe(node));
    std::vector<double> values;
    for (std::size_t i = 0; i < node.size(); ++i) values.push_back(number(node[i], indexed(path, i)));
    return values;
  }

  std::string file_;
};

}  // namespace

DropRecordMeta readDropRecordMeta(const std::filesystem::path& yaml_path) {
  const std::string file = yaml_path.string();
  if (!std::ifstream(yaml_path)) throw InputError(file, "", "cannot open the file for reading");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? std::string() : "line " + std::to_string(e.mark.line + 1),
                     "not valid YAML: " + e.msg);
  }
  try {
    return MetaReader(file).read(root);
  } catch (const YAML::Exception& e) {  // a node operation yaml-cpp refused; report it rather than crash
    throw InputError(file, e.mark.is_null() ? std::string() : "line " + std::to_string(e.mark.line + 1),
                     "unexpected YAML structure: " + e.msg);
  }
}

}  // namespace pds::replay
