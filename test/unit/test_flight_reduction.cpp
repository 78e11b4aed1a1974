// Flight-data reduction (src/pds_replay/flight_reduction.hpp), parafoil attitude and S'.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "pds_common/us1976_atmosphere.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"
#include "pds_replay/parafoil_attitude.hpp"
#include "pds_staging/stage_schedule.hpp"

namespace pds::replay {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDt_s = 0.02;  // 50 Hz
constexpr double kMass_kg = 7550.0;
constexpr double kArea_m2 = 400.0;
constexpr double kRho_kgpm3 = 0.9;
constexpr double kG_mps2 = 9.80665;
constexpr double kVehicleDragArea_m2 = 14.0;
constexpr double kRigging_deg = 9.6;
constexpr double kHanging_deg = 5.0;
constexpr double kAngleTolerance_rad = 1e-12;

DropRecordMeta steadyMeta() {
  DropRecordMeta m;
  m.name = "synthetic";
  m.gravity_mps2 = kG_mps2;
  m.vehicle_mass_kg = 7250.0;
  m.vehicle_inertia_kgm2 = {9500.0, 42000.0, 45000.0};
  m.vehicle_drag_area_m2 = kVehicleDragArea_m2;
  m.confluence_to_cg_m = 3.2;
  m.parafoil_mass_kg = 300.0;
  m.final_area_m2 = kArea_m2;
  m.span_m = 43.0;
  m.chord_m = 11.8;
  m.line_length_m = 28.0;
  m.rigging_angle_deg = kRigging_deg;
  m.hanging_angle_deg = kHanging_deg;
  m.stages = {{-10.0, kArea_m2, 0.0}};  // fully open before the record starts
  return m;
}

// A flight whose air-relative path follows gamma(t), V(t) at a fixed heading, in a constant wind.
struct Trajectory {
  double gamma0_rad, gamma_rate_radps, v0_mps, accel_mps2, heading_rad, wind_n_mps, wind_e_mps, pitch_deg;
  double gamma(double t) const { return gamma0_rad + gamma_rate_radps * t; }
  double speed(double t) const { return v0_mps + accel_mps2 * t; }
};

DropRecord recordOf(const Trajectory& k, std::size_t samples, bool with_wind = true, bool with_rho = true) {
  DropRecord r;
  r.meta = steadyMeta();
  double alt_m = 3000.0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) * kDt_s;
    const double v = k.speed(t), g = k.gamma(t);
    const double vh = v * std::cos(g), vz = v * std::sin(g);
    r.time_s.push_back(t);
    r.alt_m.push_back(alt_m);
    alt_m += vz * kDt_s;
    r.vel_n_mps.push_back(vh * std::cos(k.heading_rad) + k.wind_n_mps);
    r.vel_e_mps.push_back(vh * std::sin(k.heading_rad) + k.wind_e_mps);
    r.vel_d_mps.push_back(-vz);
    r.roll_deg.push_back(0.0);
    r.pitch_deg.push_back(k.pitch_deg);
    r.yaw_deg.push_back(k.heading_rad / kRadPerDeg);
    if (with_wind) {
      r.wind_n_mps.push_back(k.wind_n_mps);
      r.wind_e_mps.push_back(k.wind_e_mps);
    }
    if (with_rho) r.rho_kgpm3.push_back(kRho_kgpm3);
  }
  return r;
}

FlightReductionOptions options() {
  FlightReductionOptions o;
  o.total_mass_kg = kMass_kg;
  return o;
}

FlightReductionOptions optionsWith(ParafoilPitchSource pitch) {
  FlightReductionOptions o = options();
  o.parafoil_pitch = pitch;
  return o;
}

const Trajectory kSteadyGlide{-20.0 * kRadPerDeg, 0.0, 30.0, 0.0, 45.0 * kRadPerDeg, 3.0, -2.0, 5.0};

