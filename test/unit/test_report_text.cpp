// The pieces every report page shares: the number formatter (rounding noise reads 0, costs keep
// their significant digits, percentages one decimal, never "-0.0") and the run index (every page
// of a run linked under its title, the data listed, the stamp and the index itself not).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "pds_common/readable_number.hpp"
#include "pds_common/run_index.hpp"
#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace fs = std::filesystem;

TEST(ReadableNumber, RoundingNoiseNextToItsScaleReadsZero) {
  EXPECT_EQ(pds::significantText(-4.446e-14), "0");
  EXPECT_EQ(pds::significantText(-4.446e-14, 4, 31.97), "0");
  EXPECT_EQ(pds::significantText(2e-8, 4, 100.0), "0");
  // The same value is a number when nothing around it is that large.
  EXPECT_EQ(pds::significantText(2e-8, 4, 1e-6), "2.000e-08");
}

TEST(ReadableNumber, CostsKeepSignificantDigitsAndEveryIntegerDigit) {
  EXPECT_EQ(pds::significantText(31.96651), "31.97");
  EXPECT_EQ(pds::significantText(4919.57), "4920");
  EXPECT_EQ(pds::significantText(12345.6), "12346");
  EXPECT_EQ(pds::significantText(0.00451234), "0.004512");
  EXPECT_EQ(pds::significantText(9.99996), "10.00");
  EXPECT_EQ(pds::significantText(-1.66716, 3), "-1.67");
  EXPECT_EQ(pds::significantText(2.5e9), "2.500e+09");
}

TEST(ReadableNumber, PercentagesHaveOneDecimalAndNoNegativeZero) {
  EXPECT_EQ(pds::percentText(-2.046e4), "-20460.0");
  EXPECT_EQ(pds::percentText(94.7847), "94.8");
  EXPECT_EQ(pds::percentText(-0.0103178), "0.0");
  EXPECT_EQ(pds::percentText(-4.446e-14), "0.0");
  EXPECT_EQ(pds::fixedText(-0.0004, 3), "0.000");
  EXPECT_EQ(pds::fixedText(0.25, 2, true), "+0.25");
  EXPECT_EQ(pds::fixedText(0.0, 2, true), "0.00");
  EXPECT_EQ(pds::fixedText(-0.25, 2, true), "-0.25");
}

TEST(ReadableNumber, AMissingNumberIsADash) {
  for (double v : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(pds::significantText(v), pds::kNoNumberText);
    EXPECT_EQ(pds::percentText(v), pds::kNoNumberText);
  }
}

TEST(RunIndex, LinksEveryPageUnderItsTitleAndListsTheData) {
  pds::test::TempDir tmp("run_index");
  const fs::path d = tmp.path();
  fs::create_directories(d / "comparison" / "plots");
  auto put = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  put(d / "report.html", "<html><head><title>The diagnosis &amp; more</title></head></html>");
  put(d / "comparison" / "report.html", "<html><head><title>Before and after</title></head></html>");
  put(d / "untitled.html", "<html><body>no title</body></html>");
  put(d / "diagnosis.json", "{}");
  put(d / "comparison" / "plots" / "a.png", "x");
  put(d / ".pds-output", "stamp");
  pds::writeRunIndex(d, "pds_diagnose <run>", "Command: pds_diagnose --out x");
  const std::string index = pds::test::slurp(d / "index.html");
  EXPECT_NE(index.find("<title>pds_diagnose &lt;run&gt;</title>"), std::string::npos);
  EXPECT_NE(index.find("href=\"report.html\">The diagnosis &amp; more</a>"), std::string::npos);
  EXPECT_NE(index.find("href=\"comparison/report.html\">Before and after</a>"), std::string::npos);
  EXPECT_NE(index.find("href=\"untitled.html\">untitled.html</a>"), std::string::npos);
  EXPECT_NE(index.find("href=\"diagnosis.json\""), std::string::npos);
  EXPECT_NE(index.find("comparison/plots/</code>: 1 PNG plot(s)"), std::string::npos);
  EXPECT_EQ(index.find(".pds-output"), std::string::npos);
  EXPECT_EQ(index.find("href=\"index.html\""), std::string::npos);
  // The run's own page comes before those of its subfolders.
  EXPECT_LT(index.find("href=\"report.html\""), index.find("href=\"comparison/report.html\""));
}
