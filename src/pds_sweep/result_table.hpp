// The study's result table: one row per run, ordered by run index; the parameter values of the
// run, then what the study records. Column-wise, so that CSV and HDF5 writers share it.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "pds_sweep/run_result.hpp"
#include "pds_sweep/study.hpp"

namespace pds::sweep {

struct Column {
  enum class Type { kNumber, kInteger, kText } type = Type::kNumber;
  std::string name;
  std::string unit;  // "" for none
  std::vector<double> numbers;     // kNumber (NaN: no value) and kInteger
  std::vector<std::string> texts;  // kText
};

struct ResultTable {
  std::vector<Column> columns;
  std::size_t rows() const;
};

// "base" or "combined": the compare_combined variant of a run.
const char* variantName(bool combined);
// What became of a run: "low", "high" (settled trim), "diverged" or "invalid".
std::string outcome(const RunResult& r);

// `results` holds every run of the study, in index order.
ResultTable buildTable(const Study& study, const std::vector<RunResult>& results);

// Numbers in their shortest exact form (they read back to the same double); no value is an empty
// field; text with a comma, quote or newline is quoted.
void writeCsv(const ResultTable& table, std::ostream& out);
std::string exactNumber(double v);

}  // namespace pds::sweep
