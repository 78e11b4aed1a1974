// Holds sim time at the start of a drop while a node that drives /clock waits for its listeners:
// nodes under use_sim_time (rosbag record among them) do not subscribe before they have seen a
// valid time. Publishes /clock = t0 periodically from a thread of its own until destroyed.
#pragma once

#include <ros/publisher.h>

#include <atomic>
#include <thread>

namespace pds::rosio {

class ClockHold {
 public:
  // ROS takes time 0 for "no time yet": a drop starting at 0 s is held at 1 ns.
  ClockHold(ros::Publisher clock_pub, double t0_s);
  ~ClockHold();
  ClockHold(const ClockHold&) = delete;
  ClockHold& operator=(const ClockHold&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace pds::rosio
