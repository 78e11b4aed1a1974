#include "pds_analysis/report/diagnosis_report.hpp"

#include <algorithm>
#include <stdexcept>

#include "pds_analysis/report/diagnosis_output.hpp"
#include "pds_aero/aero_table.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/child_process.hpp"
#include "pds_common/run_index.hpp"
#include "pds_common/script_path.hpp"
#include "pds_common/staged_output.hpp"

namespace pds::analysis {

namespace fs = std::filesystem;

void writeDiagnosisReport(const DiagnosisRounds& rounds, const DiagnosisOptions& options, const std::string& model_path,
                          const std::vector<std::string>& overlays, const fs::path& out_dir, const ComparisonRun* before_after,
                          const std::string& python) {
  StagedOutput out(out_dir);
  const fs::path& staging = out.dir();
  {
    std::string provenance = "from pds_diagnose --model " + model_path;
    for (const auto& o : overlays) provenance += " --overlay " + o;
    const std::string overlay = foundOverlayYaml(rounds, provenance);
    if (!overlay.empty()) writeFileAtomically(staging / "overlay.yaml", [&](std::ostream& o) { o << overlay; });
    if (!overlay.empty() && rounds.table)
      aero::saveAeroTable(*rounds.table, staging / "fitted_table.yaml",
                          "refitted by pds_diagnose --refit-aero jointly with the effects found");
    const std::string json = diagnosisJson(rounds, options).dump(2);
    writeFileAtomically(staging / "diagnosis.json", [&](std::ostream& o) { o << json << "\n"; });
    const bool charts = !python.empty();
    if (charts) {
      const fs::path script = pds::helperScript("plot_diagnosis.py");
      pds::runPlotScript(python, script.string(), staging.string());
      for (std::size_t k = 1; k <= rounds.rounds.size(); ++k)
        if (!fs::exists(staging / candidateChartFile(k)))
          throw std::runtime_error("the plot script did not write " + candidateChartFile(k));
    }
    std::string plots_html;
    if (before_after && charts) {
      writeComparisonFiles(*before_after, staging / "comparison", pds::helperScript("plot_comparison.py"), python);
      const std::vector<std::string>& acts = rounds.found.front().acts.channels;
      plots_html = beforeAfterPlotsHtml(*before_after, "comparison",
                                        std::vector<std::string>(acts.begin(), acts.begin() + std::min<std::size_t>(acts.size(), 3)));
    }
    const std::string html = diagnosisHtml(rounds, options, plots_html.empty() ? "" : "comparison/report.html", plots_html, charts);
    writeFileAtomically(staging / "report.html", [&](std::ostream& o) { o << html; });
    std::string model = "Model: " + model_path;
    for (const auto& o : overlays) model += " + overlay " + o;
    writeRunIndex(staging, "pds_diagnose: which physical effect is missing?", model);
  }
  out.publish();
}

}  // namespace pds::analysis
