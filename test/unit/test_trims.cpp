// Cm about the confluence point and its zero crossings (the study's Figure 8).
#include <gtest/gtest.h>

#include <cmath>

#include "pds_aero/confluence_moment.hpp"

using namespace pds::aero;

namespace {
constexpr double kDeg = M_PI / 180.0;
AeroTable constantTable(double cl, double cd, double cm) {
  return AeroTable("const", PiecewiseLinearTable("CL", {-90 * kDeg, 120 * kDeg}, {cl, cl}),
                   PiecewiseLinearTable("CD", {-90 * kDeg, 120 * kDeg}, {cd, cd}),
                   PiecewiseLinearTable("CM", {-90 * kDeg, 120 * kDeg}, {cm, cm}), OutOfRangePolicy::kHold);
}
}  // namespace

TEST(ConfluenceMoment, ResultantAlongTheLinesIsTheTrim) {
  // With C_M = 0 the trim is where the aero resultant points along the lines:
  // tan(alpha + rigging) = C_D / C_L.
  const CanopyGeometry g{28.0, 11.8, 9.6 * kDeg};
  const AeroTable t = constantTable(0.8, 0.3, 0.0);
  const auto trims = findTrims(t, g, -20 * kDeg, 100 * kDeg);
  ASSERT_EQ(trims.size(), 1u);
  EXPECT_NEAR(trims[0].alpha_rad, std::atan2(0.3, 0.8) - 9.6 * kDeg, 1e-9);
  EXPECT_TRUE(trims[0].stable());
}

TEST(ConfluenceMoment, QuarterChordMomentShiftsTheTrimByTheLeverArm) {
  // C_M + (R/c)(C_D cos a - C_L sin a) = 0 with a = alpha + rigging: solved in closed form
  // as sqrt(CL^2+CD^2) sin(a - phi) = C_M c / R, phi = atan2(CD, CL).
  const CanopyGeometry g{28.0, 11.8, 9.6 * kDeg};
  const double cl = 0.7, cd = 0.25, cm = -0.05;
  const auto trims = findTrims(constantTable(cl, cd, cm), g, -20 * kDeg, 100 * kDeg);
  ASSERT_EQ(trims.size(), 1u);
  const double a = std::atan2(cd, cl) + std::asin(cm * g.chord_m / g.line_length_m / std::hypot(cl, cd));
  EXPECT_NEAR(trims[0].alpha_rad, a - g.rigging_angle_rad, 1e-9);
}

TEST(ConfluenceMoment, DefaultV132TableHasTwoStableTrimsAroundAnUnstableOne) {
  const AeroTable t = loadAeroTable(std::string(PDS_SOURCE_DIR) + "/config/v132_aero.yaml");
  const auto trims = findTrims(t, {28.0, 11.8, 9.6 * kDeg}, -20 * kDeg, 100 * kDeg);
  ASSERT_EQ(trims.size(), 3u);
  EXPECT_TRUE(trims[0].stable());
  EXPECT_NEAR(trims[0].alpha_rad / kDeg, 9.0, 1.0);
  EXPECT_FALSE(trims[1].stable());
  EXPECT_TRUE(trims[2].stable());
  EXPECT_NEAR(trims[2].alpha_rad / kDeg, 50.0, 3.0);
  EXPECT_GT(trims[1].alpha_rad, trims[0].alpha_rad);
  EXPECT_LT(trims[1].alpha_rad, trims[2].alpha_rad);
}
