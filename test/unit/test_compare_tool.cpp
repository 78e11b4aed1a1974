// End to end: the pds_compare executable writes report.html, comparison.json and the PNGs, or, when
// it fails, nothing at all. (The only test that runs the Python plotting.)
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "compare_test_support.hpp"
#include "pds_replay/drop_record.hpp"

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
  // One time base: every time is the record's time_s (since vehicle release; this record starts at
  // its deployment start, 104 s), not time since deployment start (which would start at 0).
  const pds::replay::DropRecord rec = pds::replay::readDropRecord(flight);
  const double first_s = rec.time_s.front(), last_s = rec.time_s.back();
  ASSERT_GT(first_s, 100.0);
  EXPECT_EQ(f["deployment_start_s"].get<double>(), rec.meta.release_time_s);
  EXPECT_EQ(f["time_axis"].get<std::string>(), "time since vehicle release [s]");
  ASSERT_EQ(f["stage_starts_s"].size(), rec.meta.stages.size());
  for (std::size_t k = 0; k < rec.meta.stages.size(); ++k) {
    EXPECT_EQ(f["stage_starts_s"][k].get<double>(), rec.meta.stages[k].start_s) << k;
    EXPECT_EQ(m["stages"][k + 1]["start_s"].get<double>(), rec.meta.stages[k].start_s) << k;
  }
  EXPECT_EQ(m["stages"][0]["start_s"].get<double>(), first_s);
  ASSERT_FALSE(m["worst_windows"].empty());
  for (const auto& w : m["worst_windows"]) {
    EXPECT_GE(w["start_s"].get<double>(), first_s);
    EXPECT_LE(w["end_s"].get<double>(), last_s);
  }
  const double worst_t_s = m["channels"]["Vz"]["all"]["max_error_t_s"].get<double>();
  EXPECT_TRUE(worst_t_s >= first_s && worst_t_s <= last_s) << worst_t_s;
  std::ifstream page_in(out / "report.html");
  const std::string page((std::istreambuf_iterator<char>(page_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("seconds since vehicle release"), std::string::npos);
  EXPECT_NE(page.find("Deployment start (stage 1 begins): t = 104.00 s"), std::string::npos);
  EXPECT_EQ(page.find("since release"), std::string::npos);
  EXPECT_GE(f["plots"].size(), 12u);
  for (const auto& p : f["plots"]) {
    if (p["kind"] == "channel") {
      EXPECT_EQ(p["x_label"].get<std::string>(), "time since vehicle release [s]");
    }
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
