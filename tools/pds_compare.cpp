// pds_compare: a model against recorded drops. Simulates each flight from its own metadata and
// initial state (or takes a model drop record), reduces both the same way, and writes an HTML
// report, PNG plots, the aligned channels and comparison.json into --out, completely or not at all.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

#include "pds_analysis/report/before_after.hpp"
#include "pds_analysis/report/comparison_output.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/reduction_options_cli.hpp"
#include "pds_analysis/report/run_summary.hpp"
#include "pds_common/cli_checks.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/quoted_text.hpp"
#include "pds_common/script_path.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/tool_main.hpp"
#include "pds_replay/flight_loader_ros.hpp"
#include "pds_replay/number_text.hpp"

namespace fs = std::filesystem;
using namespace pds;

namespace {

std::string commandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

struct Args {
  std::string model, out, weights_file, python = "/usr/bin/python3", bag_namespace, model_bag_namespace;
  std::vector<std::string> flights, model_records, overlays, weights;
  bool quiet = false, no_plots = false;
  std::function<void(const std::string&)> say;  // progress lines (none with --quiet)
};

analysis::ComparisonRun compare(const Args& a, analysis::CompareOptions o, const std::string& cmd) {
  if (a.model.empty() && a.model_records.empty()) throw InputError("", "--model", "give --model SCENARIO or --model-record");
  if (!a.model_records.empty() && a.model_records.size() != a.flights.size())
    throw InputError("", "--model-record", "give one --model-record per --flight, in the same order");
  if (!a.model_records.empty() && !a.overlays.empty())
    throw InputError("", "--overlay", "an overlay changes a simulated model; it cannot apply to --model-record");

  analysis::ComparisonRun run;
  run.options = o;
  run.model_source = a.model_records.empty() ? a.model : "model records (" + std::to_string(a.model_records.size()) + ")";
  run.overlays = a.overlays;
  run.command_line = cmd;
  std::optional<dynamics::Scenario> base;
  if (!a.model.empty()) base = dynamics::loadScenario(a.model);
  if (base) {  // a bad overlay is refused before any flight is read or simulated
    dynamics::Scenario probe = *base;
    for (const auto& ov : a.overlays) dynamics::applyScenarioOverlay(probe, ov);
  }
  const std::size_t n = a.flights.size();
  auto position = [n](std::size_t i) { return " " + std::to_string(i + 1) + "/" + std::to_string(n); };
  // Every input is read (and its scenario made) before the output is checked, all before the first
  // simulation: a bad input gets its own message, a refused --out costs no simulation.
  std::vector<dynamics::Scenario> scenarios(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string of = position(i);
    a.say("reading and reducing flight" + of + " (" + a.flights[i] + ")...");
    analysis::FlightComparison fc;
    fc.target = analysis::prepareFlight(rosio::loadFlight(a.flights[i], a.bag_namespace), o);
    fc.id = "f" + std::to_string(i + 1) + "_" + analysis::fileSafeName(fc.target.name);
    fc.geometry = aero::CanopyGeometry{fc.target.record.meta.line_length_m, fc.target.record.meta.chord_m,
                                       fc.target.record.meta.rigging_angle_deg * M_PI / 180.0};
    if (!a.model_records.empty()) {
      a.say("reducing model record" + of + " (" + a.model_records[i] + ")...");
      fc.models.push_back(analysis::modelTrackFromRecord(
          rosio::loadFlight(a.model_records[i], a.model_bag_namespace, "--model-bag-namespace"), fc.target, o,
          "model record " + fs::path(a.model_records[i]).stem().string()));
      fc.notes.push_back("model: the drop record " + a.model_records[i] + " (not simulated here)");
    } else {
      scenarios[i] = analysis::scenarioForRecord(*base, fc.target.record, fc.target.reduction, &fc.notes);
    }
    run.flights.push_back(std::move(fc));
  }
  checkOutputFolder(a.out);
  for (std::size_t i = 0; i < n; ++i) {
    throwIfInterrupted();
    const std::string of = position(i);
    analysis::FlightComparison& fc = run.flights[i];
    const dynamics::Scenario* table_source = nullptr;
    if (!a.model_records.empty()) {
      if (base) table_source = &*base;
    } else {
      const dynamics::Scenario& sc = scenarios[i];
      a.say("simulating flight" + of + " (" + fc.target.name + ")...");
      fc.models.push_back(analysis::simulateTrack(sc, {}, fc.target, o, "model " + base->name));
      table_source = &sc;
      if (!a.overlays.empty()) {
        dynamics::Scenario with = sc;
        std::string label = "model " + base->name;
        for (const auto& ov : a.overlays) {
          dynamics::applyScenarioOverlay(with, ov);
          label += " + " + fs::path(ov).stem().string();
        }
        a.say("simulating flight" + of + " with the overlay...");
        fc.models.push_back(analysis::simulateTrack(with, {}, fc.target, o, label));
      }
    }
    if (table_source) {
      fc.table = table_source->aero;
      fc.geometry = analysis::canopyGeometry(*table_source);
    }
    a.say("comparing" + of + "...");
    for (const auto& m : fc.models)
      fc.reports.push_back(analysis::compareInDetail(fc.target, m, fc.table ? &*fc.table : nullptr, fc.geometry, o));
    fc.summary = analysis::plainSummary(fc.reports.front(), fc.reports.size() > 1 ? &fc.reports[1] : nullptr);
  }
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare the PDS model with recorded drops (the study's \"Analysis of Results\"): simulate each flight from\n"
               "its own metadata and initial state, reduce model and flight the same way, align on time since deployment\n"
               "start and report per channel, per stage, per parafoil-alpha bin, the worst time windows and the coefficient\n"
               "view; the report's times are the records' time_s (time since vehicle release). Writes OUT/report.html,\n"
               "OUT/plots/*.png, OUT/comparison.json and the aligned channels (CSV).\n"
               "A flight or model record may be a ROS bag (.bag), read as the drop it holds (no ROS master needed).\n"
               "Single-threaded; the same inputs give byte-identical files."};
  cli::setUpTool(app, "pds_compare");
  Args a;
  analysis::CompareOptions o;
  app.add_option("--model", a.model, "scenario YAML whose model is compared (e.g. config/v132.yaml); the record's metadata "
                                     "and initial state override it");
  app.add_option("--model-record", a.model_records, "a model drop record (e.g. from pds_sim) or simulated .bag instead "
                                                    "of simulating, one per --flight");
  app.add_option("--flight", a.flights, std::string("flight drop record (NAME.csv/NAME.yaml or the stem)") +
                                            rosio::kFlightOrBagHelp + "; repeatable")->required();
  app.add_option("--bag-namespace", a.bag_namespace, std::string("--flight bags: ") + rosio::kBagNamespaceHelp);
  app.add_option("--model-bag-namespace", a.model_bag_namespace,
                 "--model-record bags: as --bag-namespace (e.g. /pds beside --bag-namespace /flight on one bag)");
  app.add_option("--out", a.out, kOutputFolderHelp)->required();
  app.add_option("--overlay", a.overlays, "scenario overlay applied to the model; the report shows before and after");
  analysis::addReductionOptions(app, o);
  app.add_option("--weights", a.weights_file, "YAML with weights: {channel: w} and optionally scales: {channel: SI}");
  app.add_option("--weight", a.weights, "one weight, channel=value (after --weights); repeatable");
  app.add_option("--alpha-bin-deg", o.alpha_bin_deg, "width of the parafoil-alpha bins")->check(cli::finiteIn(0.01, 90, "deg"));
  app.add_option("--window-s", o.window_s, "length of the largest-residual windows")->check(cli::finiteIn(0, 1e6, "s", true));
  app.add_option("--top-windows", o.top_windows, "how many largest-residual windows (0: none)")->check(cli::countIn(0, 1000));
  app.add_option("--early-stage-s", o.early_stage_s, "the coefficient view's early part of each stage")
      ->check(cli::finiteIn(0, 1e6, "s", true));
  app.add_option("--min-area-m2", o.coefficient_min_area_m2, "C_L and C_D are compared only where S' is at least this")
      ->check(cli::finiteIn(0, 1e5, "m^2"));
  app.add_option("--python", a.python, "python with matplotlib that draws the plots");
  cli::addNoPlotsFlag(app, a.no_plots, "report.html: comparison.json and the aligned channels only");
  cli::addQuietFlag(app, a.quiet);
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  a.say = cli::progressLines("", a.quiet);
  installInterruptHandler("pds_compare");
  return cli::runGuarded("pds_compare", [&] {
    if (!a.weights_file.empty()) analysis::loadWeights(o, a.weights_file);
    for (const auto& w : a.weights) {
      const auto eq = w.find('=');
      if (eq == std::string::npos) throw InputError("", "--weight " + w, "expected channel=value");
      const std::optional<double> v = replay::detail::parseFiniteNumber(std::string_view(w).substr(eq + 1));
      if (!v) throw InputError("", "--weight " + quoteInput(w), "expected a finite number after '='");
      analysis::setWeight(o, w.substr(0, eq), *v, "--weight " + quoteInput(w));
    }
    const analysis::ComparisonRun run = compare(a, o, commandLine(argc, argv));
    a.say("writing report...");
    analysis::writeComparisonReport(run, a.out, pds::helperScript("plot_comparison.py"),
                                    a.no_plots ? "" : a.python, a.say);
    for (const auto& f : run.flights) std::cout << f.summary << "\n\n";
    if (a.no_plots)
      std::cout << "wrote " << (fs::path(a.out) / "comparison.json").string() << " and the aligned channels (CSV)\n";
    else
      std::cout << "wrote " << (fs::path(a.out) / "report.html").string() << ", comparison.json, plots/\n";
    return 0;
  }, [&] { return reportInterrupted("pds_compare", a.out); });
}