TEST(FlightReduction, SteadyGlideGivesTheStudysSteadyStateCoefficients) {
  const DropRecord r = recordOf(kSteadyGlide, 500);
  const FlightReduction f = reduceFlight(r, options());
  ASSERT_EQ(f.size(), r.size());
  const double gamma = kSteadyGlide.gamma0_rad, v = kSteadyGlide.v0_mps;
  const double q_pa = 0.5 * kRho_kgpm3 * v * v;
  const double weight_n = kMass_kg * kG_mps2;
  // Study, steady state: C_L = W cos(gamma) / (q S), C_D = W sin(-gamma) / (q S) with gamma < 0.
  const double cl = weight_n * std::cos(gamma) / (q_pa * kArea_m2);
  const double cd_system = weight_n * std::sin(-gamma) / (q_pa * kArea_m2);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(f.gamma_rad[i], gamma, 1e-12);
    EXPECT_NEAR(f.V_r_mps[i], v, 1e-11);
    EXPECT_NEAR(f.Vh_mps[i], v * std::cos(gamma), 1e-11);
    EXPECT_NEAR(f.Vz_mps[i], v * std::sin(gamma), 1e-11);
    EXPECT_NEAR(f.dgamma_dt_radps[i], 0.0, 1e-9);
    EXPECT_NEAR(f.dVr_dt_mps2[i], 0.0, 1e-8);
    EXPECT_NEAR(f.q_pa[i], q_pa, 1e-9 * q_pa);
    EXPECT_DOUBLE_EQ(f.area_m2[i], kArea_m2);
    EXPECT_NEAR(f.CL[i], cl, 1e-9 * cl);
    EXPECT_NEAR(f.CD_system[i], cd_system, 1e-9 * cd_system);
    EXPECT_NEAR(f.CD[i], cd_system - kVehicleDragArea_m2 / kArea_m2, 1e-9 * cd_system);
    EXPECT_EQ(f.stage_index[i], 0);
    EXPECT_TRUE(f.wind_used[i]);
    // Study: alpha(vehicle) = -gamma + pitch; parafoil alpha = vehicle alpha - rigging - hanging.
    EXPECT_NEAR(f.alpha_vehicle_rad[i], (20.0 + 5.0) * kRadPerDeg, 1e-12);
    EXPECT_NEAR(f.alpha_parafoil_rad[i], (25.0 - kRigging_deg - kHanging_deg) * kRadPerDeg, 1e-12);
    EXPECT_FALSE(f.wind_unreliable[i]);
    EXPECT_NEAR(f.relative_yaw_rad[i], 0.0, 1e-12);
    EXPECT_NEAR(f.true_parafoil_pitch_rad[i], 5.0 * kRadPerDeg, 1e-12);
  }
  EXPECT_TRUE(f.missing_columns.empty());
  EXPECT_TRUE(f.notes.empty());

  FlightReductionOptions system = options();
  system.subtract_vehicle_drag = false;
  EXPECT_NEAR(reduceFlight(r, system).CD[100], cd_system, 1e-9 * cd_system);
}

// gamma and V_r both change linearly, so the quadratic smoothing derivative is exact and the
// study's full equations can be checked, signs included, to rounding.
TEST(FlightReduction, AcceleratingCurvingFlightRecoversTheStudysEquations) {
  const Trajectory k{-30.0 * kRadPerDeg, 0.02, 40.0, -0.5, -120.0 * kRadPerDeg, -1.5, 2.5, 0.0};
  const FlightReduction f = reduceFlight(recordOf(k, 500), options());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double t = f.time_s[i], gamma = k.gamma(t), v = k.speed(t);
    const double q_s = 0.5 * kRho_kgpm3 * v * v * kArea_m2;
    // Study: C_L = M[(dgamma/dt) V_r + g cos gamma]/(q S'), C_D = M[-(dV_r/dt) - g sin gamma]/(q S').
    const double cl = kMass_kg * (k.gamma_rate_radps * v + kG_mps2 * std::cos(gamma)) / q_s;
    const double cd = kMass_kg * (-k.accel_mps2 - kG_mps2 * std::sin(gamma)) / q_s;
    EXPECT_NEAR(f.dgamma_dt_radps[i], k.gamma_rate_radps, 1e-9);
    EXPECT_NEAR(f.dVr_dt_mps2[i], k.accel_mps2, 1e-8);
    EXPECT_NEAR(f.CL[i], cl, 1e-8 * cl);
    EXPECT_NEAR(f.CD_system[i], cd, 1e-8 * cd);
  }
}

