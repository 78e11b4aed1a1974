// pds_bag_recorder: records the suite's topics without loss (see bag_recorder_ros.hpp).
#include <ros/ros.h>

#include "pds_replay/bag_recorder_ros.hpp"
#include "pds_ros/node_main_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "recorder");
  return pds::rosio::runNode("pds_bag_recorder", [] {
    pds::rosio::BagRecorder recorder(ros::NodeHandle(), ros::NodeHandle("~"));
    return recorder.run();
  });
}
