#include "pds_ros/clock_hold_ros.hpp"

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <algorithm>

namespace pds::rosio {

namespace {
constexpr double kPeriod_s = 0.05;
constexpr double kMinValidTime_s = 1e-9;
}  // namespace

ClockHold::ClockHold(ros::Publisher clock_pub, double t0_s) {
  rosgraph_msgs::Clock c;
  c.clock = ros::Time(std::max(t0_s, kMinValidTime_s));
  thread_ = std::thread([this, clock_pub, c] {
    while (!stop_ && ros::ok()) {
      clock_pub.publish(c);
      ros::WallDuration(kPeriod_s).sleep();
    }
  });
}

ClockHold::~ClockHold() {
  stop_ = true;
  thread_.join();
}

}  // namespace pds::rosio