TEST(FlightReduction, GroundVelocityOptionIgnoresTheWind) {
  const DropRecord r = recordOf(kSteadyGlide, 100);
  FlightReductionOptions o = options();
  o.velocity_source = HorizontalVelocitySource::kGroundOnly;
  const FlightReduction f = reduceFlight(r, o);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double vh_ground = std::hypot(r.vel_n_mps[i], r.vel_e_mps[i]);
    EXPECT_NEAR(f.Vh_nowind_mps[i], vh_ground, 1e-12);
    EXPECT_NEAR(f.gamma_rad[i], std::atan2(-r.vel_d_mps[i], vh_ground), 1e-12);
    EXPECT_FALSE(f.wind_used[i]);
    EXPECT_NEAR(f.Vh_mps[i], 30.0 * std::cos(kSteadyGlide.gamma0_rad), 1e-11);  // still reported
  }
}

TEST(FlightReduction, MissingWindColumnsAreReported) {
  const DropRecord r = recordOf(kSteadyGlide, 100, /*with_wind=*/false);
  const FlightReduction f = reduceFlight(r, options());
  EXPECT_EQ(f.missing_columns, (std::vector<std::string>{"wind_n_mps", "wind_e_mps"}));
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("no wind columns"), std::string::npos);
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_TRUE(std::isnan(f.Vh_mps[i]));
    EXPECT_FALSE(f.wind_used[i]);
    EXPECT_NEAR(f.gamma_rad[i], std::atan2(-r.vel_d_mps[i], f.Vh_nowind_mps[i]), 1e-12);
    EXPECT_TRUE(std::isfinite(f.CL[i]));
  }
  FlightReductionOptions strict = options();
  strict.velocity_source = HorizontalVelocitySource::kWindCorrectedOnly;
  const FlightReduction s = reduceFlight(r, strict);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_TRUE(std::isnan(s.gamma_rad[i]));
    EXPECT_TRUE(std::isnan(s.CL[i]));
  }
}

TEST(FlightReduction, WindColumnsWithoutASampleAreNoted) {
  DropRecord r = recordOf(kSteadyGlide, 50);
  r.wind_n_mps.assign(r.size(), kNaN);
  const FlightReduction f = reduceFlight(r, options());
  EXPECT_TRUE(f.missing_columns.empty());
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("no sample is wind-corrected"), std::string::npos);
}

TEST(FlightReduction, GroundVelocityGapPolicyFallsBackSampleBySample) {
  DropRecord r = recordOf(kSteadyGlide, 100);
  r.wind_e_mps[40] = kNaN;
  FlightReductionOptions o = options();
  o.wind_gaps = WindGapPolicy::kGroundVelocity;
  const FlightReduction f = reduceFlight(r, o);
  EXPECT_TRUE(std::isnan(f.Vh_mps[40]));
  EXPECT_FALSE(f.wind_used[40]);
  EXPECT_TRUE(f.wind_used[41]);
  EXPECT_NEAR(f.gamma_rad[40], std::atan2(-r.vel_d_mps[40], f.Vh_nowind_mps[40]), 1e-12);
  EXPECT_TRUE(f.wind_gaps.empty());
}

