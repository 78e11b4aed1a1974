// readDropRecord: finds the two halves of a record (NAME.csv, NAME.yaml) from either name or the
// stem, and reads both.
#include <filesystem>
#include <new>
#include <string>

#include "pds_common/input_error.hpp"
#include "pds_common/input_file.hpp"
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
  const std::string why = whyNotAnInputFile(file);
  if (why.empty()) return;
  throw InputError(file.string(), "",
                   (why == "does not exist" ? std::string("file not found") : why) + ": a drop record needs " + role +
                       " beside " + partner.string());
}

// A record named by something that is there but is no file (a directory, a FIFO, /dev/zero) is
// refused as what it is, not as a missing NAME.csv/NAME.yaml (unless those are there: a stem may
// also be a directory's name).
void refuseNonFile(const std::filesystem::path& path, const RecordPaths& paths) {
  const std::string why = whyNotAnInputFile(path);
  if (why.empty() || why == "does not exist") return;
  if (path != paths.csv && path != paths.yaml && whyNotAnInputFile(paths.yaml).empty()) return;
  throw InputError(path.string(), "", why + ": a drop record is NAME.csv and NAME.yaml (give either or the stem NAME)");
}

}  // namespace

std::vector<std::string> DropRecord::missingOptionalColumns() const {
  std::vector<std::string> missing;
  for (const auto& column : detail::kColumns)
    if (!column.required && (this->*(column.member)).empty()) missing.emplace_back(column.name);
  return missing;
}

void refuseRepeatedRecords(const std::vector<std::string>& paths, const std::string& option) {
  std::vector<std::filesystem::path> seen;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::error_code ec;
    const std::filesystem::path yaml = resolvePaths(paths[i]).yaml;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(yaml, ec);
    if (ec) canonical = std::filesystem::absolute(yaml).lexically_normal();
    for (std::size_t j = 0; j < seen.size(); ++j)
      if (seen[j] == canonical)
        throw InputError(paths[i], option,
                         "the same drop record as " + option + " " + paths[j] + " (" + std::to_string(j + 1) +
                             " and " + std::to_string(i + 1) + " of " + std::to_string(paths.size()) +
                             "): give each flight once");
    seen.push_back(canonical);
  }
}

DropRecord readDropRecord(const std::filesystem::path& path) {
  const RecordPaths paths = resolvePaths(path);
  refuseNonFile(path, paths);
  requirePartner(paths.yaml, paths.csv, "its metadata NAME.yaml");
  requirePartner(paths.csv, paths.yaml, "its time series NAME.csv");
  DropRecord record;
  record.csv_path = paths.csv;
  record.yaml_path = paths.yaml;
  record.meta = readDropRecordMeta(paths.yaml);
  try {
    detail::readDropRecordCsv(paths.csv, record);
  } catch (const std::bad_alloc&) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(paths.csv, ec);
    throw InputError(paths.csv.string(), "",
                     "out of memory reading the record" + (ec ? std::string() : " (" + std::to_string(bytes) + " bytes)") +
                         ": it is too large for this machine");
  }
  return record;
}

}  // namespace pds::replay
