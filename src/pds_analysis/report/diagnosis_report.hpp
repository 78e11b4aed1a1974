// Writes a diagnosis in rounds into DIR completely or not at all (staging directory, then rename).
// `python` (with matplotlib) draws each round's candidate chart; with `before_after` (the flights
// without and with everything found) that comparison goes into DIR/comparison/ with its plots, and
// the report shows the first leader's channels. `python` empty: no plots, no comparison/.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pds_analysis/report/before_after.hpp"
#include "pds_analysis/identification/diagnosis_rounds.hpp"

namespace pds::analysis {

void writeDiagnosisReport(const DiagnosisRounds& rounds, const DiagnosisOptions& options, const std::string& model_path,
                          const std::vector<std::string>& overlays, const std::filesystem::path& out_dir, const ComparisonRun* before_after = nullptr,
                          const std::string& python = "/usr/bin/python3");

}  // namespace pds::analysis
