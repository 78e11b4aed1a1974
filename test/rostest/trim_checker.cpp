// The generic trim checker: launch any scenario, read the settled parafoil alpha from /pds/state
// and check it lies in the band the .test file gives (~min_alpha_deg, ~max_alpha_deg), settled
// (spread over ~settle_window_s at most ~max_spread_deg) and reached at the end of the full run.
// With ~swing_below_deg, the drop must also have swung below that alpha on its way (the study's
// P3D3: down past the low trim, then back up to the high one).
#include <algorithm>
#include <cmath>

#include "drop_listener.hpp"

namespace pds::rostest {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

TEST(TrimAlpha, SettledParafoilAlphaLiesInTheExpectedBand) {
  const double lo_deg = requiredParam<double>("min_alpha_deg");
  const double hi_deg = requiredParam<double>("max_alpha_deg");
  const double window_s = requiredParam<double>("settle_window_s");
  const double max_spread_deg = requiredParam<double>("max_spread_deg");
  const double timeout_s = requiredParam<double>("timeout_s");
  DropListener drop("/pds");
  ASSERT_TRUE(drop.waitForEnd(timeout_s));
  ASSERT_EQ(drop.finalStatus().state, "ended") << drop.finalStatus().ended_by;
  ASSERT_EQ(drop.finalStatus().ended_by, "duration") << "the drop must fly its whole duration to settle";
  const auto& states = drop.states();
  ASSERT_EQ(states.size(), drop.finalStatus().samples_published);

  const double t_end = states.back().t_s;
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (const auto& s : states) {
    if (s.t_s < t_end - window_s) continue;
    ASSERT_TRUE(std::isfinite(s.alpha_rad)) << "alpha at t = " << s.t_s;
    sum += s.alpha_rad * kRadToDeg;
    lo = std::min(lo, s.alpha_rad * kRadToDeg);
    hi = std::max(hi, s.alpha_rad * kRadToDeg);
    ++n;
  }
  ASSERT_GT(n, 1) << "no samples in the settling window";
  const double mean_deg = sum / n;
  EXPECT_GE(mean_deg, lo_deg) << "settled parafoil alpha over the last " << window_s << " s";
  EXPECT_LE(mean_deg, hi_deg) << "settled parafoil alpha over the last " << window_s << " s";
  EXPECT_LE(hi - lo, max_spread_deg) << "alpha still swings over the settling window (mean " << mean_deg << " deg)";
  ::testing::Test::RecordProperty("settled_alpha_deg", std::to_string(mean_deg));
  const ros::NodeHandle pnh("~");
  if (pnh.hasParam("swing_below_deg")) {
    const double below_deg = requiredParam<double>("swing_below_deg");
    double lowest_deg = 1e300;
    for (const auto& s : states) lowest_deg = std::min(lowest_deg, s.alpha_rad * kRadToDeg);
    EXPECT_LT(lowest_deg, below_deg) << "the drop never swung below " << below_deg << " deg on its way";
    ::testing::Test::RecordProperty("lowest_alpha_deg", std::to_string(lowest_deg));
  }
}

}  // namespace
}  // namespace pds::rostest
