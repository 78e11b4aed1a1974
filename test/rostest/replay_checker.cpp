// A drop record replayed through pds_replay: /flight/state holds exactly the record's samples
// (time, altitude, velocity, attitude, and each optional column, NaN where the record has none),
// /flight/derived the study's reduction of them, /flight/record_meta the record's metadata.
#include <cmath>

#include "drop_listener.hpp"
#include "pds/DropRecordMeta.h"
#include "pds/FlightDerived.h"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace pds::rostest {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Equal within tol, or both NaN (not measured).
::testing::AssertionResult same(double expected, double actual, double tol) {
  if (std::isnan(expected) && std::isnan(actual)) return ::testing::AssertionSuccess();
  if (std::abs(expected - actual) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << ", got " << actual;
}
double column(const replay::Column& c, std::size_t i) { return c.empty() ? std::nan("") : c[i]; }

TEST(Replay, RecordReplaysWithTheSamplesItHolds) {
  const replay::DropRecord record = replay::readDropRecord(requiredParam<std::string>("record"));
  const double tol = requiredParam<double>("tolerance");
  DropListener drop("/flight");
  std::vector<pds::FlightDerived> derived;
  std::optional<pds::DropRecordMeta> meta;
  ros::Subscriber d = drop.nodeHandle().subscribe<pds::FlightDerived>(
      "derived", 0, [&](const pds::FlightDerived::ConstPtr& m) { derived.push_back(*m); });
  ros::Subscriber m = drop.nodeHandle().subscribe<pds::DropRecordMeta>(
      "record_meta", 1, [&](const pds::DropRecordMeta::ConstPtr& x) { meta = *x; });
  ASSERT_TRUE(drop.waitForEnd(requiredParam<double>("timeout_s")));
  ASSERT_TRUE(DropListener::spinUntil([&] { return derived.size() >= record.size() && meta; }, 10.0,
                                      "derived quantities and metadata"));
  EXPECT_EQ(drop.finalStatus().state, "ended");
  const auto& states = drop.states();
  ASSERT_EQ(states.size(), record.size());
  ASSERT_EQ(derived.size(), record.size());

  for (std::size_t i = 0; i < record.size(); ++i) {
    const pds::PdsState& s = states[i];
    SCOPED_TRACE("sample " + std::to_string(i) + " at t = " + std::to_string(record.time_s[i]));
    ASSERT_EQ(s.t_s, record.time_s[i]);
    ASSERT_TRUE(same(record.alt_m[i], -s.vehicle_pos_ned_m.z, tol));
    ASSERT_TRUE(same(record.vel_n_mps[i], s.vehicle_vel_ned_mps.x, tol));
    ASSERT_TRUE(same(record.vel_e_mps[i], s.vehicle_vel_ned_mps.y, tol));
    ASSERT_TRUE(same(record.vel_d_mps[i], s.vehicle_vel_ned_mps.z, tol));
    ASSERT_TRUE(same(record.roll_deg[i], s.vehicle_euler_rad.x * kRadToDeg, tol));
    ASSERT_TRUE(same(record.pitch_deg[i], s.vehicle_euler_rad.y * kRadToDeg, tol));
    ASSERT_TRUE(same(record.yaw_deg[i], s.vehicle_euler_rad.z * kRadToDeg, tol));
    ASSERT_TRUE(same(column(record.wind_n_mps, i), s.sensed_wind_ned_mps.x, tol));
    ASSERT_TRUE(same(column(record.wind_e_mps, i), s.sensed_wind_ned_mps.y, tol));
    ASSERT_TRUE(same(column(record.ax_mps2, i), s.vehicle_specific_force_frd_mps2.x, tol));
    ASSERT_TRUE(same(column(record.ay_mps2, i), s.vehicle_specific_force_frd_mps2.y, tol));
    ASSERT_TRUE(same(column(record.az_mps2, i), s.vehicle_specific_force_frd_mps2.z, tol));
    ASSERT_TRUE(same(column(record.p_dps, i), s.vehicle_rates_frd_radps.x * kRadToDeg, tol));
    ASSERT_TRUE(same(column(record.q_dps, i), s.vehicle_rates_frd_radps.y * kRadToDeg, tol));
    ASSERT_TRUE(same(column(record.r_dps, i), s.vehicle_rates_frd_radps.z * kRadToDeg, tol));
    ASSERT_TRUE(same(column(record.rho_kgpm3, i), s.rho_kgpm3, tol));
    EXPECT_TRUE(std::isnan(s.confluence_pos_ned_m.x)) << "the record cannot know the confluence point";
    ASSERT_EQ(derived[i].t_s, record.time_s[i]);
  }

  // The derived quantities are the study's reduction of the record.
  replay::FlightReductionOptions o;
  o.total_mass_kg = replay::vehicleAndParafoilMass_kg(record.meta);
  const replay::FlightReduction f = replay::reduceFlight(record, o);
  std::size_t finite_alpha = 0;
  for (std::size_t i = 0; i < record.size(); ++i) {
    SCOPED_TRACE("derived sample " + std::to_string(i));
    ASSERT_TRUE(same(f.gamma_rad[i], derived[i].gamma_rad, tol));
    ASSERT_TRUE(same(f.alpha_parafoil_rad[i], derived[i].parafoil_alpha_rad, tol));
    ASSERT_TRUE(same(f.alpha_vehicle_rad[i], derived[i].vehicle_alpha_rad, tol));
    ASSERT_TRUE(same(f.true_parafoil_pitch_rad[i], derived[i].true_parafoil_pitch_rad, tol));
    ASSERT_TRUE(same(f.alpha_parafoil_rad[i], states[i].alpha_rad, tol));
    if (std::isfinite(derived[i].parafoil_alpha_rad)) ++finite_alpha;
  }
  EXPECT_GT(finite_alpha, record.size() / 2) << "the reduction should define the parafoil alpha for most samples";

  ASSERT_TRUE(meta.has_value());
  EXPECT_EQ(meta->name, record.meta.name);
  ASSERT_EQ(meta->stages.size(), record.meta.stages.size());
  for (std::size_t k = 0; k < meta->stages.size(); ++k) {
    EXPECT_EQ(meta->stages[k].start_s, record.meta.stages[k].start_s);
    EXPECT_EQ(meta->stages[k].area_m2, record.meta.stages[k].area_m2);
  }
}

}  // namespace
}  // namespace pds::rostest
