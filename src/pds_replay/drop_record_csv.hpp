// Reading the time-series half of a drop record (NAME.csv, format pds-drop-record/1).
#pragma once

#include <filesystem>

#include "pds_replay/drop_record.hpp"

namespace pds::replay::detail {

// Fills the column members of `record` (and nothing else) from `csv_path`. Throws pds::InputError
// naming the file and the line: no header, duplicate or missing required column, wrong field count,
// a field that is not a finite number, an empty or non-increasing time_s, or no data row.
void readDropRecordCsv(const std::filesystem::path& csv_path, DropRecord& record);

}  // namespace pds::replay::detail
