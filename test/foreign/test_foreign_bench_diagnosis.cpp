// The default diagnosis on the mismatch bench (issue 15, sections 1-3): pds_diagnose (segmented
// view, its verdict combined with the trajectory view's and calibrated on the separate null set
// test/foreign/null_calibration.yaml) on every case's LOW/HIGH pair, as a process, round 1 only (a
// hit is round 1's significant leader): about 6 min on 2 cores; scripts/run_foreign_bench.sh makes
// the full table in rounds. Asserted: nothing found on the two cases that expect nothing (the null
// and the effect no candidate models), no effect case naming an effect it does not hide, and at
// least kHitFloor cases whose first found effect is an expected one: the count measured in
// doc/foreign_bench.md, a floor to raise as the diagnosis improves (issue 15 asks for 8 of 8).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "../unit/temp_dir_support.hpp"
#include "../unit/tool_process_support.hpp"
#include "foreign_bench.hpp"

namespace {
constexpr int kHitFloor = 4;

TEST(ForeignBenchDiagnosis, DefaultDiagnosisHitsAndNamesNothingOnTheNull) {
  const std::filesystem::path src(PDS_SOURCE_DIR);
  const pds_foreign::Bench bench = pds_foreign::readBench(src / "test/foreign/bench.yaml");
  pds::test::TempDir dir("foreign_diag");
  int hits = 0, effect_cases = 0;
  for (const pds_foreign::BenchCase& c : bench.cases) {
    const auto drops = pds_foreign::generateCase(bench, c, dir.path());
    const auto out = dir.path() / ("diag_" + c.id);
    const auto run = pds::test::runTool("pds_diagnose",
                                        {"--model", (src / "config/v132.yaml").string(), "--flight",
                                         (dir.path() / drops[0].name).string(), "--flight",
                                         (dir.path() / drops[1].name).string(), "--out", out.string(), "--no-plots",
                                         "--max-rounds", "1"},
                                        dir.path() / (c.id + ".log"));
    ASSERT_EQ(run.status, 0) << c.id << ": " << run.output;
    std::ifstream in(out / "diagnosis.json");
    const nlohmann::json d = nlohmann::json::parse(in);
    const bool found = !d.at("found").empty();
    const std::string leader = found ? d.at("found")[0].at("effect").get<std::string>() : "";
    if (c.expect == std::vector<std::string>{"none"}) {
      EXPECT_FALSE(found) << c.id << " expects no effect: named " << leader;
      continue;
    }
    ++effect_cases;
    const bool expected = std::find(c.expect.begin(), c.expect.end(), leader) != c.expect.end();
    EXPECT_TRUE(!found || expected) << c.id << ": named " << leader << ", not an effect the case hides (a miss must say nothing)";
    if (found && expected) ++hits;
  }
  EXPECT_EQ(effect_cases, 8);
  EXPECT_GE(hits, kHitFloor);
  std::cout << "hits: " << hits << " / " << effect_cases << "\n";
}
}  // namespace
