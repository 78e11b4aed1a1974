// pds_fit: fit the aero table (any subset of its 35 coefficients, within bounds) to one or more
// flights, jointly by default, and write the fitted table, fit.json and an HTML report.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "pds_analysis/identification/fit_judge.hpp"
#include "pds_analysis/report/aero_fit_output.hpp"
#include "pds_analysis/comparison/reduction_options_cli.hpp"
#include "pds_analysis/report/run_summary.hpp"
#include "pds_common/cli_checks.hpp"
#include "pds_common/heap_retention.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/script_path.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/tool_main.hpp"
#include "pds_replay/flight_loader_ros.hpp"

using namespace pds;

int main(int argc, char** argv) {
  retainFreedHeapMemory();
  CLI::App app{"Fit the aero table (C_L, C_D, C_M breakpoints), and effect parameters with it (bounds file\n"
               "`effects:`), to flights: one table for all flights (lm, default), the study's random search\n"
               "(random), or per-flight fits averaged (trendline). Entries at alpha no flight visits are flagged\n"
               "and left at their prior. Writes OUT/fitted_table.yaml, OUT/overlay.yaml, OUT/fit.json,\n"
               "OUT/curves.csv, OUT/plots/, OUT/comparison/ (the flights before and after) and OUT/report.html\n"
               "(atomically: an interrupted or failed fit leaves OUT as it was). Same inputs, same bytes, whatever\n"
               "--threads. Ctrl-C stops after the current simulation (exit status 130)."};
  cli::setUpTool(app, "pds_fit");
  std::string model, out_dir, bounds_file, method = "lm", jacobian = "sensitivities", weights, python = "/usr/bin/python3";
  std::vector<std::string> flights, coefficients;
  double relative = 0.3, absolute_min = 0.05;
  bool no_plots = false, quiet = false, judge = false;
  analysis::AeroFitOptions opt;
  app.add_option("--model", model, "scenario YAML (e.g. config/v132.yaml); its table is the prior")->required()->check(CLI::ExistingFile);
  std::string bag_namespace;
  app.add_option("--flight", flights, std::string("drop record (NAME.csv, NAME.yaml or the stem)") + rosio::kFlightOrBagHelp +
                                          "; repeat for a joint fit")->required();
  app.add_option("--bag-namespace", bag_namespace, rosio::kBagNamespaceHelp);
  app.add_option("--out", out_dir, kOutputFolderHelp)->required();
  app.add_option("--bounds", bounds_file, "bounds YAML (pds-fit-bounds/1); default: every entry, prior -+ max(30%, 0.05)")
      ->check(CLI::ExistingFile);
  app.add_option("--coefficients", coefficients, "fit only these entries (e.g. CL@10deg CD@10deg)");
  app.add_option("--method", method, "lm | random | trendline");
  app.add_option("--jacobian", jacobian,
                 "lm: sensitivities (CVODES forward sensitivities, one run per flight per Jacobian) | fd (finite "
                 "differences, one run per flight per coefficient)");
  app.add_option("--starts", opt.starts,
                 "lm: number of starts (the prior, then random within bounds); the fit is the cheapest end that "
                 "keeps every flight in its own trim basin. 0 (default): up to 6, ending at the first that keeps them")
      ->check(cli::countIn(0, cli::kMaxIterations));
  bool ignore_basins = false;
  app.add_flag("--starts-by-cost-only", ignore_basins,
               "lm with --starts: the cheapest end even when another start keeps every flight in its own basin");
  app.add_option("--budget", opt.budget, "random: simulations (one per flight per trial)")
      ->check(cli::countIn(1, 1000000000));
  app.add_option("--seed", opt.seed, "random search and multi-start seed");
  app.add_option("--max-iterations", opt.lm.max_iterations, "lm: iteration limit (at least 1)")
      ->check(cli::countIn(1, cli::kMaxIterations));
  cli::addThreadsOption(app, opt.lm.threads, "lm: Jacobian threads");
  analysis::addReductionOptions(app, opt.compare);
  app.add_flag("--judge", judge,
               "also judge each effect of the bounds file as pds_diagnose does: fitted with the table on all flights "
               "but one, scored on the one left out, against the table refitted alone (the verdict's fixed "
               "thresholds; fit.json `judged`, the report)");
  app.add_option("--weights", weights, "YAML of channel weights (weights: {name: value})")->check(CLI::ExistingFile);
  app.add_option("--python", python, "python with matplotlib for the plots");
  cli::addNoPlotsFlag(app, no_plots, "the before/after comparison");
  cli::addQuietFlag(app, quiet);
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  const auto say = cli::progressLines("pds_fit: ", quiet);
  opt.progress = say;
  installInterruptHandler("pds_fit");
  // Outputs are staged and renamed: whatever stops the fit, OUT is either what it was or complete.
  auto interrupted = [&] { return reportInterrupted("pds_fit", out_dir); };
  return cli::runGuarded("pds_fit", [&] {
    opt.method = analysis::fitMethodFromName(method);
    opt.jacobian = analysis::jacobianMethodFromName(jacobian);
    opt.prefer_basin_keeping = !ignore_basins;
    if (opt.budget < 1) throw InputError("--budget", "", "expected at least 1 simulation");
    if (!weights.empty()) analysis::loadWeights(opt.compare, weights);
    const dynamics::Scenario base = dynamics::loadScenario(model);
    analysis::FitBounds bounds = bounds_file.empty() ? analysis::relativeFitBounds(base.aero, relative, absolute_min)
                                                     : analysis::loadFitBounds(bounds_file, base.aero);
    if (!coefficients.empty()) analysis::restrictFitBounds(bounds, base.aero, coefficients);
    if (judge && bounds.effects.empty())
      throw InputError(bounds_file.empty() ? "--judge" : bounds_file, bounds_file.empty() ? "" : "key effects",
                       "--judge judges the bounds file's effects, and it names none (effects: [{id: ..., fit: {...}}])");
    replay::refuseRepeatedRecords(flights, "--flight");
    std::vector<analysis::FitFlight> prepared;
    analysis::AeroFitRun run;
    for (std::size_t i = 0; i < flights.size(); ++i) {
      throwIfInterrupted();
      say("reading and reducing flight " + std::to_string(i + 1) + "/" + std::to_string(flights.size()) + " (" +
          flights[i] + ")");
      prepared.push_back(analysis::prepareFitFlight(base, rosio::loadFlight(flights[i], bag_namespace), opt.compare));
      run.flight_names.push_back(prepared.back().target.name);
    }
    checkOutputFolder(out_dir);  // before the fit's simulations, after every input's own check
    run.result = analysis::fitAeroTable(prepared, base.aero, bounds, opt);
    run.model_source = model;
    run.bounds_source = bounds_file.empty() ? "default: relative 0.3, absolute_min 0.05" : bounds_file;
    for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);
    run.geometry = analysis::canopyGeometry(base);
    run.compare = opt.compare;
    run.trim_lo_rad = base.trim_search_lo_rad;
    run.trim_hi_rad = base.trim_search_hi_rad;
    run.basins = analysis::fitBasins(prepared, run.result);
    if (judge) run.judged = analysis::judgeFittedEffects(base, prepared, bounds, opt, say);
    if (!no_plots) {
      std::vector<analysis::BeforeAfterFlight> ba;
      for (const analysis::FitFlight& f : prepared) {
        dynamics::Scenario after = f.scenario;
        after.aero = run.result.table;
        after.effects.insert(after.effects.end(), run.result.effects.begin(), run.result.effects.end());
        ba.push_back({&f.target, f.scenario, std::move(after)});
      }
      run.before_after = analysis::beforeAfterComparison(ba, "model " + base.name + " (prior table)",
                                                         "model " + base.name + " + fitted table" +
                                                             (run.result.effects.empty() ? "" : " and effects"),
                                                         opt.compare, model, "the fit (overlay.yaml)");
    }
    throwIfInterrupted();  // one while the outputs are written drops them too (StagedOutput::publish)
    analysis::writeAeroFitOutputs(run, out_dir, pds::helperScript("plot_fit.py"), no_plots ? "" : python,
                                  opt.progress);
    int fitted = 0, unvisited = 0;
    for (const auto& c : run.result.coefficients) {
      fitted += c.fitted_flag;
      unvisited += c.selected && !c.visited;
    }
    std::cout << run.result.method << ": cost " << run.result.initial_cost << " -> " << run.result.final_cost << ", "
              << fitted << " coefficients fitted, " << unvisited << " unvisited (left at prior), "
              << run.result.simulations << " simulations (" << run.result.sensitivity_simulations
              << " of them with sensitivities) in " << run.result.wall_s << " s; "
              << run.result.diverged_trials << " trial tables diverged (counted as infinite cost), "
              << run.result.rejected_steps << " steps rejected, " << run.result.diverged_starts << " starts skipped\n"
              << "wrote " << out_dir << "/fitted_table.yaml, overlay.yaml, fit.json, report.html\n";
    for (const analysis::FitStart& st : run.result.starts) std::cout << "  " << analysis::startLine(st) << "\n";
    if (run.judged) {
      std::cout << "judged (" << run.judged->explanation << "):\n";
      for (const analysis::CandidateVerdict& v : run.judged->ranking)
        std::cout << "  " << v.candidate.label << ": cost " << v.cost_before << " -> " << v.cost_after << ", held out "
                  << v.held_out_reduction_pct << "% " << (v.failed ? "(failed: " + v.failure + ")" : v.significant ? "significant" : "not significant")
                  << "\n";
    }
    for (const analysis::FlightBasin& b : run.basins) std::cout << "  " << analysis::basinLine(b) << "\n";
    std::istringstream warnings(analysis::basinWarnings(run.basins));
    for (std::string line; std::getline(warnings, line);) std::cerr << "pds_fit: warning: " << line << "\n";
    return 0;
  }, interrupted);
}