// A wind that changes linearly in time, with a ragged gap (every other sample), a 7-sample gap and
// missing ends: interpolation across the interior gaps is exact, so the reduction equals the one
// of the complete record there; the ends hold the nearest complete wind; every gap is listed.
TEST(FlightReduction, WindGapsAreInterpolatedAndListed) {
  DropRecord full = recordOf(kSteadyGlide, 200);
  for (std::size_t i = 0; i < full.size(); ++i) {
    const double t = full.time_s[i];
    const double extra_n = 0.4 * t, extra_e = -0.3 * t;  // the wind's change; the air path stays the same
    full.wind_n_mps[i] += extra_n;
    full.wind_e_mps[i] += extra_e;
    full.vel_n_mps[i] += extra_n;
    full.vel_e_mps[i] += extra_e;
  }
  DropRecord gappy = full;
  for (std::size_t i = 0; i < 5; ++i) gappy.wind_n_mps[i] = kNaN;                        // leading: held
  for (std::size_t i = 41; i < 60; i += 2) gappy.wind_e_mps[i] = kNaN;                   // ragged
  for (std::size_t i = 100; i < 107; ++i) gappy.wind_n_mps[i] = gappy.wind_e_mps[i] = kNaN;  // 7 samples
  for (std::size_t i = 195; i < 200; ++i) gappy.wind_e_mps[i] = kNaN;                    // trailing: held
  const FlightReduction ref = reduceFlight(full, options());
  const FlightReduction f = reduceFlight(gappy, options());
  ASSERT_EQ(f.wind_gaps.size(), 1u + 10u + 1u + 1u);
  EXPECT_TRUE(f.wind_gaps.front().held);
  EXPECT_EQ(f.wind_gaps.front().first, 0u);
  EXPECT_EQ(f.wind_gaps.front().last, 4u);
  EXPECT_TRUE(f.wind_gaps.back().held);
  EXPECT_EQ(f.wind_gaps.back().last, 199u);
  const WindGap& seven = f.wind_gaps[f.wind_gaps.size() - 2];
  EXPECT_FALSE(seven.held);
  EXPECT_EQ(seven.last - seven.first + 1, 7u);
  EXPECT_DOUBLE_EQ(seven.start_s, gappy.time_s[100]);
  EXPECT_DOUBLE_EQ(seven.end_s, gappy.time_s[106]);
  for (std::size_t i = 5; i < 195; ++i) {
    EXPECT_TRUE(f.wind_used[i]) << i;
    EXPECT_NEAR(f.Vh_mps[i], ref.Vh_mps[i], 1e-9) << i;
    EXPECT_NEAR(f.gamma_rad[i], ref.gamma_rad[i], 1e-9) << i;
  }
  // C_L takes the smoothed gamma and V_r, so only samples whose smoothing window stays clear of the
  // held ends equal the complete record's.
  const auto half_window = static_cast<std::size_t>(std::ceil(0.5 * kDefaultSmoothingWindow_s / kDt_s)) + 1;
  for (std::size_t i = 5 + half_window; i + half_window < 195; ++i)
    EXPECT_NEAR(f.CL[i], ref.CL[i], 1e-6 * std::abs(ref.CL[i])) << i;
  EXPECT_TRUE(f.wind_filled[43] && f.wind_filled[103] && f.wind_filled[0] && f.wind_filled[199]);
  EXPECT_FALSE(f.wind_filled[42] || f.wind_filled[107]);
  // The held ends are the nearest complete sample's wind: the air velocity there is off by the
  // wind's change since that sample, and the reduction says so.
  EXPECT_NEAR(f.Vh_mps[0], std::hypot(gappy.vel_n_mps[0] - gappy.wind_n_mps[5], gappy.vel_e_mps[0] - gappy.wind_e_mps[5]),
              1e-12);
  ASSERT_EQ(f.notes.size(), 3u);
  EXPECT_NE(f.notes[0].find("11 gap(s)"), std::string::npos) << f.notes[0];
  EXPECT_NE(f.notes[0].find("17 sample(s)"), std::string::npos) << f.notes[0];
  EXPECT_NE(f.notes[1].find("before t = 0.10 s (5 sample(s))"), std::string::npos) << f.notes[1];
  EXPECT_NE(f.notes[2].find("after t = 3.88 s (5 sample(s))"), std::string::npos) << f.notes[2];

  // Without the fill, the ragged gap switches frames sample by sample: gamma jumps.
  FlightReductionOptions ground = options();
  ground.wind_gaps = WindGapPolicy::kGroundVelocity;
  const FlightReduction g = reduceFlight(gappy, ground);
  EXPECT_GT(std::abs(g.gamma_rad[43] - g.gamma_rad[44]), 1e-3);
  EXPECT_NEAR(f.gamma_rad[43], f.gamma_rad[44], 1e-9);
}

