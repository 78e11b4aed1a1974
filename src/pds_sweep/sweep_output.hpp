// What a finished sweep leaves in OUT: results.csv (one row per run, run order), summary.json,
// the study file as run (study.yaml), and unless switched off report.html with its plots (PNG,
// drawn by scripts/plot_sweep.py). Everything is written into OUT.tmp-XXXXXX first and renamed to
// OUT when complete: OUT exists completely or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/result_table.hpp"
#include "pds_sweep/run_result.hpp"
#include "pds_sweep/study.hpp"

namespace pds::sweep {

struct OutputOptions {
  bool report = true;
  std::filesystem::path plot_script;  // scripts/plot_sweep.py
  std::string python = "/usr/bin/python3";
  // Writes further forms of the table into the staging directory (e.g. results.h5); may be empty.
  std::function<void(const ResultTable&, const std::filesystem::path& staging_dir)> extra_table_writer;
  std::string command_line;
};

// `results`: every run of the study, in index order. Throws std::runtime_error naming what failed;
// OUT is then untouched.
void writeSweepOutputs(const std::filesystem::path& out_dir, const Study& study, const dynamics::Scenario& scenario,
                       const std::vector<RunResult>& results, const OutputOptions& options);

}  // namespace pds::sweep
