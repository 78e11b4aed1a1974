// Every tool's command line, the same way (issue 17): --version prints package.xml's version and
// exits 0, --help shows the defaults, --threads 0 (all cores) is taken by every parallel tool and
// gives what --threads 1 gives, --quiet silences the progress lines, and pds_sim --model writes what
// the positional form writes. Usage errors exiting 2 are the bad-input corpus's `cli` cases.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using pds::test::filesUnder;
using pds::test::runTool;
using pds::test::slurp;
using pds::test::TempDir;
using pds::test::ToolRun;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;
const std::string kModel = (kSource / "config" / "v132.yaml").string();
const std::string kShortDrop = (kSource / "test" / "determinism" / "short_drop.yaml").string();
const std::string kStudy = (kSource / "test" / "sweep" / "mc_small.yaml").string();

// Every user-facing tool: the batch tools in tools/, pds_sweep and the two bag converters.
const std::vector<std::string> kTools{"pds_sim",   "pds_compare",       "pds_fit",           "pds_diagnose", "pds_yaw_fit",
                                      "pds_sweep", "pds_record_to_bag", "pds_bag_to_record"};

std::string packageVersion() {
  std::smatch m;
  const std::string xml = slurp(kSource / "package.xml");
  if (!std::regex_search(xml, m, std::regex("<version>([^<]+)</version>"))) return "";
  return m[1];
}

TEST(ToolCommandLines, EveryToolInToolsIsChecked) {
  for (const auto& e : fs::directory_iterator(kSource / "tools"))
    if (e.path().extension() == ".cpp") {
      const std::string tool = e.path().stem().string();
      EXPECT_NE(std::find(kTools.begin(), kTools.end(), tool), kTools.end()) << tool << " is not in kTools";
    }
}

TEST(ToolCommandLines, VersionPrintsThePackageVersionAndExitsZero) {
  const std::string version = packageVersion();
  ASSERT_FALSE(version.empty()) << "no <version> in package.xml";
  TempDir tmp("version");
  for (const std::string& tool : kTools) {
    const ToolRun r = runTool(tool, {"--version"}, tmp.path() / (tool + ".log"));
    EXPECT_EQ(r.status, 0) << tool << ":\n" << r.output;
    EXPECT_EQ(r.output, tool + " " + version + "\n") << tool;
  }
}

TEST(ToolCommandLines, HelpShowsTheDefaults) {
  TempDir tmp("help");
  // An option whose default is a value, per tool: --help shows it (CLI11: "--opt TYPE=VALUE").
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> defaults{
      {"pds_sim", {{"--noise-scale", "1"}}},
      {"pds_compare", {{"--python", "/usr/bin/python3"}, {"--top-windows", ""}}},
      {"pds_fit", {{"--threads", "0"}, {"--method", "lm"}, {"--python", "/usr/bin/python3"}}},
      {"pds_diagnose", {{"--threads", "0"}, {"--max-rounds", "4"}, {"--domain", "segmented"}, {"--witness", "default"}}},
      {"pds_yaw_fit", {{"--threads", "0"}, {"--window-end-s", "16"}, {"--relative-yaw-weight", "1"}}},
      {"pds_sweep", {{"--threads", "0"}, {"--python", "/usr/bin/python3"}}},
      {"pds_record_to_bag", {{"--namespace", "/flight"}, {"--world-frame", "world"}}},
      {"pds_bag_to_record", {}},
  };
  for (const auto& [tool, options] : defaults) {
    const ToolRun r = runTool(tool, {"--help"}, tmp.path() / (tool + ".log"));
    EXPECT_EQ(r.status, 0) << tool << ":\n" << r.output;
    EXPECT_NE(r.output.find("--version"), std::string::npos) << tool;
    EXPECT_EQ(r.output.find("=[]"), std::string::npos) << tool << ": an empty list shown as a default";
    for (const auto& [option, value] : options) {
      const auto at = r.output.find("  " + option + " ");
      ASSERT_NE(at, std::string::npos) << tool << " --help lacks " << option << ":\n" << r.output;
      const std::string line = r.output.substr(at, r.output.find('\n', at) - at);
      // An empty expected value: any default, as long as one is shown.
      const std::regex shown(value.empty() ? "=[^ ]+" : "=" + std::regex_replace(value, std::regex("[./]"), "\\$&") + "( |$)");
      EXPECT_TRUE(std::regex_search(line, shown)) << tool << ": " << line;
    }
  }
}

TEST(ToolCommandLines, PdsSimTakesTheScenarioAsModelOrAsItsFirstArgument) {
  TempDir tmp("sim_model");
  const fs::path positional = tmp.path() / "positional", named = tmp.path() / "named";
  const ToolRun a = runTool("pds_sim", {kShortDrop, "--out", positional.string()}, tmp.path() / "a.log");
  ASSERT_EQ(a.status, 0) << a.output;
  const ToolRun b = runTool("pds_sim", {"--model", kShortDrop, "--out", named.string()}, tmp.path() / "b.log");
  ASSERT_EQ(b.status, 0) << b.output;
  const auto files_a = filesUnder(positional), files_b = filesUnder(named);
  EXPECT_GE(files_a.size(), 4u);
  EXPECT_TRUE(files_a == files_b) << "pds_sim --model wrote other files than pds_sim SCENARIO";
  // Both forms at once is one scenario too many: a usage error, nothing written.
  const fs::path both = tmp.path() / "both";
  const ToolRun c = runTool("pds_sim", {"--model", kShortDrop, kShortDrop, "--out", both.string()}, tmp.path() / "c.log");
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_FALSE(fs::exists(both));
}

