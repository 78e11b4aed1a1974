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
// The ranking, the leader's parameters and where it acts, the verdict; links the before/after
// comparison when `compare_link` is not empty and shows `leader_plots_html` (its <img> tags).
std::string diagnosisHtml(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                          const std::string& compare_link, const std::string& leader_plots_html = "");

}  // namespace pds::analysis
