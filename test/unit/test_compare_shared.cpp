// The two shared sample records against the default model: they load, reduce and compare, and the
// coefficient view shows the two deployment effects the data README says they hold (C_L x 0.55 in
// stage 1, C_D + 0.20 in the first 4 s of stage 2), in those stages and not in stage 3.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "compare_test_support.hpp"
#include "pds_analysis/report/comparison_report.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/report/run_summary.hpp"

namespace pds::analysis {
namespace {

namespace fs = std::filesystem;
// "Clearly": an effect of -45 % of C_L and +0.20 in C_D must show well above the reduction's noise.
constexpr double kClearDifference = 0.1;

class SharedRecord : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedRecord, ComparesAndShowsStageOneLiftAndStageTwoDrag) {
  const fs::path stem = fs::path(PDS_SHARED_RECORDS_DIR) / GetParam();
  const CompareOptions o;
  const FlightTarget target = prepareFlight(replay::readDropRecord(stem), o);
  std::vector<std::string> notes;
  const dynamics::Scenario sc =
      scenarioForRecord(dynamics::loadScenario(test::configPath("v132.yaml")), target.record, target.reduction, &notes);
  EXPECT_FALSE(notes.empty());
  const ModelTrack model = simulateTrack(sc, {}, target, o);
  const ComparisonReport r = compareInDetail(target, model, &sc.aero, canopyGeometry(sc), o);

  EXPECT_TRUE(std::isfinite(r.residuals.cost));
  EXPECT_GT(r.residuals.cost, 0.0);
  for (Channel c : {Channel::kTrueParafoilPitch, Channel::kVz, Channel::kVhNowind, Channel::kCL, Channel::kCD}) {
    EXPECT_GT(r.channels[index(c)].all.n, 5000u) << channelInfo(c).name;
    EXPECT_TRUE(std::isfinite(r.channels[index(c)].all.rmse)) << channelInfo(c).name;
  }
  ASSERT_EQ(r.coefficients.size(), 5u);
  const StageCoefficientView &s1 = r.coefficients[0], &s2 = r.coefficients[1], &s3 = r.coefficients[2];
  EXPECT_LT(s1.CL.weighted_vs_model, -kClearDifference);
  EXPECT_GT(s2.CD_early.weighted_vs_model, kClearDifference);
  EXPECT_NEAR(s2.early_end_s - s2.start_s, 4.0, 1e-9);
  // Localised: stage 3 (no effect) does not show the same deficit or excess.
  EXPECT_LT(s1.CL.weighted_vs_model, s3.CL.weighted_vs_model - kClearDifference);
  EXPECT_GT(s2.CD_early.weighted_vs_model, s3.CD.weighted_vs_model + kClearDifference);
  // And the plain summary names them.
  const std::string summary = plainSummary(r);
  EXPECT_NE(summary.find("C_L is"), std::string::npos) << summary;
  EXPECT_NE(summary.find("C_D is"), std::string::npos) << summary;
}

INSTANTIATE_TEST_SUITE_P(Data, SharedRecord, ::testing::Values("p3d5_like", "p3d3_like"));

}  // namespace
}  // namespace pds::analysis
