// .bag flights in the batch tools (issue 17): pds_compare, pds_fit and pds_diagnose read a bag as
// the drop it holds. The bags come from the real pds_record_to_bag; the tools run as processes.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../unit/temp_dir_support.hpp"
#include "../unit/tool_process_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pds::test::runTool;
using pds::test::ToolRun;

const fs::path kRecord = fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like";
const std::string kModel = (fs::path(PDS_SOURCE_DIR) / "config/v132.yaml").string();
constexpr int kExitUsage = 2;  // pds::cli::kExitUsage: a bad input file

// pds_record_to_bag RECORD DIR/STEM.bag --namespace NS.
fs::path recordAsBag(const fs::path& dir, const std::string& stem, const std::string& ns) {
  const fs::path bag = dir / (stem + ".bag");
  const ToolRun r = runTool("pds_record_to_bag", {kRecord.string(), bag.string(), "--namespace", ns},
                            dir / (stem + "_to_bag.log"));
  EXPECT_EQ(r.status, 0) << r.output;
  return bag;
}

json readJson(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

// pds_compare on `flight` (+ extra arguments) into DIR/TAG; its comparison.json.
json compareJson(const fs::path& dir, const std::string& tag, const std::vector<std::string>& args) {
  std::vector<std::string> all{"--model", kModel, "--out", (dir / tag).string(), "--no-plots", "--quiet"};
  all.insert(all.end(), args.begin(), args.end());
  const ToolRun r = runTool("pds_compare", all, dir / (tag + ".log"));
  EXPECT_EQ(r.status, 0) << tag << ":\n" << r.output;
  return r.status == 0 ? readJson(dir / tag / "comparison.json") : json();
}

// Equal to the round trip's precision: samples to 1e-12 relative, costs to 1e-9.
void expectSameCosts(const json& a, const json& b, const std::string& what) {
  const json& ma = a["flights"][0]["models"][0];
  const json& mb = b["flights"][0]["models"][0];
  const double ca = ma["cost"].get<double>(), cb = mb["cost"].get<double>();
  EXPECT_GT(ca, 0.0) << what;
  EXPECT_NEAR(cb, ca, 1e-9 * ca) << what;
  for (const auto& [channel, stats] : ma["channels"].items()) {
    if (!stats["all"]["rmse"].is_number()) continue;
    const double ra = stats["all"]["rmse"].get<double>();
    EXPECT_NEAR(mb["channels"][channel]["all"]["rmse"].get<double>(), ra, 1e-9 * std::abs(ra)) << what << " " << channel;
  }
}

// A bag holding the drop twice, under /flight and under /pds, as deployment.launch record:=true with a
// replayed flight records one: every message of both converter bags.
fs::path bagWithBothNamespaces(const fs::path& dir) {
  const fs::path flight = recordAsBag(dir, "only_flight", "/flight"), model = recordAsBag(dir, "only_pds", "/pds");
  const fs::path both = dir / "both.bag";
  rosbag::Bag in_flight(flight.string()), in_model(model.string());
  rosbag::Bag out(both.string(), rosbag::bagmode::Write);
  rosbag::View view;
  view.addQuery(in_flight);
  view.addQuery(in_model);
  for (const rosbag::MessageInstance& m : view) out.write(m.getTopic(), m.getTime(), m);
  out.close();
  return both;
}

// TOOL's arguments for a short run on `flight` (a few simulations; so is a refusal that fails to happen).
std::vector<std::string> shortRun(const std::string& tool, const fs::path& flight, const fs::path& out) {
  std::vector<std::string> a{"--model", kModel, "--flight", flight.string(), "--out", out.string(), "--no-plots"};
  if (tool == "pds_fit") a.insert(a.end(), {"--method", "random", "--budget", "1", "--coefficients", "CL@10deg"});
  if (tool == "pds_diagnose")
    a.insert(a.end(), {"--domain", "equation_error", "--effects", "pitch_damping", "--max-rounds", "1",
                       "--max-iterations", "2"});
  return a;
}

class BagFlights : public ::testing::Test {
 protected:
  // pds_compare on the record itself, once: what every bag of it must give.
  static void SetUpTestSuite() {
    dir_ = new pds::test::TempDir("bag_flights");
    record_json_ = new json(compareJson(dir_->path(), "record", {"--flight", kRecord.string()}));
  }
  static void TearDownTestSuite() {
    delete record_json_;
    delete dir_;
  }
  static pds::test::TempDir* dir_;
  static json* record_json_;
  pds::test::TempDir tmp_{"bag_flight"};
};
pds::test::TempDir* BagFlights::dir_ = nullptr;
json* BagFlights::record_json_ = nullptr;

TEST_F(BagFlights, EveryToolsHelpSaysItTakesBags) {
  for (const char* tool : {"pds_compare", "pds_fit", "pds_diagnose"}) {
    const ToolRun r = runTool(tool, {"--help"}, tmp_.path() / "help.log");
    EXPECT_EQ(r.status, 0) << tool;
    EXPECT_NE(r.output.find(".bag"), std::string::npos) << tool << ":\n" << r.output;
    EXPECT_NE(r.output.find("--bag-namespace"), std::string::npos) << tool << ":\n" << r.output;
  }
}

TEST_F(BagFlights, CompareOnABagGivesTheRecordsCosts) {
  ASSERT_FALSE(record_json_->is_null());
  const fs::path bag = recordAsBag(tmp_.path(), "p3d5_like", "/flight");
  const json j = compareJson(tmp_.path(), "bag", {"--flight", bag.string()});
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["flights"][0]["record"].get<std::string>(), bag.string());  // the bag was read, not the record
  EXPECT_EQ(j["flights"][0]["name"], (*record_json_)["flights"][0]["name"]);
  EXPECT_EQ(j["flights"][0]["samples"], (*record_json_)["flights"][0]["samples"]);
  expectSameCosts(*record_json_, j, "--flight p3d5_like.bag");
}

