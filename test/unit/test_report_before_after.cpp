// The fit and diagnosis reports show the flights before and after their change: pds_fit and
// pds_diagnose, run as processes on the bundled synthetic flights (inflation lag hidden), write a
// comparison/ folder beside report.html whose second model is the changed one, every plot the report
// shows exists, and the change lowers the cost there: the joint cost for the fit (an LM step is never
// accepted uphill; a flight that never visits the fitted entries stays as it was), each flight's
// cost for the diagnosis (the lag it finds is hidden in both).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using pds::test::runTool;
using pds::test::slurp;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;

class ReportBeforeAfter : public ::testing::Test {
 protected:

  std::vector<std::string> flights() const {
    return {"--flight", (kSource / "data/synthetic/p3d5_like_flight").string(), "--flight",
            (kSource / "data/synthetic/p3d3_like_flight").string()};
  }

  // The report's plots of comparison/ all exist, at least `min_plots` of them; the cost falls.
  void expectBeforeAfter(const fs::path& out, std::size_t min_plots, bool every_flight) {
    const std::string html = slurp(out / "report.html");
    EXPECT_NE(html.find("comparison/report.html"), std::string::npos);
    const std::regex img("src=\"(comparison/plots/[^\"]+\\.png)\"");
    std::size_t n = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it, ++n)
      EXPECT_TRUE(fs::exists(out / (*it)[1].str())) << (*it)[1].str();
    EXPECT_GE(n, min_plots);
    const nlohmann::json c = nlohmann::json::parse(slurp(out / "comparison" / "comparison.json"));
    ASSERT_EQ(c["flights"].size(), 2u);
    double before = 0.0, after = 0.0;
    for (const auto& f : c["flights"]) {
      ASSERT_EQ(f["models"].size(), 2u);
      const double b = f["models"][0]["cost"].get<double>(), a = f["models"][1]["cost"].get<double>();
      if (every_flight) {
        EXPECT_LT(a, b) << f["name"];
      }
      before += b;
      after += a;
    }
    EXPECT_LT(after, before);
  }

  pds::test::TempDir tmp_{"before_after"};
  const fs::path& dir_ = tmp_.path();
};
}  // namespace

TEST_F(ReportBeforeAfter, FitReportShowsTheFlightsWithThePriorAndTheFittedTable) {
  std::vector<std::string> args{"--model", (kSource / "config/v132.yaml").string(), "--out", (dir_ / "fit").string(),
                                "--coefficients", "CL@10deg", "CD@10deg", "CM@10deg", "--max-iterations", "2"};
  const std::vector<std::string> f = flights();
  args.insert(args.end(), f.begin(), f.end());
  const pds::test::ToolRun r = runTool("pds_fit", args, dir_ / "fit.log");
  ASSERT_EQ(r.status, 0) << r.output;
  expectBeforeAfter(dir_ / "fit", 2 * 7, false);  // at least every weighted channel of both flights
}

TEST_F(ReportBeforeAfter, DiagnosisReportShowsTheLeadersChannelsBeforeAndAfter) {
  std::vector<std::string> args{"--model", (kSource / "config/v132.yaml").string(), "--out", (dir_ / "diag").string(),
                                "--effects", "inflation_lag", "--max-iterations", "4"};
  const std::vector<std::string> f = flights();
  args.insert(args.end(), f.begin(), f.end());
  const pds::test::ToolRun r = runTool("pds_diagnose", args, dir_ / "diag.log");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json d = nlohmann::json::parse(slurp(dir_ / "diag" / "diagnosis.json"));
  ASSERT_EQ(d["found"].size(), 1u);
  EXPECT_EQ(d["found"][0]["effect"], "inflation_lag");
  EXPECT_EQ(d["rounds"][0]["verdict"], "effect_found");
  expectBeforeAfter(dir_ / "diag", 2, true);
}
