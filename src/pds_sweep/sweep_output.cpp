#include "pds_sweep/sweep_output.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "pds_common/atomic_file.hpp"
#include "pds_common/child_process.hpp"
#include "pds_common/run_index.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_sweep/sweep_summary.hpp"

namespace pds::sweep {

namespace fs = std::filesystem;

void writeSweepOutputs(const fs::path& out_arg, const Study& study, const dynamics::Scenario& scenario,
                       const std::vector<RunResult>& results, const OutputOptions& o) {
  fs::path out_dir = out_arg.lexically_normal();
  if (out_dir.filename().empty()) out_dir = out_dir.parent_path();
  if (o.report) {
    if (!fs::exists(o.plot_script)) throw std::runtime_error("plot script " + o.plot_script.string() + " does not exist");
    if (::access(o.python.c_str(), X_OK) != 0)
      throw std::runtime_error("the report needs " + o.python + " with matplotlib (Debian: apt-get install "
                               "python3-matplotlib), and " + o.python + " is not there; or pass --no-report");
  }
  StagedOutput out(out_dir);
  const fs::path& staging = out.dir();
  {
    const ResultTable table = buildTable(study, results);
    writeFileAtomically(staging / "results.csv", [&](std::ostream& s) { writeCsv(table, s); });
    nlohmann::json summary = sweepSummary(study, scenario, results);
    summary["command_line"] = o.command_line;
    writeFileAtomically(staging / "summary.json", [&](std::ostream& s) { s << summary.dump(1) << '\n'; });
    writeFileAtomically(staging / "study.yaml", [&](std::ostream& s) { s << study.text; });
    if (o.extra_table_writer) o.extra_table_writer(table, staging);
    if (o.report) {
      pds::runPlotScript(o.python, o.plot_script.string(), staging.string());
      if (!fs::exists(staging / "report.html")) throw std::runtime_error("the plot script did not write report.html");
    }
    writeRunIndex(staging, "pds_sweep: " + study.name);
  }
  out.publish();
}

}  // namespace pds::sweep
