// The foreign truth model's physics (energy, free fall, a steady glide's force balance, its two
// stable trims), the bench's LOW/HIGH pairs, and pds's reader and reduction on its records.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../unit/temp_dir_support.hpp"
#include "foreign_bench.hpp"
#include "foreign_model.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace {
using namespace pds_foreign;
constexpr double kDeg = M_PI / 180.0;
const std::filesystem::path kBench = std::filesystem::path(PDS_SOURCE_DIR) / "test/foreign/bench.yaml";

// Cm about the confluence point from the canopy's own coefficients (the study's transfer).
double cmConf(const Params& p, double alpha) {
  const Coeffs k = canopyCoeffs(alpha);
  const double mu = p.rigging_deg * kDeg;
  return k.cm + p.line_length_m / p.chord_m * (k.cd * std::cos(alpha + mu) - k.cl * std::sin(alpha + mu));
}

TEST(ForeignModel, EnergyIsConservedWithoutAeroAndDamping) {
  Params p;
  p.aero = false;
  p.damping = false;  // no stages: no enclosed air taken up either
  Initial init;
  init.canopy_pitch_offset_deg = 8.0;  // the torsional riser starts loaded: the bodies swing
  const pds_foreign::Run run = simulate(p, init, 20.0, 50.0);
  const double e0 = energyJ(p, run.samples.front().y);
  // scale: the kinetic energy at release (the energy exchanged with gravity is of this order)
  const double scale = 0.5 * (p.vehicle_mass_kg + p.canopy_mass_kg) * (std::pow(init.v_horizontal_mps, 2) + std::pow(init.v_down_mps, 2));
  double worst = 0.0, swing = 0.0;
  for (const Sample& s : run.samples) {
    worst = std::max(worst, std::abs(energyJ(p, s.y) - e0));
    swing = std::max(swing, std::abs(s.y[4] - run.samples.front().y[4]));
  }
  EXPECT_GT(swing, 1.0 * kDeg) << "the loaded riser must make the lines swing, or the test tests nothing";
  EXPECT_LT(worst, 1e-6 * scale);
}

TEST(ForeignModel, FreeFallMatchesTheClosedForm) {
  Params p;
  p.aero = false;
  Initial init;
  const pds_foreign::Run run = simulate(p, init, 10.0, 50.0);
  for (const Sample& s : run.samples) {
    const double t = s.t - init.time_s;
    const double alt = init.alt_m - init.v_down_mps * t - 0.5 * p.gravity_mps2 * t * t;
    ASSERT_NEAR(-s.y[7], alt, 1e-5) << "at t = " << t;
    ASSERT_NEAR(s.y[6], init.v_horizontal_mps * t, 1e-5) << "at t = " << t;
    ASSERT_NEAR(s.az_body * std::cos(s.y[10]), 0.0, 1e-6) << "free fall: no specific force";
  }
}

TEST(ForeignModel, SteadyGlideBalancesLiftDragAndWeight) {
  const Bench bench = readBench(kBench);
  const BenchCase& c = bench.cases.front();  // null_effect
  ASSERT_EQ(c.id, "null_effect");
  for (const BenchDrop& d : c.drops) {
    Params p = dropParams(bench, c, d);
    p.wind_shear_per_s = 0.0;  // a steady glide needs a steady air mass
    const pds_foreign::Run run = simulate(p, dropInitial(d), bench.duration_s, bench.rate_hz);
    const Sample& s = run.samples.back();
    // Canopy and vehicle: lift and drag of the canopy, drag of the vehicle, whole weight (the
    // enclosed air's weight is carried by its buoyancy).
    const double rho = rhoUs1976(-s.y[1]), rhoV = rhoUs1976(-s.y[7]);
    const double ux = s.y[2] - p.wind0_mps, uz = s.y[3];
    const double V2 = ux * ux + uz * uz, gamma = std::atan2(-uz, ux);
    const Coeffs k = canopyCoeffs(s.canopy_alpha_rad);
    const double L = 0.5 * rho * V2 * s.area_m2 * k.cl;
    const double D = 0.5 * rho * V2 * s.area_m2 * k.cd + 0.5 * rhoV * V2 * p.vehicle_drag_area_m2;
    const double W = (p.vehicle_mass_kg + p.canopy_mass_kg) * p.gravity_mps2;
    // Steady glide (Etkin & Reid sec. 3.6): L = W cos(gamma), D = -W sin(gamma).
    EXPECT_NEAR(L / W, std::cos(gamma), 0.01) << d.trim;
    EXPECT_NEAR(D / W, -std::sin(gamma), 0.01) << d.trim;
    EXPECT_NEAR(std::atan2(D, L), -gamma, 0.5 * kDeg) << d.trim;
  }
}

