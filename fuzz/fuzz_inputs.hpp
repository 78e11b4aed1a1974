// The entry code of the fuzz targets, shared with the regression test that replays what the
// fuzzers found (test/unit/test_fuzz_regressions.cpp). Each entry writes the bytes where the real
// reader expects files and calls that reader: a pds::InputError is the expected refusal of bad
// input and becomes kRefused; any other exception escapes, because it is a bug of the reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace pds::fuzz {

enum class Outcome { kAccepted, kRefused };

struct Result {
  Outcome outcome = Outcome::kAccepted;
  std::string message;  // the InputError's text when refused
  std::string file;     // the file the InputError names
};

// An input made of several files is the files' texts joined by this line (kept out of the
// readers' own syntax: a CSV comment line, a YAML comment line).
inline constexpr std::string_view kPartSeparator = "\n#@@pds-fuzz-next-file@@\n";

// Drop record: "YAML" + separator + "CSV". Without a separator the input is the CSV and the
// metadata is a fixed valid YAML (validDropRecordYaml()).
Result runDropRecord(const std::uint8_t* data, std::size_t size);
// Scenario: "scenario" + separator + "aero table" [+ separator + "base scenario"], written as
// scenario.yaml, aero.yaml and base.yaml in one directory, so `aero: {table: aero.yaml}` and
// `base: base.yaml` reach them. Without a separator the input is the scenario alone.
Result runScenario(const std::uint8_t* data, std::size_t size);

// A small valid record, the fixed half of a one-part drop-record input.
const std::string& validDropRecordYaml();
const std::string& validDropRecordCsv();

// The per-process scratch directory the entries write into (created on first use).
const std::filesystem::path& scratchDirectory();
// Writes bytes to a file, replacing it.
void writeBytes(const std::filesystem::path& path, std::string_view bytes);

}  // namespace pds::fuzz

namespace pds::fuzz {

// Bag: the input is written as a .bag file and read as pds_bag_to_record reads it (readBagDrop,
// then the record its states imply). Implemented in fuzz_bag_input_ros.cpp (links the ROS shell).
Result runBag(const std::uint8_t* data, std::size_t size);

}  // namespace pds::fuzz