TEST(FlightReduction, DensityFromColumnElseTableElseUs1976) {
  DropRecord r = recordOf(kSteadyGlide, 100, true, /*with_rho=*/false);
  FlightReduction f = reduceFlight(r, options());
  EXPECT_EQ(f.missing_columns, std::vector<std::string>{"rho_kgpm3"});
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(f.rho_kgpm3[i], pds::us1976(r.alt_m[i]).density_kgpm3);

  r.meta.atmosphere_model = "table";
  r.meta.atmosphere_table = {{0.0, 2000.0, 4000.0}, {1.2, 1.0, 0.8}};
  f = reduceFlight(r, options());
  for (std::size_t i = 0; i < f.size(); ++i)
    EXPECT_NEAR(f.rho_kgpm3[i], 1.2 - 1e-4 * r.alt_m[i], 1e-12) << "linear in the table";

  r.rho_kgpm3.assign(r.size(), kRho_kgpm3);
  r.rho_kgpm3[10] = kNaN;
  f = reduceFlight(r, options());
  EXPECT_DOUBLE_EQ(f.rho_kgpm3[9], kRho_kgpm3);
  EXPECT_NEAR(f.rho_kgpm3[10], 1.2 - 1e-4 * r.alt_m[10], 1e-12) << "a missing sample falls back to the table";
}

TEST(FlightReduction, StagedAreaRampsAndCoefficientsAreNaNWithoutCanopy) {
  const std::vector<staging::Stage> stages{{2.0, 100.0, 2.0}, {6.0, 300.0, 1.0}, {9.0, 400.0, 0.0}};
  auto stagedArea_m2 = [](const std::vector<staging::Stage>& st, double initial_m2, double t_s) {
    staging::StageSchedule s;
    s.initial_area_m2 = initial_m2;
    s.stages = st;
    return staging::areaAt(s, t_s);
  };
  auto stageIndexAt = [](const std::vector<staging::Stage>& st, double t_s) {
    staging::StageSchedule s;
    s.stages = st;
    return staging::stageIndexAt(s, t_s);
  };
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 10.0, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 3.0), 50.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 10.0, 3.0), 55.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 4.5), 100.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 6.5), 200.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 8.0), 300.0);
  EXPECT_DOUBLE_EQ(stagedArea_m2(stages, 0.0, 9.0), 400.0);  // zero inflate_s: a step
  EXPECT_EQ(stageIndexAt(stages, 1.99), -1);
  EXPECT_EQ(stageIndexAt(stages, 2.0), 0);
  EXPECT_EQ(stageIndexAt(stages, 6.5), 1);
  EXPECT_EQ(stageIndexAt(stages, 100.0), 2);

  DropRecord r = recordOf(kSteadyGlide, 500);
  r.meta.stages = stages;
  const FlightReduction f = reduceFlight(r, options());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double t = f.time_s[i];
    EXPECT_EQ(f.stage_index[i], stageIndexAt(stages, t));
    EXPECT_DOUBLE_EQ(f.area_m2[i], stagedArea_m2(stages, 0.0, t));
    if (f.area_m2[i] < kDefaultMinArea_m2) {
      EXPECT_TRUE(std::isnan(f.CL[i])) << t;
      EXPECT_TRUE(std::isnan(f.CD[i])) << t;
    } else {
      EXPECT_TRUE(std::isfinite(f.CL[i])) << t;
    }
  }
  EXPECT_TRUE(std::isnan(f.CL[50]));  // t = 1 s, before stage 1
}

