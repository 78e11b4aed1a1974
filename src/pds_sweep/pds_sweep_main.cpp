// pds_sweep: sensitivity studies of a deployment scenario (grids or Monte Carlo), on every local
// core and, under mpirun, across machines.
#include <CLI/CLI.hpp>

#include "pds_common/cli_checks.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/tool_main.hpp"
#include "pds_sweep/cluster.hpp"
#include "pds_sweep/sweep_driver.hpp"

int main(int argc, char** argv) {
  pds::sweep::Cluster cluster(argc, argv);
  pds::sweep::SweepOptions o;
  for (int i = 0; i < argc; ++i) o.command_line += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"Run a sensitivity study (format pds-study/1) on a deployment scenario: every run's settled trim,\n"
               "peak line load, peak q*S' and peak vehicle acceleration into OUT/results.csv, OUT/summary.json and\n"
               "OUT/report.html. Finished runs are kept in OUT.partial: an interrupted sweep (Ctrl-C) resumes when\n"
               "run again. Across machines: mpirun -np N pds_sweep ... (same results, same order)."};
  pds::cli::setUpTool(app, "pds_sweep");
  app.add_option("--model", o.model, "scenario YAML (format pds-scenario/1), e.g. config/v132.yaml")->required();
  app.add_option("--study", o.study, "study YAML (format pds-study/1), e.g. config/studies/pitch_grid.yaml")->required();
  app.add_option("--out", o.out, pds::kOutputFolderHelp)->required();
  pds::cli::addThreadsOption(app, o.threads, "threads per rank", "all cores, shared by the ranks on one machine");
  app.add_flag("--fresh", o.fresh, "discard OUT.partial and start again instead of resuming");
  bool no_plots = false;
  pds::cli::addNoPlotsFlag(app, no_plots, "the report: the table and summary only");
  app.add_flag("--no-report", no_plots, "")->group("");  // the old name of --no-plots, kept for old commands
  pds::cli::addQuietFlag(app, o.quiet);
  app.add_option("--python", o.python, "python with matplotlib for the report");
  app.add_option("--plot-script", o.plot_script, "report script (default: plot_sweep.py beside this executable, or in $PDS_SCRIPTS_DIR when set)");
  app.add_option("--stop-after", o.stop_after, "")->group("")->check(CLI::NonNegativeNumber);  // for tests
  app.add_option("--round", o.round_size, "")->group("")->check(CLI::NonNegativeNumber);
  if (const auto status = pds::cli::parseCommandLine(app, argc, argv, cluster.rank() == 0)) return *status;
  o.report = !no_plots;
  pds::installInterruptHandler("pds_sweep");  // the runs in progress finish; a second Ctrl-C ends at once
  return pds::sweep::runSweep(cluster, o);
}
