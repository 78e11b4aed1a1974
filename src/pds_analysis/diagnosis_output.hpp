// What pds_diagnose writes: diagnosis.json (verdict, ranking with every number), the scenario
// overlay YAML that adds the leading effect with its fitted parameters, and report.html.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "pds_analysis/diagnosis.hpp"

namespace pds::analysis {

nlohmann::json diagnosisJson(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                             const DiagnosisOptions& options);
// `effects:` overlay adding the leader (empty text when no effect was found).
std::string leaderOverlayYaml(const DiagnosisResult& result, const std::string& provenance);
// The ranking, the leader's parameters and where it acts, the verdict; links compare/report.html
// (before/after plots) when `compare_link` is not empty.
std::string diagnosisHtml(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                          const std::string& compare_link);

}  // namespace pds::analysis
