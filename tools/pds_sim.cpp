// pds_sim: simulate one deployment and write it as a drop record plus the parafoil states.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "pds_analysis/report/run_summary.hpp"
#include "pds_analysis/comparison/sensor_noise.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_analysis/comparison/synthetic_truth.hpp"
#include "pds_common/atomic_file.hpp"
#include "pds_common/cli_checks.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/tool_main.hpp"

namespace fs = std::filesystem;
using namespace pds;

int main(int argc, char** argv) {
  CLI::App app{"Simulate a staged parafoil deployment (8-DOF PDS model) and write the drop as a drop record\n"
               "(format pds-drop-record/1: OUT/NAME.csv + OUT/NAME.yaml), the parafoil states\n"
               "(OUT/NAME_parafoil.csv) and OUT/NAME_summary.json. Single-threaded; the same inputs give byte-identical\n"
               "files (the wall time is only printed). A diverging run stops with the time, stage and state that went\n"
               "bad and writes nothing."};
  cli::setUpTool(app, "pds_sim");
  std::string scenario_path, out_dir, name;
  std::vector<std::string> overlays;
  // --model as in every other tool; the positional form (pds_sim SCENARIO --out DIR) still works.
  app.add_option("--model,scenario", scenario_path,
                 "scenario YAML (format pds-scenario/1), e.g. config/v132.yaml; also accepted as the first argument")
      ->required();
  app.add_option("--out", out_dir, "output directory (created if missing; other files in it are left alone, and "
                                   "NAME's files are replaced only when pds wrote them)")->required();
  app.add_option("--overlay", overlays, "scenario overlay YAML applied on top, in order (e.g. an effects overlay)");
  auto* name_opt = app.add_option("--name", name, "file stem of the outputs (default: the scenario name)");
  std::uint64_t noise_seed = 0;
  double noise_scale = 1.0;
  auto* noise_opt = app.add_option("--noise-seed", noise_seed,
                                   "write a synthetic flight: add sensor noise (seeded) to the record, and keep the truth "
                                   "(effects, parameters, noise) in OUT/NAME_truth.yaml; without it, no noise")
                         ->default_str("");
  app.add_option("--noise-scale", noise_scale, "multiplies every sensor noise level")
      ->check(cli::finiteIn(0, 1e6))->needs(noise_opt);
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  installInterruptHandler("pds_sim");
  auto interrupted = [&] {
    return reportInterrupted("pds_sim", StagedFileSet::hasPreviousOutput(out_dir, name),
                             (fs::path(out_dir) / name).string() + ".*");
  };
  return cli::runGuarded("pds_sim", [&] {
    dynamics::Scenario sc = dynamics::loadScenario(scenario_path);
    for (const auto& o : overlays) dynamics::applyScenarioOverlay(sc, o);
    if (*name_opt) {
      checkFileStem(name, "", "--name");
    } else {
      name = sc.name;
      checkFileStem(name, scenario_path, "key name");
    }
    std::vector<std::string> files{name + ".csv", name + ".yaml", name + "_parafoil.csv", name + "_summary.json"};
    if (*noise_opt) files.push_back(name + "_truth.yaml");
    StagedFileSet::check(out_dir, name, files);  // before the simulation; nothing is made yet
    const auto t0 = std::chrono::steady_clock::now();
    dynamics::Simulator sim(sc);
    const dynamics::SimulationResult result = sim.run();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    throwIfInterrupted();
    // All files are staged together and moved into --out at once, replacing only this stem's last output.
    StagedFileSet out(out_dir, name, files);
    replay::DropRecord record = analysis::recordFromSimulation(sc, result);
    std::vector<std::string> comments{"simulated by pds_sim from " + scenario_path};
    if (*noise_opt) {
      const analysis::SensorNoise noise = analysis::SensorNoise{}.scaled(noise_scale);
      analysis::addSensorNoise(record, noise, noise_seed);
      comments.push_back("synthetic flight with sensor noise; the truth is in " + name + "_truth.yaml");
      const std::string truth = analysis::truthYaml(sc, scenario_path, overlays, noise, noise_seed);
      writeFileAtomically(out.dir() / (name + "_truth.yaml"), [&](std::ostream& o) { o << truth; });
    }
    replay::writeDropRecord(record, out.dir(), name, comments);
    throwIfInterrupted();
    analysis::writeParafoilStates(result, out.dir() / (name + "_parafoil.csv"));
    const std::string summary = analysis::summaryJson(sc, result).dump(2);
    writeFileAtomically(out.dir() / (name + "_summary.json"), [&](std::ostream& o) { o << summary << "\n"; });
    out.publish();
    std::cout << analysis::summaryText(sc, result);
    std::cout << "simulated " << result.samples.back().t_s - sc.release_time_s << " s in " << wall_s * 1e3 << " ms ("
              << result.summary.rhs_evaluations << " right-hand-side evaluations)\n";
    std::cout << "wrote " << (fs::path(out_dir) / name).string() << ".csv/.yaml (drop record), " << name
              << "_parafoil.csv, " << name << "_summary.json" << (*noise_opt ? ", " + name + "_truth.yaml" : "") << "\n";
    return 0;
  }, interrupted);
}
