// writeDropRecord: the inverse of readDropRecord. Numbers are written in their shortest exact form
// (std::to_chars), so read(write(r)) reproduces every finite value bit for bit.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pds_common/atomic_file.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/drop_record_columns.hpp"
#include "pds_replay/number_text.hpp"

namespace pds::replay {
namespace {

using detail::formatNumber;

std::vector<std::string> commentLines(const std::vector<std::string>& header_comments) {
  std::vector<std::string> lines;
  for (const std::string& comment : header_comments) {
    std::istringstream in(comment);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
    if (comment.empty()) lines.emplace_back();
  }
  return lines;
}

std::vector<const detail::ColumnSpec*> columnsToWrite(const DropRecord& record) {
  std::vector<const detail::ColumnSpec*> columns;
  for (const auto& column : detail::kColumns) {
    const Column& values = record.*(column.member);
    if (!column.required && values.empty()) continue;
    if (values.size() != record.size())
      throw std::invalid_argument("writeDropRecord: column " + std::string(column.name) + " has " +
                                  std::to_string(values.size()) + " samples, time_s has " +
                                  std::to_string(record.size()));
    for (const double v : values)
      if (std::isinf(v))
        throw std::invalid_argument("writeDropRecord: column " + std::string(column.name) + " holds inf");
    columns.push_back(&column);
  }
  return columns;
}

// The writer refuses what the reader would refuse, so a written record always reads back.
void checkTime(const Column& time_s) {
  if (time_s.empty()) throw std::invalid_argument("writeDropRecord: the record has no samples");
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (!std::isfinite(time_s[i]))
      throw std::invalid_argument("writeDropRecord: time_s[" + std::to_string(i) + "] is not finite");
    if (i > 0 && !(time_s[i] > time_s[i - 1]))
      throw std::invalid_argument("writeDropRecord: time_s must strictly increase at sample " + std::to_string(i));
  }
}

void writeCsv(std::ostream& out, const DropRecord& record, const std::vector<const detail::ColumnSpec*>& columns,
              const std::vector<std::string>& comments) {
  for (const std::string& line : comments) out << (line.rfind('#', 0) == 0 ? "" : "# ") << line << '\n';
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c]->name;
  out << '\n';
  for (std::size_t i = 0; i < record.size(); ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = (record.*(columns[c]->member))[i];
      if (c) out << ',';
      if (!std::isnan(v)) out << formatNumber(v);  // empty field: not measured at this sample
    }
    out << '\n';
  }
}

void emitNumber(YAML::Emitter& y, const char* key, double value) {
  y << YAML::Key << key << YAML::Value << formatNumber(value);
}

void emitNumberList(YAML::Emitter& y, const char* key, const std::vector<double>& values) {
  y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double v : values) y << formatNumber(v);
  y << YAML::EndSeq;
}

std::string yamlText(const DropRecordMeta& meta, const std::vector<std::string>& comments) {
  YAML::Emitter y;
  for (const std::string& line : comments)
    y << YAML::Comment(line.rfind('#', 0) == 0 ? line.substr(1) : line) << YAML::Newline;
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << std::string(detail::kFormatTag);
  y << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << meta.name;
  y << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << meta.description;
  emitNumber(y, "release_time_s", meta.release_time_s);
  emitNumber(y, "gravity_mps2", meta.gravity_mps2);

  y << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  emitNumber(y, "mass_kg", meta.vehicle_mass_kg);
  emitNumberList(y, "inertia_kgm2", {meta.vehicle_inertia_kgm2.begin(), meta.vehicle_inertia_kgm2.end()});
  emitNumber(y, "drag_area_m2", meta.vehicle_drag_area_m2);
  emitNumber(y, "confluence_to_cg_m", meta.confluence_to_cg_m);
  y << YAML::EndMap;

  y << YAML::Key << "parafoil" << YAML::Value << YAML::BeginMap;
  emitNumber(y, "mass_kg", meta.parafoil_mass_kg);
  emitNumber(y, "final_area_m2", meta.final_area_m2);
  emitNumber(y, "span_m", meta.span_m);
  emitNumber(y, "chord_m", meta.chord_m);
  emitNumber(y, "line_length_m", meta.line_length_m);
  emitNumber(y, "rigging_angle_deg", meta.rigging_angle_deg);
  emitNumber(y, "hanging_angle_deg", meta.hanging_angle_deg);
  y << YAML::EndMap;

  y << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
  for (const staging::Stage& s : meta.stages) {
    y << YAML::Flow << YAML::BeginMap;
    emitNumber(y, "start_s", s.start_s);
    emitNumber(y, "area_m2", s.area_m2);
    emitNumber(y, "inflate_s", s.inflate_s);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;

  if (!meta.atmosphere_model.empty()) {
    y << YAML::Key << "atmosphere" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "model" << YAML::Value << meta.atmosphere_model;
    if (meta.atmosphere_model == "table") {
      y << YAML::Key << "table" << YAML::Value << YAML::BeginMap;
      emitNumberList(y, "alt_m", meta.atmosphere_table.alt_m);
      emitNumberList(y, "rho_kgpm3", meta.atmosphere_table.rho_kgpm3);
      y << YAML::EndMap;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  if (!y.good()) throw std::logic_error("writeDropRecord: YAML emitter failed: " + y.GetLastError());
  return std::string(y.c_str()) + "\n";
}

}  // namespace

void writeDropRecord(const DropRecord& record, const std::filesystem::path& dir, const std::string& stem,
                     const std::vector<std::string>& header_comments) {
  checkTime(record.time_s);
  const auto columns = columnsToWrite(record);
  const auto comments = commentLines(header_comments);
  const std::string yaml = yamlText(record.meta, comments);
  std::filesystem::create_directories(dir);
  pds::writeFileAtomically(dir / (stem + ".yaml"), [&](std::ostream& out) { out << yaml; });
  pds::writeFileAtomically(dir / (stem + ".csv"), [&](std::ostream& out) { writeCsv(out, record, columns, comments); });
}

}  // namespace pds::replay
