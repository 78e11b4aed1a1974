// Effects that take a recorded flight's reduced quantities as inputs (effect.hpp, FlightInputs): with
// a flight bound they follow the flight, without one the model's own state.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/effect_registry.hpp"

using namespace pds::dynamics;

namespace {
constexpr double kDeg = M_PI / 180.0;

std::unique_ptr<Effect> windBias() {
  auto e = EffectRegistry::instance().create("wind_estimate_error");
  e->setParameter("bias_n_mps", 4.0);
  e->setParameter("bias_e_mps", -2.0);
  return e;
}

Eigen::Vector3d sensed(const Effect& e, double t_s, double model_vehicle_alpha_rad) {
  EffectContext ctx;
  ctx.t_s = t_s;
  ctx.vehicle_alpha_rad = model_vehicle_alpha_rad;
  Eigen::Vector3d wind(1.0, 0.5, 0.0);
  e.modifySensedWind(ctx, wind);
  return wind;
}

TEST(FlightDrivenEffects, WindBiasFollowsTheModelsAlphaWithoutAFlight) {
  const auto e = windBias();
  EXPECT_EQ(sensed(*e, 1.0, 80.0 * kDeg), Eigen::Vector3d(5.0, -1.5, 0.0));
  EXPECT_EQ(sensed(*e, 1.0, 60.0 * kDeg), Eigen::Vector3d(1.0, 0.5, 0.0));
}

TEST(FlightDrivenEffects, WindBiasFollowsTheFlightsAlphaWhenOneIsBound) {
  auto e = windBias();
  auto flight = std::make_shared<FlightInputs>();
  flight->vehicle_alpha_rad = {{0.0, 2.0, 2.2, 10.0}, {85.0 * kDeg, 75.0 * kDeg, 50.0 * kDeg, 30.0 * kDeg}};
  e->bindFlightInputs(flight);
  // The model has pitched over already (60 deg) while the flight is still above 70 deg: biased.
  EXPECT_EQ(sensed(*e, 1.0, 60.0 * kDeg), Eigen::Vector3d(5.0, -1.5, 0.0));
  // The model still above 70 deg, the flight below it: not biased.
  EXPECT_EQ(sensed(*e, 5.0, 80.0 * kDeg), Eigen::Vector3d(1.0, 0.5, 0.0));
  // Between samples the flight's alpha is interpolated: 75 -> 50 deg crosses 70 deg at 2.04 s.
  EXPECT_EQ(sensed(*e, 2.03, 0.0), Eigen::Vector3d(5.0, -1.5, 0.0));
  EXPECT_EQ(sensed(*e, 2.05, 0.0), Eigen::Vector3d(1.0, 0.5, 0.0));
}

TEST(FlightDrivenEffects, VehicleDragFollowsTheFlightsRelativeYaw) {
  auto e = EffectRegistry::instance().create("yaw_vehicle_drag");
  e->setParameter("gain", 2.0);
  auto flight = std::make_shared<FlightInputs>();
  flight->relative_yaw_rad = {{0.0, 4.0}, {0.0, 90.0 * kDeg}};
  e->bindFlightInputs(flight);
  EffectContext ctx;
  ctx.t_s = 2.0;                // the flight's relative yaw is 45 deg here
  ctx.relative_yaw_rad = 0.0;   // the model's is not
  double cda_m2 = 10.0;
  e->modifyVehicleDragArea(ctx, cda_m2);
  EXPECT_NEAR(cda_m2, 10.0 * (1.0 + 2.0 * 0.5), 1e-12);  // 1 + gain sin^2(45 deg)
}
}  // namespace