// The parallel tools with --threads 0 (all cores) and --threads 1: both finish, and the results are
// the same (what runs in parallel never changes the answer).
class ThreadsZero : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("threads_zero");
    const ToolRun r = runTool("pds_sim", {"--model", kShortDrop, "--out", (tmp_->path() / "flight").string(),
                                          "--noise-seed", "4"}, tmp_->path() / "flight.log");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  static std::string flight() { return (tmp_->path() / "flight" / "short_drop").string(); }

  // Runs `tool args... --threads N --out DIR/tag`; returns the file `result` it wrote.
  static std::string resultWithThreads(const std::string& tool, std::vector<std::string> args, int threads,
                                       const std::string& result) {
    const std::string tag = tool + "_t" + std::to_string(threads);
    const fs::path out = tmp_->path() / tag;
    args.insert(args.end(), {"--threads", std::to_string(threads), "--out", out.string(), "--quiet"});
    const ToolRun r = runTool(tool, args, tmp_->path() / (tag + ".log"));
    EXPECT_EQ(r.status, 0) << tool << " --threads " << threads << ":\n" << r.output;
    // --quiet: the result lines only, no progress lines (they all start with the tool's name).
    EXPECT_EQ(r.output.find(tool + ": reading"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_regular_file(out / result)) << tool << " --threads " << threads << " wrote no " << result;
    return slurp(out / result);
  }

  static TempDir* tmp_;
};
TempDir* ThreadsZero::tmp_ = nullptr;

// The recorded command line differs by --threads N on purpose; everything else must not.
std::string withoutCommandLine(std::string json) {
  return std::regex_replace(json, std::regex("\"command_line\": *\"[^\"]*\""), "\"command_line\": \"\"");
}

TEST_F(ThreadsZero, PdsSweep) {
  const std::vector<std::string> args{"--model", kModel, "--study", kStudy, "--no-plots"};
  const std::string all = resultWithThreads("pds_sweep", args, 0, "results.csv");
  EXPECT_FALSE(all.empty());
  EXPECT_EQ(all, resultWithThreads("pds_sweep", args, 1, "results.csv"));
}

TEST_F(ThreadsZero, PdsFit) {
  const std::vector<std::string> args{"--model", kModel, "--flight", flight(), "--coefficients", "CL@10deg",
                                      "CD@10deg", "--max-iterations", "1", "--no-plots"};
  const std::string all = withoutCommandLine(resultWithThreads("pds_fit", args, 0, "fit.json"));
  EXPECT_NE(all.find("\"iterations\""), std::string::npos);
  EXPECT_EQ(all, withoutCommandLine(resultWithThreads("pds_fit", args, 1, "fit.json")));
}

TEST_F(ThreadsZero, PdsDiagnose) {
  const std::vector<std::string> args{"--model", kModel, "--flight", flight(), "--effects", "inflation_lag",
                                      "pitch_damping", "--max-rounds", "1", "--max-iterations", "1", "--no-plots"};
  const std::string all = withoutCommandLine(resultWithThreads("pds_diagnose", args, 0, "diagnosis.json"));
  EXPECT_NE(all.find("\"ranking\""), std::string::npos);
  EXPECT_EQ(all, withoutCommandLine(resultWithThreads("pds_diagnose", args, 1, "diagnosis.json")));
}

TEST_F(ThreadsZero, PdsYawFit) {
  const std::vector<std::string> args{"--model", kModel, "--flight", flight(), "--max-iterations", "2", "--no-plots"};
  const std::string all = withoutCommandLine(resultWithThreads("pds_yaw_fit", args, 0, "vehicle_yaw.json"));
  EXPECT_NE(all.find("\"yaw_moment_m3_per_rad\""), std::string::npos);
  EXPECT_EQ(all, withoutCommandLine(resultWithThreads("pds_yaw_fit", args, 1, "vehicle_yaw.json")));
}

// pds_compare --no-plots: the numbers without the pictures, the same numbers.
TEST_F(ThreadsZero, PdsCompareNoPlotsWritesTheSameComparisonWithoutPlotsOrReport) {
  const fs::path with = tmp_->path() / "compare_plots", without = tmp_->path() / "compare_no_plots";
  const ToolRun a = runTool("pds_compare", {"--model", kModel, "--flight", flight(), "--out", with.string()},
                            tmp_->path() / "compare_plots.log");
  ASSERT_EQ(a.status, 0) << a.output;
  const ToolRun b = runTool("pds_compare", {"--model", kModel, "--flight", flight(), "--out", without.string(),
                                            "--no-plots", "--quiet"}, tmp_->path() / "compare_no_plots.log");
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(b.output.find("simulating flight"), std::string::npos) << "--quiet printed progress:\n" << b.output;
  EXPECT_TRUE(fs::is_regular_file(with / "report.html"));
  EXPECT_FALSE(fs::exists(without / "report.html"));
  EXPECT_FALSE(fs::exists(without / "plots"));
  EXPECT_EQ(withoutCommandLine(slurp(without / "comparison.json")), withoutCommandLine(slurp(with / "comparison.json")));
  // Every file besides the report, the plots and the index (which lists them) is the same.
  EXPECT_EQ(slurp(without / "index.html").find("report.html"), std::string::npos) << "the index links a page not written";
  for (const auto& [name, bytes] : filesUnder(without)) {
    if (name != "comparison.json" && name != "index.html") {
      EXPECT_EQ(bytes, slurp(with / name)) << name;
    }
  }
}

}  // namespace
