// Typed, checked access to YAML fields: every problem becomes a pds::InputError naming the file
// and the full key path (e.g. "stages[2].area_m2") with what was expected and what was found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "pds_common/input_error.hpp"
#include "pds_common/physical_bounds.hpp"

namespace pds {

class YamlFields {
 public:
  YamlFields(std::string file) : file_(std::move(file)) {}

  // Loads a file or a text; YAML syntax errors name the line.
  YAML::Node loadFile(const std::string& path) const;
  YAML::Node loadText(const std::string& text) const;

  // `path` is the key path of `node` itself (used in messages).
  double number(const YAML::Node& node, const std::string& path) const;
  double number(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  std::optional<double> optionalNumber(const YAML::Node& parent, const std::string& key,
                                       const std::string& parent_path) const;
  double positive(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  double nonNegative(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  // A number within `range` (physical_bounds.hpp); outside it is refused with the range and unit.
  double inRange(const YAML::Node& parent, const std::string& key, const std::string& parent_path,
                 const PhysicalRange& range) const;
  std::optional<double> optionalInRange(const YAML::Node& parent, const std::string& key,
                                        const std::string& parent_path, const PhysicalRange& range) const;
  std::string text(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  // true or false (YAML's spellings of them); anything else is refused.
  bool flag(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  std::vector<double> numbers(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  const YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  const YAML::Node requireMap(const YAML::Node& parent, const std::string& key, const std::string& parent_path) const;
  // The text of a mapping key; a list or mapping used as a key is refused (yaml-cpp allows it).
  std::string key(const YAML::Node& key_node, const std::string& parent_path) const;
  // Refuses keys of `node` outside `allowed` (catches typos such as "are_m2").
  void onlyKeys(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& path) const;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const;
  const std::string& file() const { return file_; }

  static std::string join(const std::string& parent, const std::string& key);

 private:
  std::string file_;
};

}  // namespace pds
