// Fit metrics (src/pds_analysis/comparison/fit_metrics.hpp) and the residual vector's bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/comparison/fit_metrics.hpp"
#include "pds_common/input_error.hpp"

namespace pds::analysis {
namespace {

FitMetrics fit(const std::vector<double>& y, const std::vector<double>& yhat) {
  FitAccumulator a;
  for (std::size_t i = 0; i < y.size(); ++i) a.add(y[i], yhat[i] - y[i], static_cast<double>(i));
  return a.result();
}

std::vector<double> sine(double amplitude, double offset) {
  std::vector<double> v;
  for (int i = 0; i < 200; ++i) v.push_back(offset + amplitude * std::sin(0.1 * i));
  return v;
}

TEST(FitMetrics, PerfectModelIsHundredPercentAndTheilZero) {
  const auto y = sine(2.0, 1.0);
  const FitMetrics m = fit(y, y);
  EXPECT_EQ(m.n, y.size());
  EXPECT_DOUBLE_EQ(m.fit_percent, 100.0);
  EXPECT_DOUBLE_EQ(m.theil_u, 0.0);
  EXPECT_DOUBLE_EQ(m.rmse, 0.0);
}

TEST(FitMetrics, TheMeanAsModelFitsZeroPercent) {
  const auto y = sine(2.0, 1.0);
  double mean = 0.0;
  for (double v : y) mean += v / static_cast<double>(y.size());
  const FitMetrics m = fit(y, std::vector<double>(y.size(), mean));
  EXPECT_NEAR(m.fit_percent, 0.0, 1e-9);
}

TEST(FitMetrics, ZeroModelHasTheilOneAndMaxErrorWhereYPeaks) {
  const auto y = sine(2.0, 0.0);
  const FitMetrics m = fit(y, std::vector<double>(y.size(), 0.0));
  EXPECT_NEAR(m.theil_u, 1.0, 1e-12);
  std::size_t peak = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::abs(y[i]) > std::abs(y[peak])) peak = i;
  EXPECT_DOUBLE_EQ(m.max_error_t_s, static_cast<double>(peak));
  EXPECT_DOUBLE_EQ(m.max_abs_error, std::abs(y[peak]));
}

TEST(FitMetrics, OffsetModel) {
  const auto y = sine(1.0, 0.0);
  const auto yhat = sine(1.0, 0.5);
  const FitMetrics m = fit(y, yhat);
  EXPECT_NEAR(m.bias, 0.5, 1e-12);
  EXPECT_NEAR(m.rmse, 0.5, 1e-12);
  EXPECT_LT(m.fit_percent, 100.0);
  EXPECT_GT(m.fit_percent, 0.0);
}

TEST(Residual, AngleChannelsWrap) {
  EXPECT_NEAR(residual(Channel::kRelativeYaw, -M_PI + 0.1, M_PI - 0.1), 0.2, 1e-12);
  EXPECT_NEAR(residual(Channel::kVz, 3.0, 1.0), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(residual(Channel::kVz, NAN, 1.0)));
}

TEST(Weights, UnknownChannelOrNegativeWeightIsAnInputError) {
  CompareOptions o;
  EXPECT_THROW(setWeight(o, "pitchh", 1.0, "test"), pds::InputError);
  EXPECT_THROW(setWeight(o, "Vz", -1.0, "test"), pds::InputError);
  setWeight(o, "Vz", 7.0, "test");
  EXPECT_DOUBLE_EQ(o.weight[index(Channel::kVz)], 7.0);
}

}  // namespace
}  // namespace pds::analysis
