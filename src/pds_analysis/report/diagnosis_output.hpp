// What pds_diagnose writes: diagnosis.json (every round's verdict and ranking with every number, the
// last round's at the top level), the scenario overlay YAML that adds every effect found with its
// fitted parameters, and report.html.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "pds_analysis/identification/diagnosis_rounds.hpp"

namespace pds::analysis {

nlohmann::json diagnosisJson(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                             const DiagnosisOptions& options);
// The rounds: the last round's fields at the top level, then `rounds` (each round's), `found` (each
// round's leader), `stop` and `trajectory_cost_by_round` (per flight, in --flight order: as given, then after each leader).
nlohmann::json diagnosisJson(const DiagnosisRounds& rounds, const DiagnosisOptions& options);
// One judged candidate, as in a ranking of diagnosis.json (pds_fit's fit.json `judged` too);
// `flight_names` name its blind flights.
nlohmann::json candidateJson(const CandidateVerdict& v, const std::vector<std::string>& flight_names);
// `effects:` overlay adding every effect found, in order (empty text when nothing was found).
std::string foundOverlayYaml(const DiagnosisRounds& rounds, const std::string& provenance);
// The bar chart of round `round`'s candidates (1-based), drawn by scripts/plot_diagnosis.py.
std::string candidateChartFile(std::size_t round);
// What was found, what each cost counts, each flight's error round by round, then each round's
// ranking (with its chart when `candidate_charts`), leader and signature; links the before/after
// comparison when `compare_link` is not empty and shows `found_plots_html` (its <img> tags).
std::string diagnosisHtml(const DiagnosisRounds& rounds, const DiagnosisOptions& options, const std::string& compare_link,
                          const std::string& found_plots_html = "", bool candidate_charts = false);

}  // namespace pds::analysis