TEST_F(BagFlights, AModelRecordMayBeABag) {
  // The flight against itself, given as a model through a bag.
  const fs::path bag = recordAsBag(tmp_.path(), "model_drop", "/pds");
  const json from_bag = compareJson(tmp_.path(), "bag", {"--flight", kRecord.string(), "--model-record", bag.string()});
  ASSERT_FALSE(from_bag.is_null());
  EXPECT_EQ(from_bag["flights"][0]["models"][0]["label"].get<std::string>(), "model record model_drop");
  // The record against itself costs nothing; against its bag at most the round trip's 1e-12 (squared),
  // far below what the v132 model costs on it.
  EXPECT_LT(from_bag["flights"][0]["models"][0]["cost"].get<double>(),
            1e-12 * (*record_json_)["flights"][0]["models"][0]["cost"].get<double>());
}

TEST_F(BagFlights, AFitOnABagNamesTheFlightByTheBagsStem) {
  // The drop inside is named p3d5_like; the bag's own name is what the fit reports.
  const fs::path bag = recordAsBag(tmp_.path(), "drop_0412", "/flight");
  const fs::path out = tmp_.path() / "fit";
  const ToolRun r = runTool("pds_fit", shortRun("pds_fit", bag, out), tmp_.path() / "fit.log");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readJson(out / "fit.json")["flights"], json::array({"drop_0412"}));
}

TEST_F(BagFlights, ADiagnosisOnABagNamesTheFlightByTheBagsStem) {
  const fs::path bag = recordAsBag(tmp_.path(), "drop_0413", "/flight");
  const fs::path out = tmp_.path() / "diagnosis";
  const ToolRun r = runTool("pds_diagnose", shortRun("pds_diagnose", bag, out), tmp_.path() / "diagnose.log");
  ASSERT_EQ(r.status, 0) << r.output;
  const json d = readJson(out / "diagnosis.json");
  ASSERT_GE(d["rounds"].size(), 1u);
  ASSERT_EQ(d["rounds"][0]["flights"].size(), 1u);
  EXPECT_EQ(d["rounds"][0]["flights"][0]["name"].get<std::string>(), "drop_0413");
}

