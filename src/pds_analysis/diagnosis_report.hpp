// Writes a diagnosis into DIR completely or not at all (staging directory, then rename). With
// `before_after` (the flights without and with the leader), that comparison goes into
// DIR/comparison/ with its plots (drawn by `python`), and the report shows the leader's channels.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pds_analysis/before_after.hpp"
#include "pds_analysis/diagnosis.hpp"

namespace pds::analysis {

void writeDiagnosisReport(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                          const DiagnosisOptions& options, const dynamics::Scenario& base, const std::string& model_path,
                          const std::vector<std::string>& overlays, const std::vector<std::string>& flight_paths,
                          const std::filesystem::path& out_dir, const ComparisonRun* before_after = nullptr,
                          const std::string& python = "/usr/bin/python3");

}  // namespace pds::analysis
