// Study files: what they run, and every kind of mistake refused at load with the file and key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pds_common/input_error.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"

using namespace pds;
using namespace pds::sweep;
namespace fs = std::filesystem;

namespace {
const dynamics::Scenario& v132() {
  static const dynamics::Scenario s = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  return s;
}

// The InputError message of a study text, or "" when it loads.
std::string refusal(const std::string& text) {
  try {
    parseStudy(text, "bad_study.yaml", v132());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, const std::string& key, const std::string& what) {
  const std::string msg = refusal(text);
  ASSERT_FALSE(msg.empty()) << "accepted:\n" << text;
  EXPECT_NE(msg.find("bad_study.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("key " + key), std::string::npos) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
}

const std::string kHead = "format: pds-study/1\n";
}  // namespace

TEST(SweepStudy, GridIsFullFactorialWithTheFirstAxisSlowest) {
  const Study s = parseStudy(kHead +
                                 "grid:\n"
                                 "  initial.pitch_deg: {from: -20, to: 20, steps: 5}\n"
                                 "  staging.stages[1].start_s: {values: [3.5, 4.11, 5.0]}\n",
                             "s.yaml", v132());
  ASSERT_EQ(s.runCount(), 15);
  EXPECT_EQ(s.grid[0].values, (std::vector<double>{-20, -10, 0, 10, 20}));
  EXPECT_EQ(runSpec(s, 0).values, (std::vector<double>{-20, 3.5}));
  EXPECT_EQ(runSpec(s, 1).values, (std::vector<double>{-20, 4.11}));
  EXPECT_EQ(runSpec(s, 3).values, (std::vector<double>{-10, 3.5}));
  EXPECT_EQ(runSpec(s, 14).values, (std::vector<double>{20, 5.0}));
  EXPECT_EQ(s.record, recordableQuantities());
}

TEST(SweepStudy, CompareCombinedDoublesTheRunsAndAlternatesTheVariants) {
  const Study s = parseStudy(kHead + "grid: {initial.pitch_deg: {values: [0, 5]}}\ncompare_combined: [1]\n", "s.yaml", v132());
  ASSERT_EQ(s.runCount(), 4);
  EXPECT_FALSE(runSpec(s, 2).combined);
  EXPECT_TRUE(runSpec(s, 3).combined);
  EXPECT_EQ(runSpec(s, 3).values, runSpec(s, 2).values);
}

TEST(SweepStudy, RecordKeepsTheChosenQuantitiesInTableOrder) {
  const Study s = parseStudy(kHead + "grid: {initial.pitch_deg: {values: [0]}}\nrecord: [peak_q_area, trim]\n", "s.yaml", v132());
  EXPECT_EQ(s.record, (std::vector<std::string>{"trim", "peak_q_area"}));
}

TEST(SweepStudy, UnknownParameterIsRefusedNamingTheKnownOnes) {
  expectRefused(kHead + "grid:\n  initial.pich_deg: {values: [1, 2]}\n", "grid.initial.pich_deg",
                "unknown parameter 'initial.pich_deg'");
  EXPECT_NE(refusal(kHead + "grid:\n  initial.pich_deg: {values: [1]}\n").find("initial.pitch_deg"), std::string::npos);
}

TEST(SweepStudy, UnknownAeroEntryEffectAndStageAreRefused) {
  expectRefused(kHead + "grid:\n  aero.CL@11deg: {values: [1]}\n", "grid.aero.CL@11deg", "no entry 'CL@11deg'");
  expectRefused(kHead + "grid:\n  effects.no_such.factor: {values: [1]}\n", "grid.effects.no_such.factor",
                "unknown effect 'no_such'");
  expectRefused(kHead + "grid:\n  effects.stage_lift_loss.gain: {values: [1]}\n",
                "grid.effects.stage_lift_loss.gain", "has no parameter 'gain'");
  expectRefused(kHead + "grid:\n  staging.stages[5].start_s: {values: [30]}\n", "grid.staging.stages[5].start_s",
                "out of range");
}

TEST(SweepStudy, ValuesOutOfAParametersBoundsAreRefused) {
  expectRefused(kHead + "grid:\n  effects.stage_lift_loss.factor: {values: [0.6, 2.0]}\n",
                "grid.effects.stage_lift_loss.factor.values[1]", "must lie in [0.1, 1.5]");
  expectRefused(kHead + "grid:\n  vehicle.mass_kg: {from: -10, to: 10, steps: 3}\n", "grid.vehicle.mass_kg", "positive");
  expectRefused(kHead + "grid:\n  staging.combine: {values: [5]}\n", "grid.staging.combine.values[0]", "must lie in [0, 4]");
}

TEST(SweepStudy, BadGridAxesAreRefused) {
  expectRefused(kHead + "grid:\n  initial.pitch_deg: {from: -20, to: 20, steps: 0}\n", "grid.initial.pitch_deg.steps",
                "whole number from 1");
  expectRefused(kHead + "grid:\n  initial.pitch_deg: {from: -20, to: 20, steps: 2.5}\n",
                "grid.initial.pitch_deg.steps", "whole number");
  expectRefused(kHead + "grid:\n  initial.pitch_deg: {values: []}\n", "grid.initial.pitch_deg.values", "at least one");
  expectRefused(kHead + "grid:\n  initial.pitch_deg: {from: 1, to: 2, step: 1}\n", "grid.initial.pitch_deg.step",
                "unknown key");
}

TEST(SweepStudy, BadDistributionsAreRefused) {
  const std::string mc = kHead + "monte_carlo:\n  samples: 10\n  seed: 1\n  parameters:\n";
  expectRefused(mc + "    initial.pitch_deg: {distribution: gaussian, mean: 0, sigma: 1}\n",
                "monte_carlo.parameters.initial.pitch_deg.distribution", "expected normal, uniform or lognormal");
  expectRefused(mc + "    initial.pitch_deg: {distribution: normal, mean: 0, sigma: 0}\n",
                "monte_carlo.parameters.initial.pitch_deg.sigma", "positive sigma");
  expectRefused(mc + "    initial.pitch_deg: {distribution: lognormal, mu: 0, sigma: -1}\n",
                "monte_carlo.parameters.initial.pitch_deg.sigma", "positive sigma");
  expectRefused(mc + "    initial.pitch_deg: {distribution: uniform, low: 3, high: 3}\n",
                "monte_carlo.parameters.initial.pitch_deg", "low < high");
  expectRefused(mc + "    initial.pitch_deg: {distribution: uniform, low: 0, high: 1, sigma: 2}\n",
                "monte_carlo.parameters.initial.pitch_deg.sigma", "unknown key");
  expectRefused(mc + "    staging.combine: {distribution: uniform, low: 0, high: 1}\n",
                "monte_carlo.parameters.staging.combine", "put it in grid");
}

TEST(SweepStudy, MonteCarloNeedsASeedAndSamples) {
  const std::string p = "  parameters:\n    initial.pitch_deg: {distribution: normal, mean: 0, sigma: 1}\n";
  expectRefused(kHead + "monte_carlo:\n  samples: 10\n" + p, "monte_carlo.seed", "required key is missing");
  expectRefused(kHead + "monte_carlo:\n  samples: 10\n  seed: -3\n" + p, "monte_carlo.seed", "whole number");
  expectRefused(kHead + "monte_carlo:\n  samples: 0\n  seed: 3\n" + p, "monte_carlo.samples", "whole number from 1");
}

TEST(SweepStudy, StructuralMistakesAreRefused) {
  expectRefused("format: pds-study/2\ngrid: {initial.pitch_deg: {values: [0]}}\n", "format", "expected 'pds-study/1'");
  expectRefused(kHead + "grid: {initial.pitch_deg: {values: [0]}}\nmonte_carlo: {samples: 1, seed: 1}\n", "monte_carlo",
                "not both");
  expectRefused(kHead + "grid: {initial.pitch_deg: {values: [0]}}\nrecord: [trim, peak_load]\n", "record[1]",
                "unknown quantity 'peak_load'");
  expectRefused(kHead + "grid: {initial.pitch_deg: {values: [0]}}\ncompare_combined: [5]\n", "compare_combined",
                "stage numbers from 1 to 4");
  expectRefused(kHead + "grid: {initial.pitch_deg: {values: [0]}}\nduraton_s: 30\n", "duraton_s", "unknown key");
}

TEST(SweepStudy, MissingFileIsAnInputErrorNamingIt) {
  try {
    loadStudy("/nonexistent/study.yaml", v132());
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/study.yaml");
  }
}

TEST(SweepStudy, ExampleStudiesLoad) {
  for (const auto& entry : fs::directory_iterator(std::string(PDS_SOURCE_DIR) + "/config/studies")) {
    SCOPED_TRACE(entry.path().string());
    const Study s = loadStudy(entry.path(), v132());
    EXPECT_GT(s.runCount(), 0);
  }
}
