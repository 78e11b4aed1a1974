// The vehicle yaw fit. First on a drop the model flew itself with a known weathercock and twist
// (self-consistency: the fit gives them back), then on the two sample records of an independent
// model (test/data/shared_records), whose vehicles swing by up to +-60 deg about the lines during
// deployment while the model as given, lines untwisted at release, stays within a few degrees. The
// joint fit of the two must lower the relative-yaw error on each of them (it could trade one for
// the other), with the weathercock determined to a fifth of its value, and with the fitted swing
// yaw_vehicle_drag must act in a free flight. Measured, not asserted (2026-12-24, doc/model.md):
// the relative-yaw RMS over 1-16 s falls 34.0 -> 23.8 deg and 25.1 -> 15.1 deg, the swing's period
// is 6.58 s against the flight's 6.35 s and 10.0 s against 8.06 s, and the trajectory cost without
// the relative yaw goes 85.8 -> 104.7 and 300.2 -> 290.6.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pds_analysis/comparison/record_scenario.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_analysis/identification/vehicle_yaw_fit.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_replay/drop_record.hpp"

using namespace pds;
namespace fs = std::filesystem;

TEST(OscillationPeriod, IsTheSinesPeriodAndIgnoresNoiseAfterTheSwing) {
  std::vector<double> t, v;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(0.01 * i);
    v.push_back(3.0 + std::sin(2.0 * M_PI * t.back() / 2.5 + 0.3));
  }
  EXPECT_NEAR(analysis::oscillationPeriod_s(t, v), 2.5, 0.01);
  // The swing dies and noise of 2 % of its size flickers about the mean.
  for (int i = 1000; i < 2000; ++i) {
    t.push_back(0.01 * i);
    v.push_back(3.0 + 0.02 * (i % 2 ? 1.0 : -1.0));
  }
  EXPECT_NEAR(analysis::oscillationPeriod_s(t, v), 2.5, 0.01);
  EXPECT_TRUE(std::isnan(analysis::oscillationPeriod_s({0.0, 1.0, 2.0}, {1.0, 2.0, 3.0})));
}

TEST(VehicleYawFit, RecoversTheWeathercockAndTwistOfTheModelsOwnDrop) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/p3d5_like.yaml");
  dynamics::Scenario truth = base;
  truth.vehicle.yaw_moment_m3_per_rad = 40.0;
  truth.vehicle.yaw_damping_m4 = 300.0;
  truth.initial.rel_yaw_rad = 60.0 * M_PI / 180.0;
  truth.initial.rel_yaw_rate_radps = 20.0 * M_PI / 180.0;
  truth.duration_s = 30.0;
  dynamics::Simulator sim(truth);
  const replay::DropRecord rec = analysis::recordFromSimulation(truth, sim.run());
  analysis::CompareOptions o;
  const analysis::FlightTarget target = analysis::prepareFlight(rec, o);
  const analysis::VehicleYawFit fit =
      analysis::fitVehicleYaw({{&target, analysis::scenarioForRecord(base, target.record, target.reduction)}}, {}, o);
  auto near = [](double got, double se, double want) {
    return std::abs(got - want) <= std::max(3.0 * se, 0.05 * std::abs(want));
  };
  EXPECT_TRUE(near(fit.yaw_moment_m3_per_rad, fit.yaw_moment_se, 40.0)) << fit.yaw_moment_m3_per_rad << " +- " << fit.yaw_moment_se;
  EXPECT_TRUE(near(fit.yaw_damping_m4, fit.yaw_damping_se, 300.0)) << fit.yaw_damping_m4 << " +- " << fit.yaw_damping_se;
  const analysis::VehicleYawFlightFit& f = fit.flights.front();
  EXPECT_TRUE(near(f.twist_deg, f.twist_se_deg, 60.0)) << f.twist_deg << " +- " << f.twist_se_deg;
  EXPECT_TRUE(near(f.twist_rate_dps, f.twist_rate_se_dps, 20.0)) << f.twist_rate_dps << " +- " << f.twist_rate_se_dps;
  EXPECT_LT(f.rms_after_deg, 0.1 * f.rms_before_deg);
}

TEST(VehicleYawFit, FollowsTheSwingOfAnIndependentModelsDrops) {
  // Each flight over the model that flies it to its own trim (config/p3d3_like.yaml has the drag
  // spike): the weathercock acts on the vehicle's air velocity, which the trim sets.
  analysis::CompareOptions o;
  std::vector<analysis::FlightTarget> targets;
  std::vector<analysis::VehicleYawFlight> flights;
  for (const char* name : {"p3d5_like", "p3d3_like"})
    targets.push_back(analysis::prepareFlight(replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / name), o));
  for (const auto& t : targets) {
    const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + t.name + ".yaml");
    flights.push_back({&t, analysis::scenarioForRecord(base, t.record, t.reduction)});
  }
  const analysis::VehicleYawFit fit = analysis::fitVehicleYaw(flights, {}, o);
  for (const analysis::VehicleYawFlightFit& f : fit.flights) EXPECT_LT(f.rms_after_deg, f.rms_before_deg) << f.name;
  EXPECT_LT(fit.yaw_moment_se, 0.2 * fit.yaw_moment_m3_per_rad) << fit.yaw_moment_m3_per_rad << " +- " << fit.yaw_moment_se;

  // With the fitted swing, yaw_vehicle_drag (which reads the model's own relative yaw when no
  // record is bound) changes a free flight's descent; with the lines untwisted it hardly does.
  const dynamics::Scenario& p3d5 = flights.front().scenario;
  dynamics::Scenario swinging = p3d5;
  swinging.vehicle.yaw_moment_m3_per_rad = fit.yaw_moment_m3_per_rad;
  swinging.vehicle.yaw_damping_m4 = fit.yaw_damping_m4;
  swinging.initial.rel_yaw_rad = fit.flights.front().twist_deg * M_PI / 180.0;
  swinging.initial.rel_yaw_rate_radps = fit.flights.front().twist_rate_dps * M_PI / 180.0;
  auto descentChange = [](dynamics::Scenario s) {
    s.duration_s = 16.0;
    const dynamics::SimulationResult without = dynamics::Simulator(s).run();
    s.effects.push_back({"yaw_vehicle_drag", {{"gain", 1.0}}});
    const dynamics::SimulationResult with = dynamics::Simulator(s).run();
    double sum = 0.0;
    for (std::size_t i = 0; i < without.samples.size(); ++i) {
      const double d = with.samples[i].vehicle_vel_ned.z() - without.samples[i].vehicle_vel_ned.z();
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(without.samples.size()));
  };
  const double untwisted = descentChange(p3d5), twisted = descentChange(swinging);
  EXPECT_GT(twisted, 10.0 * untwisted) << "descent rate change " << twisted << " m/s against " << untwisted;
}
