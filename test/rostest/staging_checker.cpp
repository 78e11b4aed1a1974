// Stage events of a simulated drop: they arrive in order, one per (possibly combined) stage, at
// the configured sim times (~expected_fire_times_s; for the stage ~condition_stage, fired on
// dynamic pressure, no earlier than its start and at the first sample with q_pa at or below
// ~q_threshold_pa), carry the configured areas and ramps, and the dynamics applied each at the
// time it names (the state's stage switches exactly there, the area ends at the stage's).
#include <cmath>
#include <vector>

#include "drop_listener.hpp"
#include "pds/StageEvent.h"
#include "pds/StagingStatus.h"

namespace pds::rostest {
namespace {

TEST(Staging, EventsArriveInOrderAtTheConfiguredTimes) {
  const auto fire_s = requiredParam<std::vector<double>>("expected_fire_times_s");
  const auto area_m2 = requiredParam<std::vector<double>>("expected_areas_m2");
  const auto inflate_s = requiredParam<std::vector<double>>("expected_inflate_s");
  const int condition_stage = requiredParam<int>("condition_stage");
  const double q_threshold_pa = requiredParam<double>("q_threshold_pa");
  const double tol = requiredParam<double>("tolerance");
  ASSERT_EQ(area_m2.size(), fire_s.size());
  ASSERT_EQ(inflate_s.size(), fire_s.size());

  DropListener drop("/pds");
  std::vector<pds::StageEvent> events;
  std::optional<pds::StagingStatus> status;
  ros::Subscriber ev = drop.nodeHandle().subscribe<pds::StageEvent>(
      "staging/events", 0, [&](const pds::StageEvent::ConstPtr& e) { events.push_back(*e); });
  ros::Subscriber st = drop.nodeHandle().subscribe<pds::StagingStatus>(
      "staging/status", 0, [&](const pds::StagingStatus::ConstPtr& s) { status = *s; });
  ASSERT_TRUE(drop.waitForEnd(requiredParam<double>("timeout_s")));
  ASSERT_EQ(drop.finalStatus().state, "ended") << drop.finalStatus().ended_by;
  // The staging node publishes the events before the answer that carries them, on their own topic.
  ASSERT_TRUE(DropListener::spinUntil([&] { return events.size() >= fire_s.size(); }, 10.0, "all stage events"));
  const auto& states = drop.states();

  ASSERT_EQ(events.size(), fire_s.size()) << "one event per stage of the (combined) schedule";
  for (std::size_t k = 0; k < events.size(); ++k) {
    const pds::StageEvent& e = events[k];
    SCOPED_TRACE("stage " + std::to_string(k + 1));
    EXPECT_EQ(e.stage_index, static_cast<int>(k)) << "events out of order";
    EXPECT_NEAR(e.area_m2, area_m2[k], tol);
    EXPECT_NEAR(e.inflate_s, inflate_s[k], tol);
    if (static_cast<int>(k) == condition_stage) {
      EXPECT_EQ(e.trigger, "dynamic_pressure_below");
      EXPECT_GE(e.fired_s, fire_s[k] - tol) << "a condition trigger never fires before its start";
    } else {
      EXPECT_EQ(e.trigger, "time");
      EXPECT_NEAR(e.fired_s, fire_s[k], tol);
    }
    // The dynamics applies the event at the sim time it names.
    const double next_s = k + 1 < events.size() ? events[k + 1].fired_s : 1e300;
    bool saw_stage = false;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const pds::PdsState& s = states[i];
      if (s.t_s < e.fired_s) {
        EXPECT_LT(s.stage, static_cast<int>(k)) << "at t = " << s.t_s;
      }
      if (s.t_s >= e.fired_s && s.t_s < next_s) {
        EXPECT_EQ(s.stage, static_cast<int>(k)) << "at t = " << s.t_s;
        if (s.t_s >= e.fired_s + e.inflate_s) {
          EXPECT_NEAR(s.area_m2, e.area_m2, tol) << "at t = " << s.t_s;
        }
        if (!saw_stage && static_cast<int>(k) == condition_stage) {
          EXPECT_LE(s.q_pa, q_threshold_pa) << "fired at t = " << s.t_s;
          if (i > 0 && states[i - 1].t_s >= fire_s[k]) {
            EXPECT_GT(states[i - 1].q_pa, q_threshold_pa);
          }
        }
        saw_stage = true;
      }
    }
    EXPECT_TRUE(saw_stage) << "no state sample in stage " << k + 1;
  }
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->current_stage, static_cast<int>(fire_s.size()) - 1);
  EXPECT_EQ(status->planned_stages, static_cast<int>(fire_s.size()));
}

}  // namespace
}  // namespace pds::rostest