TEST(FlightReduction, WindUnreliableAboveTheAlphaThreshold) {
  Trajectory steep = kSteadyGlide;
  steep.gamma0_rad = -60.0 * kRadPerDeg;  // vehicle alpha 60 + 5 = 65 deg
  const FlightReduction high = reduceFlight(recordOf(steep, 50), options());
  const FlightReduction low = reduceFlight(recordOf(kSteadyGlide, 50), options());  // 25 deg
  for (std::size_t i = 0; i < high.size(); ++i) {
    EXPECT_TRUE(high.wind_unreliable[i]);
    EXPECT_FALSE(low.wind_unreliable[i]);
  }
  FlightReductionOptions lower = options();
  lower.wind_unreliable_alpha_rad = 20.0 * kRadPerDeg;
  EXPECT_TRUE(reduceFlight(recordOf(kSteadyGlide, 50), lower).wind_unreliable[0]);
}

TEST(FlightReduction, RefusesAMissingMass) {
  EXPECT_THROW(reduceFlight(recordOf(kSteadyGlide, 50), FlightReductionOptions{}), std::invalid_argument);
  const DropRecordMeta m = steadyMeta();
  EXPECT_DOUBLE_EQ(vehicleAndParafoilMass_kg(m), 7550.0);
}

// ---- True parafoil pitch and relative yaw (study, Figure 3 and the body-Z construction) ----

double truePitchDeg(double roll_deg, double pitch_deg, double yaw_deg, double heading_deg) {
  return trueParafoilPitch_rad(roll_deg * kRadPerDeg, pitch_deg * kRadPerDeg, yaw_deg * kRadPerDeg,
                               heading_deg * kRadPerDeg) /
         kRadPerDeg;
}

TEST(ParafoilAttitude, LevelVehicleHasZeroTruePitch) {
  EXPECT_NEAR(truePitchDeg(0, 0, 0, 0), 0.0, kAngleTolerance_rad);
  EXPECT_NEAR(truePitchDeg(0, 0, 37, 37), 0.0, kAngleTolerance_rad);
  EXPECT_NEAR(truePitchDeg(0, 0, 90, 0), 0.0, kAngleTolerance_rad);
  const auto z = bodyZInNed(0, 0, 1.0);
  EXPECT_NEAR(z[2], 1.0, 1e-15);  // body z points down
}

TEST(ParafoilAttitude, RelativeYawZeroTruePitchIsVehiclePitchWithSign) {
  for (const double heading : {0.0, 45.0, 123.0, -170.0}) {
    EXPECT_NEAR(truePitchDeg(0, 10, heading, heading), 10.0, 1e-9);
    EXPECT_NEAR(truePitchDeg(0, -10, heading, heading), -10.0, 1e-9);
    EXPECT_NEAR(truePitchDeg(20, 10, heading, heading), 10.0, 1e-9) << "roll does not leak into pitch";
  }
  // Facing backwards (relative yaw 180 deg) a nose-up vehicle tilts the parafoil nose-down.
  EXPECT_NEAR(truePitchDeg(0, 10, 180, 0), -10.0, 1e-9);
}

TEST(ParafoilAttitude, RelativeYaw90SwapsPitchAndRoll) {
  // Velocity heading north, vehicle yawed 90 deg to face east.
  EXPECT_NEAR(std::abs(truePitchDeg(15, 0, 90, 0)), 15.0, 1e-9) << "vehicle roll appears as parafoil pitch";
  EXPECT_NEAR(truePitchDeg(15, 0, 90, 0), 15.0, 1e-9) << "right wing down while facing east tilts body Z north";
  EXPECT_NEAR(truePitchDeg(0, 15, 90, 0), 0.0, 1e-9) << "vehicle pitch appears as parafoil roll, not pitch";
  // The study's formula taken literally cannot tell them apart.
  EXPECT_NEAR(bodyZTilt_rad(0, 15 * kRadPerDeg, 90 * kRadPerDeg, 0) / kRadPerDeg, 15.0, 1e-9);
  EXPECT_NEAR(bodyZTilt_rad(15 * kRadPerDeg, 0, 90 * kRadPerDeg, 0) / kRadPerDeg, 15.0, 1e-9);
}

