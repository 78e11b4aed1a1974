// The study's S' and the staging sequencer's state machine.
#include <gtest/gtest.h>

#include <cmath>

#include "pds_common/input_error.hpp"
#include "pds_staging/staging_sequencer.hpp"

using namespace pds::staging;

namespace {
StageSchedule threeStages() {
  StageSchedule s;
  s.initial_area_m2 = 0.0;
  s.stages = {{10.0, 100.0, 2.0}, {15.0, 200.0, 1.0}, {20.0, 500.0, 4.0}};
  return s;
}
}  // namespace

TEST(StageArea, RampsLinearlyThenHolds) {
  const StageSchedule s = threeStages();
  EXPECT_DOUBLE_EQ(areaAt(s, 9.99), 0.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 11.0), 50.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 12.0), 100.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 14.9), 100.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 15.5), 150.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 22.0), 350.0);
  EXPECT_DOUBLE_EQ(areaAt(s, 100.0), 500.0);
  EXPECT_EQ(stageIndexAt(s, 9.0), -1);
  EXPECT_EQ(stageIndexAt(s, 15.0), 1);
}

TEST(StageArea, CombinedStagesFillTheLargerDiameterOverTheSameFillDistance) {
  StageSchedule s = threeStages();
  s.initial_area_m2 = 25.0;
  const StageSchedule c = combineStages(s, 0);
  ASSERT_EQ(c.stages.size(), 2u);
  EXPECT_DOUBLE_EQ(c.stages[0].area_m2, 200.0);
  // diameter grows sqrt(200) - 5 instead of 10 - 5: the 2 s ramp scaled by (14.142 - 5) / 5
  EXPECT_NEAR(c.stages[0].inflate_s, 2.0 * (std::sqrt(200.0) - 5.0) / 5.0, 1e-12);
  s.stages[1].area_m2 = 100.0 + 1e-9;  // a stage that adds nothing takes no longer
  EXPECT_NEAR(combineStages(s, 0).stages[0].inflate_s, 2.0, 1e-6);
  // a later pair grows from the area of the stage before it
  EXPECT_DOUBLE_EQ(combineStages(threeStages(), 1).stages[1].inflate_s,
                   1.0 * (std::sqrt(500.0) - 10.0) / (std::sqrt(200.0) - 10.0));
}

TEST(StageArea, CombinedStagesOpenTheLaterAreaInOneRamp) {
  StageSchedule s = threeStages();
  s.combined_inflation = CombinedInflation::kSumOfTimes;
  const StageSchedule c = combineStages(s, 0);
  ASSERT_EQ(c.stages.size(), 2u);
  EXPECT_DOUBLE_EQ(c.stages[0].area_m2, 200.0);
  EXPECT_DOUBLE_EQ(c.stages[0].inflate_s, 3.0);
  EXPECT_DOUBLE_EQ(areaAt(c, 11.5), 100.0);
  EXPECT_DOUBLE_EQ(areaAt(c, 13.0), 200.0);
  EXPECT_DOUBLE_EQ(areaAt(c, 21.0), 275.0);
  EXPECT_THROW(combineStages(threeStages(), 2), std::invalid_argument);
}

TEST(StageSchedule, RefusesUnorderedStartsNamingTheKey) {
  StageSchedule s = threeStages();
  s.stages[2].start_s = 14.0;
  try {
    validateSchedule(s, "sched.yaml");
    FAIL() << "accepted an unordered schedule";
  } catch (const pds::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stages[2].start_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sched.yaml"), std::string::npos) << e.what();
  }
  s = threeStages();
  s.stages[1].area_m2 = 50.0;
  EXPECT_THROW(validateSchedule(s, "x"), pds::InputError);
}

TEST(StagingSequencer, WalksThroughEveryStateWithTimePassedIn) {
  StagingSequencer seq(threeStages());
  EXPECT_EQ(seq.state(), SequencerState::kAwaitingDeployment);
  EXPECT_EQ(seq.nextTimedStart().value(), 10.0);
  EXPECT_TRUE(seq.update(9.0).empty());
  auto ev = seq.update(10.5);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].stage_index, 0);
  EXPECT_DOUBLE_EQ(ev[0].fired_s, 10.0);  // a time trigger fires at its own time, not the caller's
  EXPECT_EQ(seq.state(), SequencerState::kInflating);
  EXPECT_DOUBLE_EQ(seq.currentInflationEnd().value(), 12.0);
  seq.update(12.5);
  EXPECT_EQ(seq.state(), SequencerState::kHolding);
  ev = seq.update(30.0);  // two stages due at once arrive in order
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].stage_index, 1);
  EXPECT_EQ(ev[1].stage_index, 2);
  EXPECT_EQ(seq.state(), SequencerState::kComplete);
  EXPECT_FALSE(seq.nextTimedStart().has_value());
  EXPECT_THROW(seq.update(29.0), std::logic_error);
}

TEST(StagingSequencer, DynamicPressureTriggerWaitsForTheCondition) {
  StageSchedule s = threeStages();
  s.triggers = {{}, {TriggerKind::kDynamicPressureBelow, 800.0}, {}};
  StagingSequencer seq(s);
  seq.update(13.0, {2000.0});
  EXPECT_FALSE(seq.nextTimedStart().has_value());  // stage 2 waits on q, not on time
  EXPECT_TRUE(seq.update(16.0, {900.0}).empty());
  const auto ev = seq.update(17.0, {700.0});
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_DOUBLE_EQ(ev[0].fired_s, 17.0);
  EXPECT_DOUBLE_EQ(seq.areaAt(17.5), 150.0);
}
