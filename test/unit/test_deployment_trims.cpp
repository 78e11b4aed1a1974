// The two deployment variants reach their trims by the path the study describes.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/simulator.hpp"

using namespace pds::dynamics;

namespace {
constexpr double kDeg = M_PI / 180.0;
SimulationResult runConfig(const std::string& name) {
  return Simulator(loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + name)).run();
}
}  // namespace

TEST(DeploymentTrims, P3d5LikeSettlesAtTheLowTrim) {
  const SimulationResult r = runConfig("p3d5_like.yaml");
  EXPECT_FALSE(r.summary.trim.high_trim);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 7.0);
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 11.0);
  EXPECT_LT(r.summary.trim.alpha_spread_rad / kDeg, 1.0);  // settled, not oscillating
  EXPECT_EQ(r.summary.stage_events.size(), 5u);
}

TEST(DeploymentTrims, P3d5LikeStageOneSwingsFromHighAlphaToLowWithinFourSeconds) {
  const SimulationResult r = runConfig("p3d5_like.yaml");
  const double t0 = r.samples.front().t_s;
  EXPECT_GT(r.samples.front().alpha_rad / kDeg, 70.0);
  double t_below = -1.0;
  for (const ModelSnapshot& s : r.samples)
    if (s.alpha_rad < 15 * kDeg) {
      t_below = s.t_s - t0;
      EXPECT_EQ(s.stage, 0) << "the swing must happen in stage 1";
      break;
    }
  EXPECT_GT(t_below, 0.0);
  EXPECT_LT(t_below, 4.0);
}

TEST(DeploymentTrims, P3d3LikeSettlesAtTheHighTrim) {
  const SimulationResult r = runConfig("p3d3_like.yaml");
  EXPECT_TRUE(r.summary.trim.high_trim);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 45.0);
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 55.0);
  // Its stage-1 pitch-down stalls above the unstable trim instead of reaching low alpha.
  double min_alpha = 1e9;
  for (const ModelSnapshot& s : r.samples) min_alpha = std::min(min_alpha, s.alpha_rad);
  EXPECT_GT(min_alpha / kDeg, 31.0);
}
