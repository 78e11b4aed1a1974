#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "pds_common/angles.hpp"
#include "pds_aero/aero_table.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_common/yaml_fields.hpp"

namespace pds::aero {

namespace {
constexpr const char* kFormat = "pds-aero-table/1";

PiecewiseLinearTable parseCoefficient(const YamlFields& f, const YAML::Node& root, const std::string& key) {
  const YAML::Node n = f.requireMap(root, key, "");
  f.onlyKeys(n, {"alpha_deg", "values"}, key);
  std::vector<double> alpha_deg = f.numbers(n, "alpha_deg", key);
  std::vector<double> values = f.numbers(n, "values", key);
  if (alpha_deg.size() != values.size())
    f.fail(key, "alpha_deg has " + std::to_string(alpha_deg.size()) + " entries but values has " +
                    std::to_string(values.size()) + " (lengths must be equal)");
  if (alpha_deg.size() < 2) f.fail(key + ".alpha_deg", "expected at least two breakpoints");
  for (std::size_t i = 1; i < alpha_deg.size(); ++i)
    if (!(alpha_deg[i] > alpha_deg[i - 1])) {
      std::ostringstream s;
      s << "breakpoints must strictly increase, got " << alpha_deg[i] << " after " << alpha_deg[i - 1];
      f.fail(key + ".alpha_deg[" + std::to_string(i) + "]", s.str());
    }
  std::vector<double> alpha_rad;
  for (double a : alpha_deg) alpha_rad.push_back(a * kDegToRad);
  return PiecewiseLinearTable(key, std::move(alpha_rad), std::move(values));
}

AeroTable parseRoot(const YamlFields& f, const YAML::Node& root) {
  if (!root.IsMap()) f.fail("", "expected a mapping with keys format, CL, CD, CM");
  f.onlyKeys(root, {"format", "name", "description", "out_of_range", "CL", "CD", "CM"}, "");
  const std::string format = f.text(root, "format", "");
  if (format != kFormat) f.fail("format", std::string("expected '") + kFormat + "', got " + quoteInput(format));
  OutOfRangePolicy policy = OutOfRangePolicy::kHold;
  const std::string oor = f.text(root, "out_of_range", "");
  if (oor == "error")
    policy = OutOfRangePolicy::kError;
  else if (oor != "hold")
    f.fail("out_of_range", "expected 'hold' (end values, lookups counted) or 'error', got " + quoteInput(oor));
  const std::string name = root["name"] ? f.text(root, "name", "") : std::string("unnamed");
  // Parsed one after the other so the first problem in file order is the one reported.
  PiecewiseLinearTable cl = parseCoefficient(f, root, "CL");
  PiecewiseLinearTable cd = parseCoefficient(f, root, "CD");
  PiecewiseLinearTable cm = parseCoefficient(f, root, "CM");
  return AeroTable(name, std::move(cl), std::move(cd), std::move(cm), policy);
}

void writeCoefficient(std::ostream& out, const PiecewiseLinearTable& t) {
  out << t.name() << ":\n  alpha_deg: [";
  for (std::size_t i = 0; i < t.alphaRad().size(); ++i)
    out << (i ? ", " : "") << std::setprecision(12) << t.alphaRad()[i] / kDegToRad;
  out << "]\n  values: [";
  for (std::size_t i = 0; i < t.values().size(); ++i) out << (i ? ", " : "") << std::setprecision(12) << t.values()[i];
  out << "]\n";
}
}  // namespace

AeroTable parseAeroTable(const std::string& yaml_text, const std::string& source) {
  const YamlFields f(source);
  return parseRoot(f, f.loadText(yaml_text));
}

AeroTable loadAeroTable(const std::filesystem::path& path) {
  const YamlFields f(path.string());
  return parseRoot(f, f.loadFile(path.string()));
}

std::string aeroTableToYaml(const AeroTable& table, const std::string& comment) {
  std::ostringstream out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  out << "format: " << kFormat << "\nname: \"" << table.name() << "\"\nout_of_range: "
      << (table.policy() == OutOfRangePolicy::kError ? "error" : "hold") << "\n";
  for (Coefficient c : {Coefficient::kCL, Coefficient::kCD, Coefficient::kCM}) writeCoefficient(out, table.table(c));
  return out.str();
}

void saveAeroTable(const AeroTable& table, const std::filesystem::path& path, const std::string& comment) {
  const std::string text = aeroTableToYaml(table, comment);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace pds::aero
