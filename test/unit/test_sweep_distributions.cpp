// Monte Carlo draws: the right moments, and sample i's values a function of (seed, i) alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/distributions.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"

using namespace pds::sweep;

namespace {
struct Moments {
  double mean = 0.0, sd = 0.0, lo = 1e300, hi = -1e300;
};
Moments moments(const Distribution& d, std::uint64_t seed, int n, bool log_space = false) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    SampleStream s(seed, static_cast<std::uint64_t>(i));
    const double x = d.sample(s);
    v.push_back(log_space ? std::log(x) : x);
  }
  Moments m;
  for (double x : v) {
    m.mean += x / n;
    m.lo = std::min(m.lo, x);
    m.hi = std::max(m.hi, x);
  }
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean) / (n - 1);
  m.sd = std::sqrt(m.sd);
  return m;
}
constexpr int kN = 20000;
}  // namespace

TEST(SweepDistributions, NormalHasItsMeanAndSigma) {
  const Moments m = moments({Distribution::Kind::kNormal, 2.5, 5.0}, 42, kN);
  EXPECT_NEAR(m.mean, 2.5, 4 * 5.0 / std::sqrt(kN));
  EXPECT_NEAR(m.sd, 5.0, 4 * 5.0 / std::sqrt(2.0 * kN));
  EXPECT_LT(m.lo, 2.5 - 3 * 5.0);  // tails are there: about 27 of 20000 beyond 3 sigma each side
  EXPECT_GT(m.hi, 2.5 + 3 * 5.0);
}

TEST(SweepDistributions, UniformStaysInsideAndIsFlat) {
  const Moments m = moments({Distribution::Kind::kUniform, 0.7, 0.85}, 3, kN);
  EXPECT_GT(m.lo, 0.7);
  EXPECT_LT(m.hi, 0.85);
  EXPECT_NEAR(m.mean, 0.775, 4 * 0.15 / std::sqrt(12.0 * kN));
  EXPECT_NEAR(m.sd, 0.15 / std::sqrt(12.0), 0.002);
}

TEST(SweepDistributions, LognormalIsNormalInLogSpace) {
  const Moments m = moments({Distribution::Kind::kLognormal, -0.51, 0.15}, 9, kN, true);
  EXPECT_NEAR(m.mean, -0.51, 4 * 0.15 / std::sqrt(kN));
  EXPECT_NEAR(m.sd, 0.15, 4 * 0.15 / std::sqrt(2.0 * kN));
}

TEST(SweepDistributions, UniformDrawsNeverReachZeroOrOne) {
  SampleStream s(0, 0);
  for (int i = 0; i < 100000; ++i) {
    const double u = s.uniformOpen01();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(SweepDistributions, StreamsDependOnSeedAndIndexOnly) {
  SampleStream a(42, 7), b(42, 7), c(42, 8), d(43, 7);
  const double xa = a.standardNormal();
  EXPECT_EQ(xa, b.standardNormal());
  EXPECT_NE(xa, c.standardNormal());
  EXPECT_NE(xa, d.standardNormal());
}

TEST(SweepDistributions, ASamplesValuesDoNotDependOnHowManySamplesThereAre) {
  const pds::dynamics::Scenario sc =
      pds::dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  auto mc = [&](int samples) {
    return parseStudy("format: pds-study/1\nmonte_carlo:\n  samples: " + std::to_string(samples) +
                          "\n  seed: 42\n  parameters:\n"
                          "    initial.pitch_deg: {distribution: normal, mean: 2.5, sigma: 5}\n"
                          "    aero.CL@10deg: {distribution: uniform, low: 0.7, high: 0.85}\n",
                      "mc.yaml", sc);
  };
  const Study small = mc(10), big = mc(1000);
  for (long i : {0L, 5L, 9L}) EXPECT_EQ(runSpec(small, i).values, runSpec(big, i).values);
  EXPECT_NE(runSpec(big, 0).values, runSpec(big, 1).values);
}
