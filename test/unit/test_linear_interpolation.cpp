// The one linear interpolation (src/pds_common/linear_interpolation.hpp): exact on a line, exact at
// the table's points, its end policies (held, NaN, a tolerance), angles the shorter way round,
// non-finite samples skipped. (Its precondition, x strictly increasing, is the table readers' to check.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "pds_common/linear_interpolation.hpp"

namespace pds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Uneven, dyadic abscissae: a line y = 3 x - 2 through them is exact in binary floating point.
const std::vector<double> kX{-1.0, 0.5, 2.0, 3.25};
std::vector<double> line(const std::vector<double>& x) {
  std::vector<double> y;
  for (double v : x) y.push_back(3.0 * v - 2.0);
  return y;
}

TEST(LinearInterpolation, ExactOnALineInsideTheTable) {
  const std::vector<double> y = line(kX);
  for (double q : {-0.75, 0.0, 0.625, 1.5, 2.5, 3.0})
    for (OutsideTable o : {OutsideTable::kHoldEnds, OutsideTable::kNaN})
      EXPECT_DOUBLE_EQ(interpolateLinear(kX, y, q, o), 3.0 * q - 2.0) << q;
}

TEST(LinearInterpolation, ExactAtTheTablePointsOfACurve) {
  const std::vector<double> y{1.0 / 3.0, 0.1, 7.7, -2.9};  // not a line: a wrong segment shows
  for (std::size_t i = 0; i < kX.size(); ++i) EXPECT_EQ(interpolateLinear(kX, y, kX[i], OutsideTable::kNaN), y[i]) << i;
  // Midway in the second segment: the mean of its ends.
  EXPECT_DOUBLE_EQ(interpolateLinear(kX, y, 1.25, OutsideTable::kNaN), 0.5 * (0.1 + 7.7));
}

TEST(LinearInterpolation, HeldOrNaNOutsideTheTable) {
  const std::vector<double> y = line(kX);
  EXPECT_EQ(interpolateLinear(kX, y, -5.0, OutsideTable::kHoldEnds), y.front());
  EXPECT_EQ(interpolateLinear(kX, y, 40.0, OutsideTable::kHoldEnds), y.back());
  EXPECT_TRUE(std::isnan(interpolateLinear(kX, y, -1.0 - 1e-9, OutsideTable::kNaN)));
  EXPECT_TRUE(std::isnan(interpolateLinear(kX, y, 3.25 + 1e-9, OutsideTable::kNaN)));
  for (OutsideTable o : {OutsideTable::kHoldEnds, OutsideTable::kNaN}) {
    EXPECT_TRUE(std::isnan(interpolateLinear(kX, y, kNaN, o)));
    EXPECT_TRUE(std::isnan(interpolateLinear({}, {}, 1.0, o)));
    EXPECT_EQ(interpolateLinear({2.0}, {5.0}, 2.0, o), 5.0);  // a one-point table at its point
  }
  EXPECT_EQ(interpolateLinear({2.0}, {5.0}, 9.0, OutsideTable::kHoldEnds), 5.0);
}

TEST(LinearInterpolation, AscendingQueriesAgreeWithSingleLookupsAndKeepTheTolerance) {
  const std::vector<double> y{0.3, -1.1, 4.0, 2.5};
  std::vector<double> q;
  for (double v = -1.0; v <= 3.25; v += 0.0625) q.push_back(v + 0.01);  // never on a table point
  q.pop_back();
  std::vector<double> out;
  interpolateAscending(kX, y, q, 0.0, 0.0, out);
  ASSERT_EQ(out.size(), q.size());
  for (std::size_t k = 0; k < q.size(); ++k)
    EXPECT_NEAR(out[k], interpolateLinear(kX, y, q[k], OutsideTable::kNaN), 1e-12) << q[k];
  interpolateAscending(kX, y, {-1.0 - 2e-6, -1.0 - 5e-7, 3.25 + 5e-7, 3.25 + 2e-6}, 1e-6, 0.0, out);
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_EQ(out[1], y.front());
  EXPECT_EQ(out[2], y.back());
  EXPECT_TRUE(std::isnan(out[3]));
}

TEST(LinearInterpolation, AscendingTakesTheSegmentEndingAtAnInteriorPoint) {
  // At x[1] the segment [x[0], x[1]] is used: a NaN y[0] reaches x[1], a NaN y[2] does not.
  std::vector<double> out;
  interpolateAscending(kX, {kNaN, 1.0, 2.0, 3.0}, {0.5}, 0.0, 0.0, out);
  EXPECT_TRUE(std::isnan(out[0]));
  interpolateAscending(kX, {0.0, 1.0, kNaN, 3.0}, {0.5}, 0.0, 0.0, out);
  EXPECT_EQ(out[0], 1.0);
}

TEST(LinearInterpolation, AnglesGoTheShorterWayRound) {
  std::vector<double> out;
  interpolateAscending({0.0, 1.0}, {170.0, -170.0}, {0.25, 0.5}, 0.0, 360.0, out);
  EXPECT_DOUBLE_EQ(out[0], 175.0);
  EXPECT_DOUBLE_EQ(out[1], 180.0);  // not 0, the long way
  EXPECT_DOUBLE_EQ(interpolateFinite({0.0, 1.0}, {-3.0, 3.0}, 0.5, 2.0 * M_PI), -3.0 + 0.5 * (6.0 - 2.0 * M_PI));
}

TEST(LinearInterpolation, FiniteSkipsNonFiniteSamples) {
  const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> y{0.0, kNaN, INFINITY, 3.0, kNaN};  // the line y = x where finite
  EXPECT_DOUBLE_EQ(interpolateFinite(x, y, 1.5, 0.0), 1.5);
  EXPECT_DOUBLE_EQ(interpolateFinite(x, y, 2.0, 0.0), 2.0);  // a non-finite sample at the query is skipped too
  EXPECT_EQ(interpolateFinite(x, y, 3.0, 0.0), 3.0);          // a finite one is used as is
  EXPECT_TRUE(std::isnan(interpolateFinite(x, y, 3.5, 0.0)));  // nothing finite after
  EXPECT_TRUE(std::isnan(interpolateFinite(x, y, -0.5, 0.0)));  // nothing before
  EXPECT_TRUE(std::isnan(interpolateFinite(x, y, kNaN, 0.0)));
}

}  // namespace
}  // namespace pds
