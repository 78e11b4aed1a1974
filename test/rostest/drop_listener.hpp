// What every rostest checker needs: the messages of one drop (states, record metadata and run
// status of a namespace), and a wait that spins until the run's final RunStatus has arrived
// together with every state (and, for waitForEndWithMeta, every record_meta) it counts. The wait
// polls the callback queue; it never sleeps for a fixed time.
#pragma once

#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pds/DropRecordMeta.h"
#include "pds/PdsState.h"
#include "pds/RunStatus.h"

namespace pds::rostest {

inline bool isFinal(const std::string& state) { return state == "ended" || state == "stopped" || state == "failed"; }

class DropListener {
 public:
  explicit DropListener(const std::string& ns) : nh_(ns) {
    // Queue 0: unbounded, a fast drop loses nothing on the way into the checker.
    state_sub_ = nh_.subscribe<pds::PdsState>("state", 0, [this](const pds::PdsState::ConstPtr& s) {
      states_.push_back(*s);
    });
    status_sub_ = nh_.subscribe<pds::RunStatus>("run_status", 1, [this](const pds::RunStatus::ConstPtr& s) {
      if (isFinal(s->state)) final_ = *s;
    });
    meta_sub_ = nh_.subscribe<pds::DropRecordMeta>("record_meta", 0, [this](const pds::DropRecordMeta::ConstPtr& m) {
      meta_ = *m;
      ++metas_;
    });
  }

  // Spins until `done()` holds, with a wall-time limit.
  static ::testing::AssertionResult spinUntil(const std::function<bool()>& done, double timeout_s,
                                              const std::string& what) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (!done()) {
      if (!ros::ok()) return ::testing::AssertionFailure() << "shut down while waiting for " << what;
      if (ros::WallTime::now() > deadline)
        return ::testing::AssertionFailure() << "no " << what << " within " << timeout_s << " s";
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    }
    return ::testing::AssertionSuccess();
  }

  // The run is over and every state it published has arrived.
  ::testing::AssertionResult waitForEnd(double timeout_s) {
    return spinUntil([this] { return final_ && states_.size() >= final_->samples_published; }, timeout_s,
                     "final run_status with all its states on " + nh_.resolveName("state"));
  }

  // waitForEnd, and every record_meta the final status counts has arrived (the last one carries
  // the fire times of the stages). A listener that subscribed after the run's first record_meta
  // (a launch that does not gate the dynamics on record_meta) gets fewer and is told so.
  ::testing::AssertionResult waitForEndWithMeta(double timeout_s) {
    const ros::WallTime start = ros::WallTime::now();
    if (auto ended = waitForEnd(timeout_s); !ended) return ended;
    const std::string topic = nh_.resolveName("record_meta");
    std::uint32_t expected = 0;
    for (std::size_t i = 0; i < final_->topics.size() && i < final_->counts.size(); ++i)
      if (final_->topics[i] == topic) expected = final_->counts[i];
    if (expected == 0) return ::testing::AssertionFailure() << "the final run status counts no " << topic;
    return spinUntil([this, expected] { return metas_ >= expected; },
                     std::max(0.0, timeout_s - (ros::WallTime::now() - start).toSec()),
                     "all " + std::to_string(expected) + " " + topic + " messages of the run (gate the dynamics " +
                         "on it: /pds/dynamics/wait_for_subscribers [state, record_meta])");
  }

  const std::vector<pds::PdsState>& states() const { return states_; }
  // The last record_meta heard (waitForEndWithMeta: the run's last).
  const pds::DropRecordMeta& meta() const { return meta_; }
  const pds::RunStatus& finalStatus() const { return *final_; }
  ros::NodeHandle& nodeHandle() { return nh_; }

 private:
  ros::NodeHandle nh_;
  ros::Subscriber state_sub_, status_sub_, meta_sub_;
  std::vector<pds::PdsState> states_;
  pds::DropRecordMeta meta_;
  std::uint32_t metas_ = 0;
  std::optional<pds::RunStatus> final_;
};

// A checker parameter that must be set (the .test file states every expectation).
template <class T>
T requiredParam(const std::string& name) {
  T value{};
  const ros::NodeHandle pnh("~");
  if (!pnh.hasParam(name))
    ADD_FAILURE() << "checker parameter ~" << name << " is not set";
  else if (!pnh.getParam(name, value))
    ADD_FAILURE() << "checker parameter ~" << name << " has a value of the wrong type (roslaunch reads 1e9 as text: "
                  << "write 1.0e9)";
  return value;
}

}  // namespace pds::rostest
