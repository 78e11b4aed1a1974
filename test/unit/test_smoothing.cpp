// Savitzky-Golay smoothing derivative (src/pds_replay/smoothing_derivative.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "pds_replay/smoothing_derivative.hpp"

namespace pds::replay {
namespace {

constexpr double kSampleRate_hz = 50.0;
constexpr double kDt_s = 1.0 / kSampleRate_hz;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

std::vector<double> evenTimes(std::size_t n, double t0_s = 0.0) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = t0_s + static_cast<double>(i) * kDt_s;
  return t;
}

// Uneven sampling: 50 Hz nominal with each step jittered by up to +-40 %.
std::vector<double> jitteredTimes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  std::vector<double> t(n);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + kDt_s * jitter(rng);
  return t;
}

double rms(const std::vector<double>& a, const std::vector<double>& b, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(to - from));
}

TEST(Smoothing, QuadraticIsReproducedExactlyOnUnevenSamplesIncludingTheEnds) {
  const auto t = jitteredTimes(200, 7);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = 3.0 - 2.0 * t[i] + 0.75 * t[i] * t[i];
  const auto s = smoothAndDifferentiate(t, y);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(s.value[i], y[i], 1e-9) << "sample " << i;
    EXPECT_NEAR(s.derivative[i], -2.0 + 1.5 * t[i], 1e-8) << "sample " << i;
  }
}

TEST(Smoothing, CubicOrderReproducesACubic) {
  const auto t = evenTimes(100);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = t[i] * t[i] * t[i] - t[i];
  const auto s = smoothAndDifferentiate(t, y, kDefaultSmoothingWindow_s, 3);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(s.derivative[i], 3.0 * t[i] * t[i] - 1.0, 1e-8);
}

// sin(w t) sampled at 50 Hz with Gaussian noise (fixed seed). The 0.5 s window's slope error is
// bias ~ (w window)^2 / 40 = 1.5 % of w (period 4 s) plus noise ~ sigma / dt * sqrt(12 / N^3) with
// N = 25, about 1.4 sigma; a central difference has noise sigma / (sqrt(2) dt) = 35 sigma.
TEST(Smoothing, RecoversTheDerivativeOfANoisySineAndBeatsAFiniteDifference) {
  constexpr double kOmega_radps = 2.0 * kPi / 4.0;
  constexpr double kNoiseSigma = 0.01;
  // RMS slope error relative to the slope amplitude w: expected ~1.4 % (bias 1.5 % / sqrt 2 and
  // noise 1.4 sigma / w), against ~23 % for the central difference.
  constexpr double kTolerance = 0.025;
  const auto t = evenTimes(1000);
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, kNoiseSigma);
  std::vector<double> y(t.size()), truth(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    y[i] = std::sin(kOmega_radps * t[i]) + noise(rng);
    truth[i] = kOmega_radps * std::cos(kOmega_radps * t[i]);
  }
  std::vector<double> central(t.size(), kNaN);
  for (std::size_t i = 1; i + 1 < t.size(); ++i) central[i] = (y[i + 1] - y[i - 1]) / (t[i + 1] - t[i - 1]);

  const auto s = smoothAndDifferentiate(t, y);
  const double sg_error = rms(s.derivative, truth, 1, t.size() - 1) / kOmega_radps;
  const double fd_error = rms(central, truth, 1, t.size() - 1) / kOmega_radps;
  EXPECT_LT(sg_error, kTolerance);
  EXPECT_LT(sg_error * 5.0, fd_error) << "SG " << sg_error << " vs central difference " << fd_error;
  // The ends use shifted one-sided windows: worse than the interior, still far better than noise.
  constexpr std::size_t kEnd = 12;
  EXPECT_LT(rms(s.derivative, truth, 0, kEnd) / kOmega_radps, 3.0 * kTolerance);
  EXPECT_LT(rms(s.derivative, truth, t.size() - kEnd, t.size()) / kOmega_radps, 3.0 * kTolerance);
  RecordProperty("sg_relative_rms", std::to_string(sg_error));
  RecordProperty("central_difference_relative_rms", std::to_string(fd_error));
}

TEST(Smoothing, NoisySineOnUnevenSamples) {
  constexpr double kOmega_radps = 2.0 * kPi / 4.0;
  const auto t = jitteredTimes(1000, 99);
  std::mt19937 rng(4242);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> y(t.size()), truth(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    y[i] = std::sin(kOmega_radps * t[i]) + noise(rng);
    truth[i] = kOmega_radps * std::cos(kOmega_radps * t[i]);
  }
  const auto s = smoothAndDifferentiate(t, y);
  EXPECT_LT(rms(s.derivative, truth, 0, t.size()) / kOmega_radps, 0.05);
}

TEST(Smoothing, NaNSamplesAreSkippedAndStayNaN) {
  const auto t = evenTimes(100);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = 1.0 + 2.0 * t[i];
  for (const std::size_t gap : {0u, 1u, 40u, 41u, 42u, 99u}) y[gap] = kNaN;
  const auto s = smoothAndDifferentiate(t, y);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isnan(y[i])) {
      EXPECT_TRUE(std::isnan(s.value[i])) << i;
      EXPECT_TRUE(std::isnan(s.derivative[i])) << i;
    } else {
      EXPECT_NEAR(s.derivative[i], 2.0, 1e-9) << i;
      EXPECT_NEAR(s.value[i], y[i], 1e-9) << i;
    }
  }
}

TEST(Smoothing, TooFewValidSamplesGiveNaN) {
  const auto t = evenTimes(100);
  std::vector<double> y(t.size(), kNaN);
  // Three isolated valid samples, 1 s apart: no 0.5 s window holds order + 2 = 4 of them.
  y[10] = 1.0;
  y[60] = 2.0;
  y[99] = 3.0;
  const auto s = smoothAndDifferentiate(t, y);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_TRUE(std::isnan(s.derivative[i])) << i;
  // Four consecutive valid samples are just enough for a quadratic.
  for (std::size_t i = 80; i < 84; ++i) y[i] = static_cast<double>(i);
  const auto s4 = smoothAndDifferentiate(t, y);
  EXPECT_NEAR(s4.derivative[81], 1.0 / kDt_s, 1e-6);
}

TEST(Smoothing, RefusesBadArguments) {
  const auto t = evenTimes(10);
  const std::vector<double> y(10, 1.0);
  EXPECT_THROW(smoothAndDifferentiate(t, std::vector<double>(9, 1.0)), std::invalid_argument);
  EXPECT_THROW(smoothAndDifferentiate(t, y, 0.0), std::invalid_argument);
  EXPECT_THROW(smoothAndDifferentiate(t, y, 0.5, 0), std::invalid_argument);
  EXPECT_THROW(smoothAndDifferentiate(t, y, 0.5, kMaxSmoothingOrder + 1), std::invalid_argument);
  auto backwards = t;
  backwards[5] = backwards[4];
  EXPECT_THROW(smoothAndDifferentiate(backwards, y), std::invalid_argument);
}

TEST(Smoothing, EmptyInputGivesEmptyOutput) {
  const auto s = smoothAndDifferentiate({}, {});
  EXPECT_TRUE(s.value.empty());
  EXPECT_TRUE(s.derivative.empty());
}

}  // namespace
}  // namespace pds::replay

// catkin_add_gtest links GTest::gtest without gtest_main, so the test provides main itself.
