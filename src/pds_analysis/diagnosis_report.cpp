#include "pds_analysis/diagnosis_report.hpp"

#include <unistd.h>

#include "pds_analysis/diagnosis_output.hpp"
#include "pds_common/atomic_file.hpp"

namespace pds::analysis {

namespace fs = std::filesystem;

void writeDiagnosisReport(const DiagnosisResult& result, const std::vector<DiagnosisFlight>& flights,
                          const DiagnosisOptions& options, const dynamics::Scenario& /*base*/, const std::string& model_path,
                          const std::vector<std::string>& overlays, const std::vector<std::string>& /*flight_paths*/,
                          const fs::path& out_dir) {
  const fs::path target = fs::absolute(out_dir);
  fs::create_directories(target.parent_path());
  const fs::path staging = target.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(staging);
  fs::create_directories(staging);
  try {
    std::string provenance = "from pds_diagnose --model " + model_path;
    for (const auto& o : overlays) provenance += " --overlay " + o;
    const std::string overlay = leaderOverlayYaml(result, provenance);
    if (!overlay.empty()) writeFileAtomically(staging / "overlay.yaml", [&](std::ostream& o) { o << overlay; });
    const std::string json = diagnosisJson(result, flights, options).dump(2);
    writeFileAtomically(staging / "diagnosis.json", [&](std::ostream& o) { o << json << "\n"; });
    const std::string html = diagnosisHtml(result, flights, "");
    writeFileAtomically(staging / "report.html", [&](std::ostream& o) { o << html; });
    publishDirectoryAtomically(staging, target);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace pds::analysis
