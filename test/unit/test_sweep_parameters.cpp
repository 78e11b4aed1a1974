// Parameter paths applied to a scenario, and the runs they make (including the refused ones).
#include <gtest/gtest.h>

#include <cmath>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/parameter_path.hpp"
#include "pds_sweep/study.hpp"
#include "pds_sweep/sweep_runner.hpp"

using namespace pds;
using namespace pds::sweep;

namespace {
constexpr double kDeg = M_PI / 180.0;
const dynamics::Scenario& v132() {
  static const dynamics::Scenario s = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  return s;
}
dynamics::Scenario with(const std::string& path, double v) {
  dynamics::Scenario s = v132();
  ParameterPath::parse(path, s).apply(s, v);
  return s;
}
Study study(const std::string& body) { return parseStudy("format: pds-study/1\n" + body, "t.yaml", v132()); }
}  // namespace

TEST(SweepParameters, AnglesAreDegreesInTheStudyAndRadiansInTheScenario) {
  EXPECT_DOUBLE_EQ(with("initial.pitch_deg", -12.0).initial.pitch_rad, -12.0 * kDeg);
  EXPECT_DOUBLE_EQ(with("initial.roll_deg", 4.0).initial.roll_rad, 4.0 * kDeg);
  EXPECT_DOUBLE_EQ(with("initial.yaw_deg", 90.0).initial.yaw_rad, 90.0 * kDeg);
  EXPECT_DOUBLE_EQ(with("parafoil.rigging_angle_deg", 8.0).parafoil.rigging_angle_rad, 8.0 * kDeg);
}

TEST(SweepParameters, HorizontalSpeedKeepsTheDirectionOfTravelAndTheVerticalSpeed) {
  const Eigen::Vector3d v0 = v132().initial.vel_ned_mps;
  const Eigen::Vector3d v = with("initial.horizontal_speed_mps", 20.0).initial.vel_ned_mps;
  EXPECT_NEAR(std::hypot(v.x(), v.y()), 20.0, 1e-12);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), std::atan2(v0.y(), v0.x()), 1e-12);
  EXPECT_EQ(v.z(), v0.z());
  EXPECT_EQ(with("initial.vertical_speed_mps", 30.0).initial.vel_ned_mps.z(), 30.0);
  EXPECT_THROW(with("initial.horizontal_speed_mps", -1.0), std::invalid_argument);
}

TEST(SweepParameters, StageFieldsUseTheZeroBasedIndexOfTheYamlList) {
  const dynamics::Scenario s = with("staging.stages[1].start_s", 5.0);
  EXPECT_EQ(s.schedule.stages[1].start_s, 5.0);
  EXPECT_EQ(s.schedule.stages[0].start_s, v132().schedule.stages[0].start_s);
  EXPECT_EQ(with("staging.stages[2].inflate_s", 1.5).schedule.stages[2].inflate_s, 1.5);
  EXPECT_EQ(with("staging.stages[4].area_m2", 500.0).schedule.stages[4].area_m2, 500.0);
}

TEST(SweepParameters, AeroEntriesAndEffectsAreSet) {
  const dynamics::Scenario base = v132();
  const auto entries = base.aero.entries();
  const auto cl10 = std::find_if(entries.begin(), entries.end(), [](const auto& e) { return e.name == "CL@10deg"; });
  ASSERT_NE(cl10, entries.end());
  EXPECT_EQ(with("aero.CL@10deg", 0.123).aero.value(*cl10), 0.123);

  const dynamics::Scenario s = with("effects.stage_lift_loss.factor", 0.7);
  ASSERT_EQ(s.effects.size(), base.effects.size() + 1);
  EXPECT_EQ(s.effects.back().id, "stage_lift_loss");
  EXPECT_EQ(s.effects.back().params, (std::vector<std::pair<std::string, double>>{{"factor", 0.7}}));
  // A second parameter of the same effect joins it rather than adding another effect.
  dynamics::Scenario t = s;
  ParameterPath::parse("effects.stage_lift_loss.stage", t).apply(t, 2.0);
  ParameterPath::parse("effects.stage_lift_loss.factor", t).apply(t, 0.5);
  ASSERT_EQ(t.effects.size(), s.effects.size());
  EXPECT_EQ(t.effects.back().params, (std::vector<std::pair<std::string, double>>{{"factor", 0.5}, {"stage", 2.0}}));
}

