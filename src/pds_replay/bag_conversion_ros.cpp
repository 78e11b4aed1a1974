#include "pds_replay/bag_conversion_ros.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "pds_analysis/simulated_record.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_replay/record_bag_ros.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace fs = std::filesystem;

namespace {
// `out` is what a Ctrl-C keeps when it stops the tool: the previous output, if there is one.
int guarded(const char* tool, const std::string& out, const std::function<bool()>& kept,
            const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const Interrupted&) {
    return reportInterrupted(tool, kept(), out);
  } catch (const InputError& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: " << errorText(e) << "\n";
    return 1;
  }
}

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
  std::string record, bag, ns = "/flight", world = "world";
  app.add_option("record", record, "drop record: NAME.csv, NAME.yaml or the stem")->required();
  app.add_option("bag", bag, "bag to write (replaced atomically)")->required();
  app.add_option("--namespace", ns, "topic namespace (default /flight)");
  app.add_option("--world-frame", world, "world frame of the odometry (default world)");
  CLI11_PARSE(app, argc, argv);
  installInterruptHandler("pds_record_to_bag");
  return guarded("pds_record_to_bag", bag, [&] { return fs::is_regular_file(bag); }, [&] {
    const replay::DropRecord r = replay::readDropRecord(record);
    checkBagOutput(bag);
    writeRecordBag(r, bag, ns, world);
    std::cout << "wrote " << bag << ": " << r.size() << " samples of '" << r.meta.name << "' under " << ns << "\n";
  });
}

int bagToRecordMain(int argc, char** argv) {
  CLI::App app{"Write the drop a bag holds (NS/state and NS/record_meta, from pds_record_to_bag, pds_replay or a\n"
               "recorded simulation) as a drop record OUT/NAME.csv + OUT/NAME.yaml; for a simulated drop also\n"
               "OUT/NAME_parafoil.csv, in the format pds_sim writes."};
  std::string bag, out, name, ns;
  app.add_option("bag", bag, "bag to read")->required();
  app.add_option("--out", out, "output directory (created if missing; other files in it are left alone, and NAME's files "
                                   "are replaced only when pds wrote them)")->required();
  auto* name_opt = app.add_option("--name", name, "file stem (default: the record's name)");
  app.add_option("--namespace", ns, "topic namespace (default: the first of /flight and /pds the bag holds)");
  CLI11_PARSE(app, argc, argv);
  installInterruptHandler("pds_bag_to_record");
  auto kept = [&] { return !name.empty() && StagedFileSet::hasPreviousOutput(out, name); };
  return guarded("pds_bag_to_record", (fs::path(out) / name).string() + ".*", kept, [&] {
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
  });
}

}  // namespace pds::rosio
