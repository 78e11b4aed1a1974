// pds_bag_recorder: records the suite's topics without loss (see bag_recorder_ros.hpp).
#include <ros/ros.h>

#include <csignal>

#include "pds_replay/bag_recorder_ros.hpp"
#include "pds_ros/node_main_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "recorder");
  // `kill` and roslaunch (after SIGINT's grace period) send SIGTERM: shut down as on SIGINT, so the
  // bag is closed and readable.
  std::signal(SIGTERM, [](int) { ros::requestShutdown(); });
  return pds::rosio::runNode("pds_bag_recorder", [] {
    pds::rosio::BagRecorder recorder(ros::NodeHandle(), ros::NodeHandle("~"));
    return recorder.run();
  });
}
