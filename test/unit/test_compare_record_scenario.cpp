// The scenario of a recorded drop (src/pds_analysis/comparison/record_scenario.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "compare_test_support.hpp"
#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_common/input_error.hpp"

namespace pds::analysis {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// The CSV holds 6-9 significant digits; the initial state must come back to that precision.
constexpr double kStateTolerance = 1e-4;

TEST(RecordScenario, ReproducesTheInitialStateOfASimulatedRecord) {
  test::TempDir dir("rs_initial");
  dynamics::Scenario truth = dynamics::loadScenario(test::configPath("p3d5_like.yaml"));
  truth.duration_s = 5.0;
  truth.initial.body_rates_radps = {0.01, -0.02, 0.03};
  const replay::DropRecord rec = test::simulatedRecord(truth, dir.path(), "truth");
  const dynamics::Scenario base = dynamics::loadScenario(test::configPath("v132.yaml"));
  const dynamics::Scenario s = scenarioForRecord(base, rec);

  EXPECT_DOUBLE_EQ(s.release_time_s, truth.release_time_s);
  EXPECT_NEAR(s.initial.alt_m, truth.initial.alt_m, 1e-2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.initial.vel_ned_mps[k], truth.initial.vel_ned_mps[k], kStateTolerance);
    EXPECT_NEAR(s.initial.body_rates_radps[k], truth.initial.body_rates_radps[k], kStateTolerance);
  }
  EXPECT_NEAR(s.initial.roll_rad, truth.initial.roll_rad, kStateTolerance);
  EXPECT_NEAR(s.initial.pitch_rad, truth.initial.pitch_rad, kStateTolerance);
  EXPECT_NEAR(s.initial.yaw_rad, truth.initial.yaw_rad, kStateTolerance);
  EXPECT_NEAR(s.duration_s, rec.time_s.back() - truth.release_time_s, 1e-9);
  EXPECT_EQ(s.name, rec.meta.name);
  // The measured stage starts, time-triggered.
  ASSERT_EQ(s.schedule.stages.size(), truth.schedule.stages.size());
  for (std::size_t i = 0; i < s.schedule.stages.size(); ++i)
    EXPECT_NEAR(s.schedule.stages[i].start_s, truth.schedule.stages[i].start_s, 1e-6);
  // The steady wind of the truth is what the sensed wind reports where alpha is low.
  EXPECT_NEAR(s.wind.steady_n_mps, truth.wind.steady_n_mps, 1e-3);
  EXPECT_NEAR(s.wind.steady_e_mps, truth.wind.steady_e_mps, 1e-3);
  EXPECT_EQ(s.atmosphere.model, dynamics::AtmosphereSpec::Model::kTable);
}

TEST(RecordScenario, MetadataOverridesTheBase) {
  test::TempDir dir("rs_meta");
  dynamics::Scenario truth = dynamics::loadScenario(test::configPath("v132.yaml"));
  truth.duration_s = 2.0;
  truth.vehicle.mass_kg = 6800.0;
  truth.parafoil.line_length_m = 26.0;
  truth.parafoil.rigging_angle_rad = 8.0 * kDegToRad;
  const replay::DropRecord rec = test::simulatedRecord(truth, dir.path(), "meta");
  const dynamics::Scenario s = scenarioForRecord(dynamics::loadScenario(test::configPath("v132.yaml")), rec);
  EXPECT_DOUBLE_EQ(s.vehicle.mass_kg, 6800.0);
  EXPECT_DOUBLE_EQ(s.parafoil.line_length_m, 26.0);
  EXPECT_NEAR(s.parafoil.rigging_angle_rad, 8.0 * kDegToRad, 1e-9);
}

