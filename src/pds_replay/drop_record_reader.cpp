// readDropRecord: finds the two halves of a record (NAME.csv, NAME.yaml) from either name or the
// stem, and reads both.
#include <filesystem>
#include <string>

#include "pds_common/input_error.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/drop_record_columns.hpp"
#include "pds_replay/drop_record_csv.hpp"

namespace pds::replay {
namespace {

constexpr const char* kCsvExtension = ".csv";
constexpr const char* kYamlExtension = ".yaml";

struct RecordPaths {
  std::filesystem::path csv, yaml;
};

RecordPaths resolvePaths(const std::filesystem::path& path) {
  const auto ext = path.extension();
  // Any other extension is part of the stem (a record may be called "p3d5.v2").
  std::filesystem::path stem = path;
  if (ext == kCsvExtension || ext == kYamlExtension) stem.replace_extension();
  return {stem.string() + kCsvExtension, stem.string() + kYamlExtension};
}

void requirePartner(const std::filesystem::path& file, const std::filesystem::path& partner, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string(), "",
                     std::string("file not found: a drop record needs ") + role + " beside " + partner.string());
}

}  // namespace

std::vector<std::string> DropRecord::missingOptionalColumns() const {
  std::vector<std::string> missing;
  for (const auto& column : detail::kColumns)
    if (!column.required && (this->*(column.member)).empty()) missing.emplace_back(column.name);
  return missing;
}

DropRecord readDropRecord(const std::filesystem::path& path) {
  const RecordPaths paths = resolvePaths(path);
  requirePartner(paths.yaml, paths.csv, "its metadata NAME.yaml");
  requirePartner(paths.csv, paths.yaml, "its time series NAME.csv");
  DropRecord record;
  record.csv_path = paths.csv;
  record.yaml_path = paths.yaml;
  record.meta = readDropRecordMeta(paths.yaml);
  detail::readDropRecordCsv(paths.csv, record);
  return record;
}

}  // namespace pds::replay