TEST(ParafoilAttitude, RelativeYawIsWrapped) {
  EXPECT_NEAR(relativeYaw_rad(90 * kRadPerDeg, 0), 90 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(relativeYaw_rad(-170 * kRadPerDeg, 170 * kRadPerDeg), 20 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(relativeYaw_rad(170 * kRadPerDeg, -170 * kRadPerDeg), -20 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(std::abs(wrapToPi(3 * kPi)), kPi, 1e-12);
}

// The line axis: vehicle pitch less hanging at relative yaw 0; at relative yaw 90 deg the roll
// alone (the hanging tilt lies across the velocity).
TEST(ParafoilAttitude, LineAxisPitchTurnsTheHangingTiltWithTheRelativeYaw) {
  const double h = kHanging_deg * kRadPerDeg, theta = 12.0 * kRadPerDeg, phi = 15.0 * kRadPerDeg;
  EXPECT_NEAR(lineAxisPitch_rad(0.0, theta, 0.7, 0.7, h), theta - h, kAngleTolerance_rad);
  EXPECT_NEAR(lineAxisPitch_rad(phi, 0.0, 0.5 * kPi + 0.3, 0.3, h), phi, kAngleTolerance_rad);
}

// A glide due north, no wind, with the vehicle yawed 90 deg to the velocity at fixed pitch and roll.
DropRecord yawedRecord(double pitch_deg, double roll_deg) {
  Trajectory north = kSteadyGlide;
  north.heading_rad = 0.0;
  north.wind_n_mps = north.wind_e_mps = 0.0;
  DropRecord r = recordOf(north, 50);
  r.yaw_deg.assign(r.size(), 90.0);
  r.pitch_deg.assign(r.size(), pitch_deg);
  r.roll_deg.assign(r.size(), roll_deg);
  return r;
}

TEST(ParafoilAttitude, ReductionOutputsTruePitchAndRelativeYaw) {
  const DropRecord r = yawedRecord(0.0, 15.0);
  const FlightReduction f = reduceFlight(r, options());
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_NEAR(f.relative_yaw_rad[i], 90 * kRadPerDeg, 1e-12);
    EXPECT_NEAR(std::abs(f.true_parafoil_pitch_rad[i]), 15 * kRadPerDeg, 1e-12);
  }
}

// At relative yaw 90 deg a vehicle roll is parafoil pitch (study, Figure 3): the parafoil alpha from
// the true parafoil pitch (the default) sees it; the study's formula as written takes the vehicle
// pitch and misses the roll. At relative yaw 0 the two are the same.
TEST(ParafoilAttitude, ParafoilAlphaUsesTheTrueParafoilPitch) {
  DropRecord r = yawedRecord(3.0, 15.0);
  const double rigging_hanging_rad = (kRigging_deg + kHanging_deg) * kRadPerDeg;
  const FlightReductionOptions corrected = optionsWith(ParafoilPitchSource::kTrueParafoilPitch);
  const FlightReductionOptions lines = optionsWith(ParafoilPitchSource::kLineAxisPitch);
  const FlightReduction f = reduceFlight(r, corrected);
  const FlightReduction v = reduceFlight(r, optionsWith(ParafoilPitchSource::kVehiclePitch));
  const FlightReduction l = reduceFlight(r, lines);
  EXPECT_EQ(options().parafoil_pitch, ParafoilPitchSource::kTrueParafoilPitch) << "the default";
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double gamma = f.gamma_rad[i];
    EXPECT_NEAR(f.alpha_parafoil_rad[i], -gamma + f.true_parafoil_pitch_rad[i] - rigging_hanging_rad, 1e-12);
    EXPECT_NEAR(f.alpha_parafoil_vehicle_pitch_rad[i], -gamma + 3.0 * kRadPerDeg - rigging_hanging_rad, 1e-12);
    EXPECT_NEAR(v.alpha_parafoil_rad[i], f.alpha_parafoil_vehicle_pitch_rad[i], 1e-15);
    // The two differ by about the roll (15 deg) less the pitch (3 deg), not by rounding.
    EXPECT_GT(std::abs(f.alpha_parafoil_rad[i] - v.alpha_parafoil_rad[i]), 10.0 * kRadPerDeg);
    // The line axis: the hanging tilt lies across the velocity at relative yaw 90 deg, so the
    // hanging angle is not subtracted; the roll shows as with the true pitch.
    EXPECT_NEAR(l.alpha_parafoil_rad[i],
                -gamma + lineAxisPitch_rad(15.0 * kRadPerDeg, 3.0 * kRadPerDeg, 0.5 * kPi, 0.0, kHanging_deg * kRadPerDeg) -
                    kRigging_deg * kRadPerDeg,
                1e-12);
  }
  r.yaw_deg.assign(r.size(), 0.0);
  r.roll_deg.assign(r.size(), 0.0);
  for (const FlightReductionOptions& o : {corrected, lines}) {
    const FlightReduction aligned = reduceFlight(r, o);
    for (std::size_t i = 0; i < aligned.size(); ++i)
      EXPECT_NEAR(aligned.alpha_parafoil_rad[i], aligned.alpha_parafoil_vehicle_pitch_rad[i], 1e-12);
  }
}

TEST(ParafoilAttitude, NoHeadingNoParafoilAlphaAndANote) {
  Trajectory vertical = kSteadyGlide;
  vertical.gamma0_rad = -0.5 * kPi;
  vertical.wind_n_mps = vertical.wind_e_mps = 0.0;
  DropRecord r = recordOf(vertical, 20);
  for (std::size_t i = 0; i < r.size(); ++i) r.vel_n_mps[i] = r.vel_e_mps[i] = 0.0;
  const FlightReduction f = reduceFlight(r, optionsWith(ParafoilPitchSource::kTrueParafoilPitch));
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_TRUE(std::isnan(f.alpha_parafoil_rad[i]));
    EXPECT_TRUE(std::isfinite(f.alpha_parafoil_vehicle_pitch_rad[i]));
  }
  ASSERT_FALSE(f.notes.empty());
  EXPECT_NE(f.notes.back().find("20 sample(s) without a heading"), std::string::npos) << f.notes.back();
}

