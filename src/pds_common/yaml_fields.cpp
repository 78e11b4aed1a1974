#include "pds_common/yaml_fields.hpp"

#include <algorithm>
#include <cmath>

#include "pds_common/number_range.hpp"
#include "pds_common/quoted_text.hpp"

namespace pds {

std::string YamlFields::join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

void YamlFields::fail(const std::string& path, const std::string& what) const {
  throw InputError(file_, path.empty() ? std::string() : "key " + path, what);
}

YAML::Node YamlFields::loadFile(const std::string& path) const {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(file_, "", "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw InputError(file_, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

YAML::Node YamlFields::loadText(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

double YamlFields::number(const YAML::Node& node, const std::string& path) const {
  if (!node.IsScalar()) fail(path, "expected a number");
  // yaml-cpp reads 1e-400 as 0 and refuses 1e400 as no number: both are numbers a double cannot hold.
  if (isOutOfDoubleRange(node.Scalar())) fail(path, outOfDoubleRangeMessage(node.Scalar()));
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, "expected a number, got " + quoteInput(node.Scalar()));
  }
  if (!std::isfinite(v)) fail(path, "expected a finite number, got " + quoteInput(node.Scalar()));
  return v;
}

double YamlFields::inRange(const YAML::Node& parent, const std::string& key, const std::string& parent_path,
                           const PhysicalRange& range) const {
  const double v = number(parent, key, parent_path);
  if (const std::string why = rangeProblem(range, v); !why.empty()) fail(join(parent_path, key), why);
  return v;
}

std::optional<double> YamlFields::optionalInRange(const YAML::Node& parent, const std::string& key,
                                                  const std::string& parent_path, const PhysicalRange& range) const {
  if (!parent.IsMap() || !parent[key]) return std::nullopt;
  return inRange(parent, key, parent_path, range);
}

const YAML::Node YamlFields::require(const YAML::Node& parent, const std::string& key,
                                     const std::string& parent_path) const {
  if (!parent.IsMap()) fail(parent_path, "expected a mapping");
  const YAML::Node n = parent[key];
  if (!n) fail(join(parent_path, key), "required key is missing");
  return n;
}

const YAML::Node YamlFields::requireMap(const YAML::Node& parent, const std::string& key,
                                        const std::string& parent_path) const {
  const YAML::Node n = require(parent, key, parent_path);
  if (!n.IsMap()) fail(join(parent_path, key), "expected a mapping");
  return n;
}

double YamlFields::number(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const {
  return number(require(parent, key, parent_path), join(parent_path, key));
}

std::optional<double> YamlFields::optionalNumber(const YAML::Node& parent, const std::string& key,
                                                 const std::string& parent_path) const {
  if (!parent.IsMap() || !parent[key]) return std::nullopt;
  return number(parent[key], join(parent_path, key));
}

double YamlFields::positive(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const {
  const double v = number(parent, key, parent_path);
  if (!(v > 0.0)) fail(join(parent_path, key), "expected a positive number, got " + std::to_string(v));
  return v;
}

double YamlFields::nonNegative(const YAML::Node& parent, const std::string& key,
                               const std::string& parent_path) const {
  const double v = number(parent, key, parent_path);
  if (v < 0.0) fail(join(parent_path, key), "expected a number >= 0, got " + std::to_string(v));
  return v;
}

std::string YamlFields::text(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const {
  const YAML::Node n = require(parent, key, parent_path);
  if (!n.IsScalar()) fail(join(parent_path, key), "expected a text value");
  return n.Scalar();
}

bool YamlFields::flag(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const {
  const YAML::Node n = require(parent, key, parent_path);
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value))
    fail(join(parent_path, key), "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or mapping")) + "'");
  return value;
}

std::vector<double> YamlFields::numbers(const YAML::Node& parent, const std::string& key,
                                        const std::string& parent_path) const {
  const YAML::Node n = require(parent, key, parent_path);
  const std::string path = join(parent_path, key);
  if (!n.IsSequence()) fail(path, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

std::string YamlFields::key(const YAML::Node& key_node, const std::string& parent_path) const {
  if (!key_node.IsScalar()) {
    const char* found = key_node.IsSequence() ? "a list" : key_node.IsMap() ? "a mapping" : "an empty key";
    fail(parent_path, std::string("expected text keys, found ") + found + " as a key");
  }
  return key_node.Scalar();
}

void YamlFields::onlyKeys(const YAML::Node& node, const std::vector<std::string>& allowed,
                          const std::string& path) const {
  if (!node.IsMap()) fail(path, "expected a mapping");
  for (const auto& kv : node) {
    const std::string k = key(kv.first, path);
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(join(path, k), "unknown key (expected one of: " + list + ")");
    }
  }
}

}  // namespace pds
