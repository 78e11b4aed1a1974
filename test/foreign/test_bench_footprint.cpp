// The bench's footprint (bench_footprint.hpp): the same drop flown twice is no footprint at all, and
// a larger effect moves its record farther (the fill delay, on the low drop of the inflation_lag case).
#include <gtest/gtest.h>

#include "../unit/temp_dir_support.hpp"
#include "bench_footprint.hpp"

namespace {
const std::filesystem::path kSource = PDS_SOURCE_DIR;

const pds_foreign::BenchCase& benchCase(const pds_foreign::Bench& b, const std::string& id) {
  for (const auto& c : b.cases)
    if (c.id == id) return c;
  throw std::runtime_error("no case " + id);
}

TEST(BenchFootprint, NoEffectMovesNothingAndTheModelErrorRemains) {
  pds::test::TempDir dir("footprint_null");
  const auto bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
  const auto base = pds::dynamics::loadScenario(kSource / "config/v132.yaml");
  for (const auto& f : pds_foreign::caseFootprint(bench, benchCase(bench, "null_effect"), base, dir.path())) {
    EXPECT_LT(f.footprint, 1e-20 * f.mismatch) << f.trim;
    EXPECT_GT(f.mismatch, 1.0) << f.trim << ": the foreign model differs from ours in form";
    EXPECT_EQ(f.settled_with_deg, f.settled_without_deg);
    EXPECT_TRUE(f.in_band) << f.trim;
  }
}

TEST(BenchFootprint, GrowsWithTheEffectsSize) {
  pds::test::TempDir dir("footprint_lag");
  const auto bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
  const auto base = pds::dynamics::loadScenario(kSource / "config/v132.yaml");
  pds_foreign::BenchCase c = benchCase(bench, "inflation_lag");
  double previous = 0.0;
  for (double delay_s : {0.2, 0.4, 0.8}) {
    c.effects["fill_delay_s"] = delay_s;
    const auto low = pds_foreign::caseFootprint(bench, c, base, dir.path() / std::to_string(delay_s)).front();
    EXPECT_GT(low.footprint, previous) << "fill delay " << delay_s << " s";
    previous = low.footprint;
  }
}
}  // namespace