TEST(SweepParameters, AScenariosOwnValueIsWhatApplyingItSets) {
  // valueIn reads what apply writes, in the study's units, for every family of paths.
  for (const auto& [path, v] : std::vector<std::pair<std::string, double>>{{"initial.pitch_deg", -6.5},
                                                                          {"initial.horizontal_speed_mps", 12.0},
                                                                          {"staging.stages[1].start_s", 108.2},
                                                                          {"staging.stages[2].inflate_s", 1.5},
                                                                          {"aero.CL@10deg", 0.42},
                                                                          {"effects.stage_lift_loss.factor", 0.8}}) {
    const dynamics::Scenario s = with(path, v);
    const std::optional<double> back = ParameterPath::parse(path, s).valueIn(s);
    ASSERT_TRUE(back.has_value()) << path;
    EXPECT_NEAR(*back, v, 1e-12 * std::abs(v)) << path;
  }
  // The YAML's own value, unchanged (v132.yaml: pitch_deg 2.5), and none for what it does not set.
  EXPECT_NEAR(*ParameterPath::parse("initial.pitch_deg", v132()).valueIn(v132()), 2.5, 1e-12);
  EXPECT_FALSE(ParameterPath::parse("effects.stage_lift_loss.factor", v132()).valueIn(v132()).has_value());
}

TEST(SweepParameters, CombineMergesAfterTheOtherStageEdits) {
  const Study st = study("grid:\n  staging.stages[1].area_m2: {values: [200]}\n  staging.combine: {values: [0, 1]}\n");
  const dynamics::Scenario separate = scenarioForRun(v132(), st, runSpec(st, 0));
  const dynamics::Scenario combined = scenarioForRun(v132(), st, runSpec(st, 1));
  EXPECT_EQ(separate.schedule.stages.size(), 5u);
  ASSERT_EQ(combined.schedule.stages.size(), 4u);
  const auto& s0 = v132().schedule.stages;
  EXPECT_EQ(combined.schedule.stages[0].start_s, s0[0].start_s);
  EXPECT_EQ(combined.schedule.stages[0].area_m2, 200.0);
  // the merged stage fills 200 m^2 over stage 1's fill distance per diameter grown
  const double a0 = std::sqrt(v132().schedule.initial_area_m2);
  EXPECT_DOUBLE_EQ(combined.schedule.stages[0].inflate_s,
                   s0[0].inflate_s * (std::sqrt(200.0) - a0) / (std::sqrt(s0[0].area_m2) - a0));
  EXPECT_EQ(combined.schedule.stages[1].start_s, s0[2].start_s);
}

TEST(SweepParameters, AStageMovedPastTheNextIsAnInvalidRunWithTheReason) {
  const Study st = study("duration_s: 5\ngrid:\n  staging.stages[1].start_s: {values: [9.0]}\n");
  const RunResult r = executeRun(v132(), st, runSpec(st, 0));
  EXPECT_EQ(r.status, RunStatus::kInvalid);
  EXPECT_NE(r.reason.find("stages[2].start_s"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("strictly increase"), std::string::npos) << r.reason;
  EXPECT_TRUE(std::isnan(r.peak_line_load_n));
}

TEST(SweepParameters, AnEffectParameterDrawnOutOfBoundsIsAnInvalidRun) {
  // A normal dispersion can leave the effect's bounds [0.1, 1.5]: that sample is refused, not run.
  const Study st = study("duration_s: 5\nmonte_carlo:\n  samples: 200\n  seed: 7\n  parameters:\n"
                         "    effects.stage_lift_loss.factor: {distribution: normal, mean: 1.4, sigma: 0.2}\n");
  long out_of_bounds = 0;
  for (long i = 0; i < st.runCount(); ++i) {
    const RunSpec spec = runSpec(st, i);
    if (spec.values[0] <= 1.5) continue;
    ++out_of_bounds;
    const RunResult r = executeRun(v132(), st, spec);
    EXPECT_EQ(r.status, RunStatus::kInvalid);
    EXPECT_NE(r.reason.find("factor"), std::string::npos) << r.reason;
    if (out_of_bounds == 3) break;
  }
  EXPECT_EQ(out_of_bounds, 3) << "expected some of 200 samples of N(1.4, 0.2) above 1.5";
}

TEST(SweepParameters, AxisLabelsReadAsWordsWithTheUnitAndTheStageNumber) {
  EXPECT_EQ(parameterLabel("initial.pitch_deg"), "initial pitch [deg]");
  EXPECT_EQ(parameterLabel("staging.stages[1].start_s"), "stage 2 start [s]");
  EXPECT_EQ(parameterLabel("staging.stages[0].area_m2"), "stage 1 area [m\u00b2]");
  EXPECT_EQ(parameterLabel("vehicle.mass_kg"), "vehicle mass [kg]");
  EXPECT_EQ(parameterLabel("effects.stage_lift_loss.factor"), "effects stage lift loss factor");
  EXPECT_EQ(parameterLabel("aero.CL@10deg"), "aero CL@10deg");
}
