// End to end: the pds_compare executable writes report.html, comparison.json and the PNGs, or, when
// it fails, nothing at all. (The only test that runs the Python plotting.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "compare_test_support.hpp"

namespace {

namespace fs = std::filesystem;

fs::path tool() { return fs::canonical("/proc/self/exe").parent_path() / "pds_compare"; }

int run(const std::string& args) {
  const std::string cmd = tool().string() + " " + args + " >/dev/null 2>&1";
  return std::system(cmd.c_str());
}

bool anyStagingLeft(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(CompareTool, WritesTheCompleteReport) {
  const fs::path flight = fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like";
  ASSERT_TRUE(fs::exists(tool())) << tool();
  pds::test::TempDir tmp("cmp_tool");
  const fs::path out = tmp.path() / "report";
  ASSERT_EQ(run("--model " + pds::test::configPath("v132.yaml").string() + " --flight " + flight.string() +
                " --weight CL=2 --out " + out.string()),
            0);
  EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
  std::ifstream in(out / "comparison.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"format", "cost_definition", "options", "flights", "total_cost", "channels"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["options"]["weights"]["CL"].get<double>(), 2.0);
  ASSERT_EQ(j["flights"].size(), 1u);
  const nlohmann::json& f = j["flights"][0];
  for (const char* key : {"name", "summary", "stage_starts_s", "plots", "models", "scenario_notes"})
    EXPECT_TRUE(f.contains(key)) << key;
  const nlohmann::json& m = f["models"][0];
  for (const char* key : {"cost", "channels", "stages", "worst_windows", "coefficients"}) EXPECT_TRUE(m.contains(key)) << key;
  for (const char* ch : {"true_parafoil_pitch", "Vz", "Vh", "Vh_nowind", "alpha_parafoil", "CL", "CD", "gamma", "V_r"}) {
    ASSERT_TRUE(m["channels"].contains(ch)) << ch;
    for (const char* key : {"all", "by_stage", "by_alpha_bin"}) EXPECT_TRUE(m["channels"][ch].contains(key)) << ch;
    for (const char* key : {"rmse", "fit_percent", "theil_u", "max_abs_error", "max_error_t_s"})
      EXPECT_TRUE(m["channels"][ch]["all"].contains(key)) << ch << "." << key;
  }
  EXPECT_EQ(m["stages"].size(), 6u);  // pre-deployment and five stages
  EXPECT_GE(f["plots"].size(), 12u);
  for (const auto& p : f["plots"]) {
    const fs::path png = out / p["file"].get<std::string>();
    EXPECT_TRUE(fs::is_regular_file(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
  }
  EXPECT_FALSE(anyStagingLeft(tmp.path()));
}

TEST(CompareTool, AFailingRunLeavesNoDirectory) {
  const fs::path flight = fs::path(PDS_SHARED_RECORDS_DIR) / "p3d5_like";
  pds::test::TempDir tmp("cmp_tool_fail");
  const fs::path out = tmp.path() / "report";
  const std::string model = "--model " + pds::test::configPath("v132.yaml").string();
  // The plotter fails (a python that exits 1): everything else was written, yet nothing is published.
  EXPECT_NE(run(model + " --flight " + flight.string() + " --python /bin/false --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(anyStagingLeft(tmp.path()));
  // Bad input: a missing record, a missing bag, an unknown channel weight.
  EXPECT_NE(run(model + " --flight " + (tmp.path() / "nope").string() + " --out " + out.string()), 0);
  EXPECT_NE(run(model + " --flight flight.bag --out " + out.string()), 0);
  EXPECT_NE(run(model + " --flight " + flight.string() + " --weight pitchh=1 --out " + out.string()), 0);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(anyStagingLeft(tmp.path()));
}

}  // namespace