// ---- The shared sample records settle at their documented trims ----

void expectTrim(const std::string& stem, double min_alpha_deg, double max_alpha_deg) {
  const std::filesystem::path base = std::filesystem::path(PDS_SHARED_RECORDS_DIR);
  const DropRecord r = readDropRecord(base / stem);
  FlightReductionOptions o;
  o.total_mass_kg = vehicleAndParafoilMass_kg(r.meta);
  const FlightReduction f = reduceFlight(r, o);
  EXPECT_TRUE(f.missing_columns.empty());
  constexpr double kSettled_s = 150.0;
  double alpha_sum = 0.0, cl_sum = 0.0, cd_sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.time_s[i] < kSettled_s) continue;
    alpha_sum += f.alpha_parafoil_rad[i];
    cl_sum += f.CL[i];
    cd_sum += f.CD[i];
    ++n;
  }
  ASSERT_GT(n, 0u);
  const double alpha_deg = alpha_sum / static_cast<double>(n) / kRadPerDeg;
  EXPECT_GT(alpha_deg, min_alpha_deg);
  EXPECT_LT(alpha_deg, max_alpha_deg);
  EXPECT_GT(cl_sum / static_cast<double>(n), 0.0);
  EXPECT_GT(cd_sum / static_cast<double>(n), 0.0);
  EXPECT_TRUE(std::isnan(f.CL.front())) << "S' is zero at the first stage's start";
}

TEST(FlightReductionShared, P3d5LikeTrimsLow) { expectTrim("p3d5_like", 5.0, 15.0); }
TEST(FlightReductionShared, P3d3LikeTrimsHigh) { expectTrim("p3d3_like", 40.0, 60.0); }

}  // namespace
}  // namespace pds::replay

// catkin_add_gtest links GTest::gtest without gtest_main, so the test provides main itself.
