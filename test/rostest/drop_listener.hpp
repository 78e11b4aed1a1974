// What every rostest checker needs: the messages of one drop (states and run status of a
// namespace), and a wait that spins until the run's final RunStatus has arrived together with
// every state it counts. The wait polls the callback queue; it never sleeps for a fixed time.
#pragma once

#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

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

  const std::vector<pds::PdsState>& states() const { return states_; }
  const pds::RunStatus& finalStatus() const { return *final_; }
  ros::NodeHandle& nodeHandle() { return nh_; }

 private:
  ros::NodeHandle nh_;
  ros::Subscriber state_sub_, status_sub_;
  std::vector<pds::PdsState> states_;
  std::optional<pds::RunStatus> final_;
};

// A checker parameter that must be set (the .test file states every expectation).
template <class T>
T requiredParam(const std::string& name) {
  T value{};
  if (!ros::NodeHandle("~").getParam(name, value)) ADD_FAILURE() << "checker parameter ~" << name << " is not set";
  return value;
}

}  // namespace pds::rostest
