// Writes a diagnosis into DIR completely or not at all (staging directory, then rename).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pds_analysis/diagnosis.hpp"

namespace pds::analysis {

void writeDiagnosisReport(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                          const DiagnosisOptions& options, const dynamics::Scenario& base, const std::string& model_path,
                          const std::vector<std::string>& overlays, const std::vector<std::string>& flight_paths,
                          const std::filesystem::path& out_dir);

}  // namespace pds::analysis
