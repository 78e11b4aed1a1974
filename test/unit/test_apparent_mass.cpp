// Lissaman & Brown's apparent mass (parafoil.apparent_mass_tensor): the hand-derived rates are the
// terms' time derivatives while the span opens, and with the steady Munk moment left in the table
// a steady glide settles where the model without the tensor does, though the deployment differs;
// the apparent_mass effect is k times the same tensor.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/apparent_mass.hpp"
#include "pds_dynamics/simulator.hpp"

using namespace pds::dynamics;

namespace {
Scenario v132() { return loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml"); }
}  // namespace

TEST(ApparentMass, RatesAreTheTermsDerivativesAsTheSpanOpens) {
  ParafoilParams p = v132().parafoil;
  p.arc_ratio = 0.12;  // every term's arc part non-zero
  const double rho = 0.7, rate = 120.0;  // m^2/s
  for (const double area : {20.0, 150.0, 400.0, 508.0}) {
    const double h = 1e-4;  // s
    const ApparentMass mid = lissamanBrownTensor(p, rho, area, rate);
    const ApparentMass lo = lissamanBrownTensor(p, rho, area - rate * h, rate), hi = lissamanBrownTensor(p, rho, area + rate * h, rate);
    for (int i = 0; i < 3; ++i) {
      const double dm = (hi.mass_kg[i] - lo.mass_kg[i]) / (2 * h), di = (hi.inertia_kgm2[i] - lo.inertia_kgm2[i]) / (2 * h);
      EXPECT_NEAR(mid.mass_rate_kgps[i], dm, 1e-6 * std::abs(dm) + 1e-9) << "area " << area << ", mass " << i;
      EXPECT_NEAR(mid.inertia_rate_kgm2ps[i], di, 1e-6 * std::abs(di) + 1e-9) << "area " << area << ", inertia " << i;
    }
  }
  // The open canopy (aspect ratio 3.6): the air moved normal to the chord far outweighs the air moved
  // along it, and the roll term, with the span cubed, the pitch term.
  const ApparentMass open = lissamanBrownTensor(p, rho, p.final_area_m2, 0.0);
  EXPECT_GT(open.mass_kg.z(), 10 * open.mass_kg.x());
  EXPECT_GT(open.inertia_kgm2.x(), 10 * open.inertia_kgm2.y());
  // Nothing before the canopy opens; with the switch off and no effect, the model takes none of it.
  EXPECT_EQ(lissamanBrownTensor(p, rho, 0.0, rate).mass_kg.norm(), 0.0);
  p.apparent_mass_tensor = false;
  EXPECT_EQ(apparentMassTensorScale(p, {}), 0.0);
  p.apparent_mass_tensor = true;
  EXPECT_EQ(apparentMassTensorScale(p, {}), 1.0);
}

TEST(ApparentMass, ASteadyGlideSettlesAtTheTablesTrimButTheDeploymentDiffers) {
  Scenario plain = v132(), tensor = v132();
  tensor.parafoil.apparent_mass_tensor = true;
  ASSERT_TRUE(tensor.parafoil.table_includes_munk_moment);
  const SimulationResult a = Simulator(plain).run(), b = Simulator(tensor).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const double deg = M_PI / 180.0;
  EXPECT_FALSE(b.summary.trim.high_trim);
  EXPECT_NEAR(b.summary.trim.settled_alpha_rad, a.summary.trim.settled_alpha_rad, 1e-3 * deg);
  double apart = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) apart = std::max(apart, std::abs(a.samples[i].alpha_rad - b.samples[i].alpha_rad));
  EXPECT_GT(apart, 1.0 * deg) << "the tensor changed nothing in the deployment";
  // The whole of Kirchhoff's moment keeps Munk's too: the steady glide moves off the table's trim.
  tensor.parafoil.table_includes_munk_moment = false;
  const SimulationResult c = Simulator(tensor).run();
  EXPECT_GT(std::abs(c.summary.trim.settled_alpha_rad - a.summary.trim.settled_alpha_rad), 1.0 * deg);
}

TEST(ApparentMass, TheEffectIsAScaleOnTheTensor) {
  Scenario on = v132(), effect = v132(), half = v132();
  on.parafoil.apparent_mass_tensor = true;
  effect.effects.push_back({"apparent_mass", {{"k", 1.0}}});
  half.effects.push_back({"apparent_mass", {{"k", 0.5}}});
  const SimulationResult a = Simulator(on).run(), b = Simulator(effect).run(), c = Simulator(half).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.samples.size(), c.samples.size());
  double apart = 0.0, half_apart = 0.0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    apart = std::max(apart, std::abs(a.samples[i].alpha_rad - b.samples[i].alpha_rad));
    half_apart = std::max(half_apart, std::abs(a.samples[i].alpha_rad - c.samples[i].alpha_rad));
    // Every term at half, sample by sample, where the tensor is not zero.
    if (c.samples[i].apparent_mass_kg.z() > 0.0) {
      const ParafoilParams& p = on.parafoil;
      const ApparentMass t = lissamanBrownTensor(p, c.samples[i].rho_kgpm3, c.samples[i].area_m2, 0.0);
      EXPECT_NEAR(c.samples[i].apparent_mass_kg.z(), 0.5 * t.mass_kg.z(), 1e-9 * t.mass_kg.z()) << "sample " << i;
    }
  }
  EXPECT_LT(apart, 1e-9) << "k = 1 is the tensor as parafoil.apparent_mass_tensor applies it";
  EXPECT_GT(half_apart, 1e-3) << "k = 0.5 flew as k = 1";
}