// A record cannot tell the lines' twist at release: the base scenario's stays, not zero.
TEST(RecordScenario, KeepsTheBasesLineStateAtRelease) {
  test::TempDir dir("rs_lines");
  dynamics::Scenario truth = dynamics::loadScenario(test::configPath("v132.yaml"));
  truth.duration_s = 2.0;
  const replay::DropRecord rec = test::simulatedRecord(truth, dir.path(), "lines");
  dynamics::Scenario base = dynamics::loadScenario(test::configPath("v132.yaml"));
  base.initial.rel_yaw_rad = 25.0 * kDegToRad;
  base.initial.rel_yaw_rate_radps = 10.0 * kDegToRad;
  base.initial.rel_pitch_rad = 3.0 * kDegToRad;
  base.lines.stiffness_n_per_m = 2.0e5;
  base.initial.line_stretch_rate_mps = 1.5;
  const dynamics::Scenario s = scenarioForRecord(base, rec);
  EXPECT_DOUBLE_EQ(s.initial.rel_yaw_rad, base.initial.rel_yaw_rad);
  EXPECT_DOUBLE_EQ(s.initial.rel_yaw_rate_radps, base.initial.rel_yaw_rate_radps);
  EXPECT_DOUBLE_EQ(s.initial.rel_pitch_rad, base.initial.rel_pitch_rad);
  EXPECT_DOUBLE_EQ(s.initial.line_stretch_rate_mps, base.initial.line_stretch_rate_mps);
}

replay::DropRecord twoSampleRecord(double yaw0_deg, double yaw1_deg) {
  replay::DropRecord r;
  r.time_s = {10.0, 10.2};
  r.alt_m = {1000.0, 990.0};
  r.vel_n_mps = {1.0, 3.0};
  r.vel_e_mps = {0.0, 0.0};
  r.vel_d_mps = {50.0, 50.0};
  r.roll_deg = {0.0, 0.0};
  r.pitch_deg = {2.0, 4.0};
  r.yaw_deg = {yaw0_deg, yaw1_deg};
  return r;
}

TEST(RecordScenario, InterpolatesBetweenSamplesAndUnwrapsYaw) {
  const dynamics::InitialConditions ic = initialConditionsAt(twoSampleRecord(179.0, -179.0), 10.1);
  EXPECT_NEAR(ic.alt_m, 995.0, 1e-9);
  EXPECT_NEAR(ic.vel_ned_mps.x(), 2.0, 1e-9);
  EXPECT_NEAR(ic.pitch_rad, 3.0 * kDegToRad, 1e-12);
  // Halfway between 179 and -179 deg is 180 deg, not 0.
  EXPECT_NEAR(std::abs(ic.yaw_rad), M_PI, 1e-9);
  EXPECT_TRUE(ic.body_rates_radps.isZero());  // no rate columns
}

TEST(RecordScenario, MissingSamplesAreBridgedByTheNearestFiniteOnes) {
  replay::DropRecord r = twoSampleRecord(10.0, 20.0);
  r.time_s = {10.0, 10.1, 10.2};
  r.alt_m = {1000.0, NAN, 990.0};
  for (auto* c : {&r.vel_n_mps, &r.vel_e_mps, &r.vel_d_mps, &r.roll_deg, &r.pitch_deg, &r.yaw_deg})
    c->insert(c->begin() + 1, (*c)[0]);
  EXPECT_NEAR(initialConditionsAt(r, 10.1).alt_m, 995.0, 1e-9);
}

TEST(RecordScenario, ReleaseOutsideTheRecordIsAnInputError) {
  const replay::DropRecord r = twoSampleRecord(0.0, 0.0);
  EXPECT_THROW(initialConditionsAt(r, 9.9), InputError);
  EXPECT_THROW(initialConditionsAt(r, 10.3), InputError);
  try {
    initialConditionsAt(r, 11.0);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("release_time_s"), std::string::npos) << e.what();
  }
}

TEST(RecordScenario, WindIsTheMedianWhereTheFadsIsReliable) {
  replay::DropRecord r;
  replay::FlightReduction red;
  for (int i = 0; i < 5; ++i) r.time_s.push_back(i);
  r.wind_n_mps = {1.0, 2.0, 3.0, 50.0, 60.0};
  r.wind_e_mps = {-1.0, -2.0, -3.0, 50.0, 60.0};
  red.alpha_vehicle_rad = {0.1, 0.1, 0.1, 1.0, 1.0};
  red.wind_unreliable = {false, false, false, true, true};
  red.time_s = r.time_s;
  double n = 0, e = 0;
  std::size_t used = 0;
  ASSERT_TRUE(steadyWindFromRecord(r, red, true, n, e, used));
  EXPECT_EQ(used, 3u);
  EXPECT_DOUBLE_EQ(n, 2.0);
  EXPECT_DOUBLE_EQ(e, -2.0);
  ASSERT_TRUE(steadyWindFromRecord(r, red, false, n, e, used));
  EXPECT_DOUBLE_EQ(n, 3.0);
}

}  // namespace
}  // namespace pds::analysis