// Knacke: the diameter grows linearly in time, so half-way through a fill from 0 to A the area is
// A/4 (a linear area ramp would give A/2); a stage that starts before the previous one has filled
// continues from the area reached, without a jump.
TEST(ForeignModel, KnackeFillGrowsTheDiameterLinearlyAndNeverJumps) {
  Params p;
  p.stages = {{0.0, 100.0, 2.0}, {1.5, 400.0, 2.0}};
  EXPECT_NEAR(areaAt(p, 1.0), 25.0, 1e-9);
  EXPECT_NEAR(areaAt(p, 1.5 - 1e-9), areaAt(p, 1.5 + 1e-9), 1e-6);
  EXPECT_NEAR(areaAt(p, 1.5), 56.25, 1e-9);
  EXPECT_NEAR(areaAt(p, 2.5), std::pow((7.5 + 20.0) / 2.0, 2), 1e-9);
  EXPECT_NEAR(areaAt(p, 10.0), 400.0, 1e-9);
}

TEST(ForeignModel, CanopyHasTwoStableTrimsLikeV132) {
  Params p;
  std::vector<std::pair<double, double>> zeros;  // alpha, slope
  for (double a = -10.0; a < 80.0; a += 0.05) {
    const double f0 = cmConf(p, a * kDeg), f1 = cmConf(p, (a + 0.05) * kDeg);
    if ((f0 > 0) != (f1 > 0)) zeros.push_back({a + 0.025, (f1 - f0) / 0.05});
  }
  ASSERT_EQ(zeros.size(), 3u);
  EXPECT_LT(zeros[0].second, 0.0);
  EXPECT_GT(zeros[1].second, 0.0);
  EXPECT_LT(zeros[2].second, 0.0);
  EXPECT_TRUE(zeros[0].first > 7.0 && zeros[0].first < 11.0) << zeros[0].first;
  EXPECT_TRUE(zeros[2].first > 44.0 && zeros[2].first < 51.0) << zeros[2].first;
}

// Every pair of the bench settles at its two trims, and pds's reader and reduction take every
// record: the reduced vehicle alpha of the last 10 s matches the truth's. (The reduced parafoil
// alpha assumes the vehicle hangs at exactly the hanging angle; in the foreign model the elastic
// riser lets the vehicle's own drag tilt it by up to 2.5 deg at the low trim's speed.)
TEST(ForeignBench, PairsSettleLowAndHighAndRecordsReadAndReduce) {
  const Bench bench = readBench(kBench);
  ASSERT_GE(bench.cases.size(), 10u);
  pds::test::TempDir dir("foreign_bench");
  for (const BenchCase& c : bench.cases) {
    const auto drops = generateCase(bench, c, dir.path());
    ASSERT_EQ(drops.size(), 2u);
    ASSERT_EQ(c.drops[0].trim, "low") << c.id;
    ASSERT_EQ(c.drops[1].trim, "high") << c.id;
    for (std::size_t i = 0; i < drops.size(); ++i) {
      EXPECT_TRUE(inTrimBand(c.drops[i].trim, drops[i].settled_alpha_deg))
          << drops[i].name << " settled at " << drops[i].settled_alpha_deg << " deg";
      const pds::replay::DropRecord rec = pds::replay::readDropRecord(dir.path() / drops[i].name);
      EXPECT_EQ(rec.size(), static_cast<std::size_t>(bench.duration_s * bench.rate_hz) + 1);
      EXPECT_TRUE(rec.missingOptionalColumns().empty()) << drops[i].name;
      pds::replay::FlightReductionOptions opt;
      opt.total_mass_kg = pds::replay::vehicleAndParafoilMass_kg(rec.meta);
      const pds::replay::FlightReduction red = pds::replay::reduceFlight(rec, opt);
      double sum = 0.0;
      int n = 0;
      for (std::size_t k = 0; k < red.size(); ++k) {
        if (red.time_s[k] < red.time_s.back() - 10.0 || !std::isfinite(red.alpha_vehicle_rad[k])) continue;
        sum += red.alpha_vehicle_rad[k];
        ++n;
      }
      ASSERT_GT(n, 400) << drops[i].name;
      if (c.effects.count("fads_wind_bias_mps")) continue;  // its recorded wind is wrong by design
      // pitch bias 0.25 deg, 0.12 deg noise, the wind's 0.12 m/s noise in gamma
      EXPECT_NEAR(sum / n / kDeg, drops[i].settled_vehicle_alpha_deg, 0.6) << drops[i].name;
    }
  }
}

// The misses made larger (bench_larger.yaml, doc/foreign_bench.md): every pair still has its two
// trims, the condition under which their sizes were chosen.
TEST(ForeignBench, LargerMissesKeepBothTrims) {
  const Bench bench = readBench(std::filesystem::path(PDS_SOURCE_DIR) / "test/foreign/bench_larger.yaml");
  ASSERT_GE(bench.cases.size(), 7u);
  pds::test::TempDir dir("foreign_bench_larger");
  for (const BenchCase& c : bench.cases) {
    const auto drops = generateCase(bench, c, dir.path());
    ASSERT_EQ(drops.size(), 2u);
    for (std::size_t i = 0; i < drops.size(); ++i)
      EXPECT_TRUE(inTrimBand(c.drops[i].trim, drops[i].settled_alpha_deg))
          << drops[i].name << " (" << c.drops[i].trim << ") settled at " << drops[i].settled_alpha_deg << " deg";
  }
}

}  // namespace
