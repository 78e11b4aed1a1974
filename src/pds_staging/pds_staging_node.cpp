// pds_staging: the staging sequencer node (see staging_ros.hpp).
#include <ros/ros.h>

#include "pds_ros/node_main_ros.hpp"
#include "pds_staging/staging_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "staging");
  return pds::rosio::runNode("pds_staging", [] {
    pds::rosio::StagingNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
    return 0;
  });
}
