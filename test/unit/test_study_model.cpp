// The study model (config/v132_study.yaml: one table, both corrections, and the air the canopy moves:
// the enclosed air's momentum and a scale on Lissaman and Brown's tensor) on the two drops, each
// with its own initial state and stage start times, and the model's areas and inflation times:
// P3D5 settles at the low trim in the study's band; P3D3 swings below the low trim in stage 1 and
// back past the unstable trim in stage 2, and settles at the high one in the study's band ("the
// vehicle had enough momentum to swing back up past the 9 deg trim point"; "near 49-50 deg").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pds_analysis/report/run_summary.hpp"
#include "pds_dynamics/apparent_mass.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_dynamics/simulator.hpp"

using namespace pds;
using namespace pds::dynamics;

namespace {
constexpr double kDeg = M_PI / 180.0;

Scenario config(const std::string& name) { return loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + name); }

// The table's stable trims, lowest first, and its unstable one between them.
struct TableTrims {
  double low_rad = NAN, unstable_rad = NAN, high_rad = NAN;
};
TableTrims tableTrims(const Scenario& sc) {
  TableTrims t;
  for (const aero::Trim& x : analysis::tableTrims(sc)) {
    if (x.stable() && std::isnan(t.low_rad)) t.low_rad = x.alpha_rad;
    else if (!x.stable() && !std::isnan(t.low_rad) && std::isnan(t.unstable_rad)) t.unstable_rad = x.alpha_rad;
    else if (x.stable() && !std::isnan(t.unstable_rad)) t.high_rad = x.alpha_rad;
  }
  return t;
}

// Lowest and highest parafoil alpha while stage `stage` (0-based) is in progress.
std::pair<double, double> alphaRangeInStage(const SimulationResult& r, int stage) {
  double lo = INFINITY, hi = -INFINITY;
  for (const ModelSnapshot& s : r.samples)
    if (s.stage == stage) {
      lo = std::min(lo, s.alpha_rad);
      hi = std::max(hi, s.alpha_rad);
    }
  return {lo, hi};
}
}  // namespace

TEST(StudyModel, OneModelForBothDrops) {
  // The drops change only what a drop is: the model (table, corrections, physics) is the same.
  const Scenario p5 = config("p3d5_study.yaml"), p3 = config("p3d3_study.yaml");
  EXPECT_EQ(p5.effects.size(), 3u);  // the two corrections and the scale on the apparent-mass tensor
  ASSERT_EQ(p5.effects.size(), p3.effects.size());
  for (std::size_t i = 0; i < p5.effects.size(); ++i) {
    EXPECT_EQ(p5.effects[i].id, p3.effects[i].id);
    EXPECT_EQ(p5.effects[i].params, p3.effects[i].params);
  }
  EXPECT_EQ(p5.aero.entries().size(), p3.aero.entries().size());
  for (const auto& e : p5.aero.entries()) EXPECT_EQ(p5.aero.value(e), p3.aero.value(e)) << e.name;
  ASSERT_EQ(p5.schedule.stages.size(), p3.schedule.stages.size());
  for (std::size_t k = 0; k < p5.schedule.stages.size(); ++k) {
    EXPECT_EQ(p5.schedule.stages[k].area_m2, p3.schedule.stages[k].area_m2) << k;
    EXPECT_EQ(p5.schedule.stages[k].inflate_s, p3.schedule.stages[k].inflate_s) << k;
  }
  EXPECT_EQ(p5.derivatives.Cm_q, p3.derivatives.Cm_q);
  EXPECT_EQ(p5.parafoil.enclosed_volume_per_area_m, p3.parafoil.enclosed_volume_per_area_m);
}

TEST(StudyModel, CarriesTheAirTheCanopyMoves) {
  // Issue 16: the enclosed air's momentum and the apparent-mass tensor are in the study model.
  for (const char* drop : {"p3d5_study.yaml", "p3d3_study.yaml"}) {
    SCOPED_TRACE(drop);
    const Scenario sc = config(drop);
    EXPECT_TRUE(sc.parafoil.enclosed_air_momentum);
    const double k = apparentMassTensorScale(sc.parafoil, createEffects(sc.effects, sc.source));
    EXPECT_GT(k, 0.0);
    EXPECT_LE(k, 1.0);
  }
}

TEST(StudyModel, P3d5SettlesAtTheLowTrimInTheStudysBand) {
  const Scenario sc = config("p3d5_study.yaml");
  const SimulationResult r = Simulator(sc).run();
  EXPECT_FALSE(r.summary.trim.high_trim);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 8.5);  // the study: "near 8.5-9 deg"
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 9.0);
  EXPECT_LT(r.summary.trim.alpha_spread_rad / kDeg, 1.0);
  // Its stage-2 drag spike lifts it, but not past the unstable trim.
  const TableTrims t = tableTrims(sc);
  EXPECT_LT(alphaRangeInStage(r, 1).second, t.unstable_rad);
}

TEST(StudyModel, P3d3SwingsBelowTheLowTrimAndBackUpToTheHighTrim) {
  const Scenario sc = config("p3d3_study.yaml");
  const SimulationResult r = Simulator(sc).run();
  const TableTrims t = tableTrims(sc);
  ASSERT_FALSE(std::isnan(t.high_rad)) << "the table lost its high trim";
  EXPECT_LT(alphaRangeInStage(r, 0).first, t.low_rad);       // stage 1: down past the low trim
  EXPECT_GT(alphaRangeInStage(r, 1).second, t.unstable_rad);  // stage 2: back up past the unstable one
  EXPECT_TRUE(r.summary.trim.high_trim);
  EXPECT_NEAR(r.summary.trim.settled_alpha_rad, t.high_rad, 0.5 * kDeg);
  EXPECT_GE(r.summary.trim.settled_alpha_rad / kDeg, 49.0);  // the study: "near 49-50 deg"
  EXPECT_LE(r.summary.trim.settled_alpha_rad / kDeg, 50.0);
  EXPECT_LT(r.summary.trim.alpha_spread_rad / kDeg, 1.0);
}
