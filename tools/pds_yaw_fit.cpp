// pds_yaw_fit: fit the vehicle's weathercock in yaw (and each flight's line twist at release) to the
// flights' relative yaw during deployment, and write the overlays, vehicle_yaw.json and a plot.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>

#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/reduction_options_cli.hpp"
#include "pds_analysis/identification/vehicle_yaw_fit.hpp"
#include "pds_analysis/report/vehicle_yaw_output.hpp"
#include "pds_common/cli_checks.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/physical_bounds.hpp"
#include "pds_common/script_path.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/tool_main.hpp"
#include "pds_replay/flight_loader_ros.hpp"

using namespace pds;

int main(int argc, char** argv) {
  CLI::App app{"Fit the vehicle's weathercock in yaw (vehicle.yaw_moment_m3_per_rad = C_n_beta S l and\n"
               "vehicle.yaw_damping_m4 = -C_n_r S l^2/2, shared by the flights) and each flight's line twist and\n"
               "its rate at release to the flights' relative yaw (vehicle yaw less the heading of its velocity)\n"
               "and trajectory (the comparison's cost with the relative yaw weighed in): Levenberg-Marquardt on\n"
               "the full model from several weathercock starts, each flight's start twist from a grid. Writes OUT/vehicle_yaw.yaml (the\n"
               "weathercock, an overlay for any drop), OUT/fN_NAME_vehicle_yaw.yaml (with that flight's twist:\n"
               "pds_compare --overlay on that flight), OUT/vehicle_yaw.json, OUT/vehicle_yaw.csv and\n"
               "OUT/plots/relative_yaw.png, atomically. Same inputs, same bytes, whatever --threads."};
  cli::setUpTool(app, "pds_yaw_fit");
  std::vector<std::string> models, flights;
  std::string out_dir, bag_namespace, python = "/usr/bin/python3";
  bool no_plots = false, quiet = false;
  analysis::VehicleYawFitOptions opt;
  analysis::CompareOptions compare;
  app.add_option("--model", models,
                 "scenario YAML (e.g. config/v132.yaml): one for every flight, or one per --flight in order (the "
                 "model that flies each to its own trim); the record's metadata and initial state override it")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--flight", flights, std::string("drop record (NAME.csv, NAME.yaml or the stem)") + rosio::kFlightOrBagHelp +
                                          "; repeat for a joint fit")
      ->required();
  app.add_option("--bag-namespace", bag_namespace, rosio::kBagNamespaceHelp);
  app.add_option("--out", out_dir, kOutputFolderHelp)->required();
  app.add_option("--window-start-s", opt.window_start_s, "the swing's window (reported RMS and periods): its start, s since deployment start")
      ->check(CLI::Range(0.0, 1e5));
  app.add_option("--window-end-s", opt.window_end_s, "the swing's window: its end")->check(CLI::Range(0.0, 1e5));
  app.add_option("--relative-yaw-weight", opt.relative_yaw_weight, "weight of the relative yaw in the fit's cost (scale 1 deg)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--max-iterations", opt.lm.max_iterations, "iteration limit of each start (at least 1)")
      ->check(cli::countIn(1, cli::kMaxIterations));
  cli::addThreadsOption(app, opt.lm.threads, "Jacobian threads");
  analysis::addReductionOptions(app, compare);
  app.add_option("--python", python, "python with matplotlib for the plot");
  cli::addNoPlotsFlag(app, no_plots);
  cli::addQuietFlag(app, quiet);
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  const auto say = cli::progressLines("pds_yaw_fit: ", quiet);
  opt.progress = say;
  installInterruptHandler("pds_yaw_fit");
  auto interrupted = [&] { return reportInterrupted("pds_yaw_fit", out_dir); };
  return cli::runGuarded("pds_yaw_fit", [&] {
    if (models.size() != 1 && models.size() != flights.size())
      throw InputError("--model", "", "expected one scenario for every flight or one per --flight (" +
                                          std::to_string(flights.size()) + "), got " + std::to_string(models.size()));
    if (!(opt.window_end_s > opt.window_start_s))
      throw InputError("--window-end-s", "", "expected a window end after --window-start-s (" +
                                                 shortNumber(opt.window_start_s) + " s)");
    replay::refuseRepeatedRecords(flights, "--flight");
    std::vector<analysis::FlightTarget> targets;
    std::vector<dynamics::Scenario> bases;
    analysis::VehicleYawRun run;
    targets.reserve(flights.size());
    for (std::size_t i = 0; i < flights.size(); ++i) {
      throwIfInterrupted();
      const std::string& model = models.size() == 1 ? models.front() : models[i];
      say("reading and reducing flight " + std::to_string(i + 1) + "/" + std::to_string(flights.size()) + " (" +
          flights[i] + ")");
      bases.push_back(dynamics::loadScenario(model));
      targets.push_back(analysis::prepareFlight(rosio::loadFlight(flights[i], bag_namespace), compare));
      run.model_sources.push_back(model);
    }
    std::vector<analysis::VehicleYawFlight> yaw_flights;
    for (std::size_t i = 0; i < targets.size(); ++i)
      yaw_flights.push_back({&targets[i], analysis::scenarioForRecord(bases[i], targets[i].record, targets[i].reduction)});
    checkOutputFolder(out_dir);  // before the fit's simulations, after every input's own check
    const auto t0 = std::chrono::steady_clock::now();
    run.fit = analysis::fitVehicleYaw(yaw_flights, opt, compare);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();  // printed only
    run.options = opt;
    for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);
    throwIfInterrupted();
    analysis::writeVehicleYawOutputs(run, out_dir, helperScript("plot_vehicle_yaw.py"), no_plots ? "" : python, say);
    const analysis::VehicleYawFit& f = run.fit;
    std::cout << "weathercock " << f.yaw_moment_m3_per_rad << " +- " << f.yaw_moment_se << " m^3/rad, yaw damping "
              << f.yaw_damping_m4 << " +- " << f.yaw_damping_se << " m^4; cost " << f.cost_before << " -> "
              << f.cost_after << " (" << f.start_costs.size() << " starts, "
              << f.simulations << " simulations, " << wall_s << " s)\n";
    const std::vector<std::string> ids = analysis::vehicleYawFlightIds(f);
    for (std::size_t k = 0; k < f.flights.size(); ++k) {
      const analysis::VehicleYawFlightFit& ff = f.flights[k];
      std::cout << "  " << ff.name << ": twist " << ff.twist_deg << " +- " << ff.twist_se_deg << " deg, "
                << ff.twist_rate_dps << " +- " << ff.twist_rate_se_dps << " deg/s at release; relative yaw RMS error "
                << ff.rms_before_deg << " -> " << ff.rms_after_deg << " deg, trajectory cost " << ff.trajectory_cost_before
                << " -> " << ff.trajectory_cost_after << "; swing period flight " << ff.flight_period_s
                << " s, model " << ff.model_period_s << " s; overlay " << ids[k] << "_vehicle_yaw.yaml\n";
    }
    std::cout << "wrote " << out_dir << "/vehicle_yaw.yaml, vehicle_yaw.json, plots/relative_yaw.png\n";
    return 0;
  }, interrupted);
}