TEST_F(BagFlights, AFileThatIsNoBagIsRefusedNamingIt) {
  const fs::path text = tmp_.path() / "notes.bag", cut = tmp_.path() / "cut.bag", missing = tmp_.path() / "missing.bag";
  std::ofstream(text) << "flight notes, not a bag\n";
  {  // a real bag cut in the middle of its records
    const std::string bytes = pds::test::slurp(recordAsBag(tmp_.path(), "whole", "/flight"));
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const fs::path no_drop = tmp_.path() / "no_drop.bag";  // a good bag with no pds/PdsState in it
  {
    rosbag::Bag bag(no_drop.string(), rosbag::bagmode::Write);
    std_msgs::String note;
    note.data = "no drop here";
    bag.write("/flight/notes", ros::TIME_MIN, note);
  }
  // An LZ4 chunk whose message claims 2.3 GB (CI's fuzz finding): its records are checked once decompressed.
  const fs::path lz4 = tmp_.path() / "damaged_lz4.bag";
  fs::copy_file(fs::path(PDS_SOURCE_DIR) / "test/fuzz_regressions/bag/refused_lz4_message_length_past_its_chunk", lz4);
  const std::vector<std::pair<fs::path, std::string>> cases{{text, "not a rosbag 2.0 file"},
                                                            {cut, "damaged bag"},
                                                            {lz4, "of the chunk at byte 4117 once decompressed"},
                                                            {missing, "does not exist"},
                                                            {no_drop, "holds no drop"}};
  const fs::path out = tmp_.path() / "out";
  for (const char* tool : {"pds_compare", "pds_fit", "pds_diagnose"})
    for (const auto& [bag, why] : cases) {
      const ToolRun r = runTool(tool, shortRun(tool, bag, out), tmp_.path() / "refused.log");
      EXPECT_EQ(r.status, kExitUsage) << tool << " " << bag << ":\n" << r.output;
      EXPECT_NE(r.output.find(bag.string() + ": "), std::string::npos) << tool << ":\n" << r.output;
      EXPECT_NE(r.output.find(why), std::string::npos) << tool << ":\n" << r.output;
      EXPECT_FALSE(fs::exists(out)) << tool;
    }
}

TEST_F(BagFlights, ABagHoldingTwoDropsIsRefusedUntilOneIsChosen) {
  const fs::path both = bagWithBothNamespaces(tmp_.path());
  const fs::path out = tmp_.path() / "out";
  for (const char* tool : {"pds_compare", "pds_fit", "pds_diagnose"}) {
    const ToolRun r = runTool(tool, shortRun(tool, both, out), tmp_.path() / "refused.log");
    EXPECT_EQ(r.status, kExitUsage) << tool << ":\n" << r.output;
    for (const std::string& part : {both.string() + ": ", std::string("/flight, /pds"), std::string("--bag-namespace")})
      EXPECT_NE(r.output.find(part), std::string::npos) << tool << " lacks '" << part << "':\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << tool;
  }
  // Either namespace, once named, is the record's drop.
  for (const char* ns : {"/pds", "/flight"}) {
    const json j = compareJson(tmp_.path(), std::string("both") + (ns + 1),
                               {"--flight", both.string(), "--bag-namespace", ns});
    ASSERT_FALSE(j.is_null()) << ns;
    expectSameCosts(*record_json_, j, std::string("--bag-namespace ") + ns);
  }
  // A model record from the same bag has its own option.
  const ToolRun r = runTool("pds_compare", {"--model", kModel, "--flight", kRecord.string(), "--model-record",
                                            both.string(), "--out", out.string(), "--no-plots"},
                            tmp_.path() / "model_refused.log");
  EXPECT_EQ(r.status, kExitUsage) << r.output;
  EXPECT_NE(r.output.find("--model-bag-namespace"), std::string::npos) << r.output;
  const json j = compareJson(tmp_.path(), "model_from_both",
                             {"--flight", both.string(), "--bag-namespace", "/flight", "--model-record", both.string(),
                              "--model-bag-namespace", "/pds"});
  ASSERT_FALSE(j.is_null());
  EXPECT_LT(j["flights"][0]["models"][0]["cost"].get<double>(),
            1e-12 * (*record_json_)["flights"][0]["models"][0]["cost"].get<double>());
}

}  // namespace
