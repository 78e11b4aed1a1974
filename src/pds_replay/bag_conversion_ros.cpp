#include "pds_replay/bag_conversion_ros.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_common/tool_main.hpp"
#include "pds_replay/record_bag_ros.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace fs = std::filesystem;

namespace {
// A simulated drop's states carry the parafoil; a recorded one's are NaN there.
bool holdsParafoilStates(const std::vector<pds::PdsState>& states) {
  for (const auto& s : states)
    if (!std::isfinite(s.parafoil_R_ned_from_frd[0])) return false;
  return true;
}
}  // namespace

int recordToBagMain(int argc, char** argv) {
  CLI::App app{"Write a drop record (format pds-drop-record/1) as a bag: NS/state (pds/PdsState), NS/derived\n"
               "(pds/FlightDerived, the study's reduction), NS/vehicle/odom and NS/record_meta, stamped with\n"
               "the record's time. pds_bag_to_record converts back."};
  cli::setUpTool(app, "pds_record_to_bag");
  std::string record, bag, ns = "/flight", world = "world";
  app.add_option("record", record, "drop record: NAME.csv, NAME.yaml or the stem")->required();
  app.add_option("bag", bag, "bag to write (replaced atomically)")->required();
  app.add_option("--namespace", ns, "topic namespace");
  app.add_option("--world-frame", world, "world frame of the odometry");
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  installInterruptHandler("pds_record_to_bag");
  // A Ctrl-C keeps the previous bag, if there is one.
  auto interrupted = [&] { return reportInterrupted("pds_record_to_bag", fs::is_regular_file(bag), bag); };
  return cli::runGuarded("pds_record_to_bag", [&] {
    const replay::DropRecord r = replay::readDropRecord(record);
    checkBagOutput(bag);
    writeRecordBag(r, bag, ns, world);
    std::cout << "wrote " << bag << ": " << r.size() << " samples of '" << r.meta.name << "' under " << ns << "\n";
    return 0;
  }, interrupted);
}

int bagToRecordMain(int argc, char** argv) {
  CLI::App app{"Write the drop a bag holds (NS/state and NS/record_meta, from pds_record_to_bag, pds_replay or a\n"
               "recorded simulation) as a drop record OUT/NAME.csv + OUT/NAME.yaml; for a simulated drop also\n"
               "OUT/NAME_parafoil.csv, in the format pds_sim writes."};
  cli::setUpTool(app, "pds_bag_to_record");
  std::string bag, out, name, ns;
  app.add_option("bag", bag, "bag to read")->required();
  app.add_option("--out", out, "output directory (created if missing; other files in it are left alone, and NAME's files "
                                   "are replaced only when pds wrote them)")->required();
  auto* name_opt = app.add_option("--name", name, "file stem (default: the record's name)");
  app.add_option("--namespace", ns, "topic namespace (default: the first of /flight and /pds the bag holds)");
  if (const auto status = cli::parseCommandLine(app, argc, argv)) return *status;
  installInterruptHandler("pds_bag_to_record");
  // A Ctrl-C keeps NAME's previous files, if there are any.
  auto interrupted = [&] {
    const bool kept = !name.empty() && StagedFileSet::hasPreviousOutput(out, name);
    return reportInterrupted("pds_bag_to_record", kept, (fs::path(out) / name).string() + ".*");
  };
  return cli::runGuarded("pds_bag_to_record", [&] {
    const BagDrop drop = readBagDrop(bag, ns);
    replay::DropRecord r = recordFromStates(drop.states, drop.meta);
    if (!*name_opt) {
      name = r.meta.name;
      checkFileStem(name, bag, "the record's name (" + drop.state_topic.substr(0, drop.state_topic.rfind('/')) +
                                   "/record_meta)");
    } else {
      checkFileStem(name, "", "--name");
    }
    const bool parafoil = holdsParafoilStates(drop.states);
    std::vector<std::string> files{name + ".csv", name + ".yaml"};
    if (parafoil) files.push_back(name + "_parafoil.csv");
    // Staged and moved into --out together; other files there are left alone.
    StagedFileSet staged(out, name, files);
    replay::writeDropRecord(r, staged.dir(), name,
                            {"converted by pds_bag_to_record from " + bag + " (" + drop.state_topic + ")"});
    if (parafoil) {
      dynamics::SimulationResult result;
      for (const auto& s : drop.states) result.samples.push_back(snapshotFromMsg(s));
      analysis::writeParafoilStates(result, staged.dir() / (name + "_parafoil.csv"));
    }
    staged.publish();
    std::cout << "wrote " << (fs::path(out) / name).string() << ".csv/.yaml: " << r.size() << " samples"
              << (parafoil ? ", " + name + "_parafoil.csv" : "") << "\n";
    return 0;
  }, interrupted);
}

}  // namespace pds::rosio
