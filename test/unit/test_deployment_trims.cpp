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
// Seconds from release (where parafoil alpha must be above 70 deg) to the first sample below
// 15 deg; -1 when alpha never gets there. Fails the test if the swing leaves stage 1.
double stageOneSwingSeconds(const SimulationResult& r) {
  EXPECT_GT(r.samples.front().alpha_rad / kDeg, 70.0);
  for (const ModelSnapshot& s : r.samples)
    if (s.alpha_rad < 15 * kDeg) {
      EXPECT_EQ(s.stage, 0) << "the swing must happen in stage 1";
      return s.t_s - r.samples.front().t_s;
    }
  return -1.0;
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
  const double t_swing_s = stageOneSwingSeconds(runConfig("p3d5_like.yaml"));
  EXPECT_GT(t_swing_s, 0.0);
  EXPECT_LT(t_swing_s, 4.0);
}

// The study's P3D3 path: down to low alpha in stage 1, then (its second-stage drag spike) back up
// past the low and the unstable trim, to settle at the high trim.
TEST(DeploymentTrims, P3d3LikeSwingsDownInStageOneThenBackUpToTheHighTrim) {
  const SimulationResult r = runConfig("p3d3_like.yaml");
  const double t_swing_s = stageOneSwingSeconds(r);
  EXPECT_GT(t_swing_s, 0.0);
  EXPECT_LT(t_swing_s, 4.0);
  double max_stage2_alpha = -1e9;
  for (const ModelSnapshot& s : r.samples)
    if (s.stage == 1) max_stage2_alpha = std::max(max_stage2_alpha, s.alpha_rad);
  EXPECT_GT(max_stage2_alpha / kDeg, 31.0) << "stage 2 must carry it back over the unstable trim";
  EXPECT_TRUE(r.summary.trim.high_trim);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 45.0);
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 55.0);
}

TEST(DeploymentTrims, P3d3LikeWithoutTheSpikeSettlesAtTheLowTrim) {
  Scenario sc = loadScenario(std::string(PDS_SOURCE_DIR) + "/config/p3d3_like.yaml");
  ASSERT_EQ(sc.effects.size(), 1u);
  sc.effects.clear();
  EXPECT_FALSE(Simulator(sc).run().summary.trim.high_trim);
}

TEST(DeploymentTrims, P3d3LikePitchSettlesAtTheHighTrimThroughItsInitialPitch) {
  const SimulationResult r = runConfig("p3d3_like_pitch.yaml");
  EXPECT_TRUE(r.summary.trim.high_trim);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 45.0);
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 55.0);
  // Its stage-1 pitch-down stalls above the unstable trim instead of reaching low alpha.
  double min_alpha = 1e9;
  for (const ModelSnapshot& s : r.samples) min_alpha = std::min(min_alpha, s.alpha_rad);
  EXPECT_GT(min_alpha / kDeg, 31.0);
}
