// pds_aero: the aero database node (see aero_ros.hpp).
#include <ros/ros.h>

#include "pds_aero/aero_ros.hpp"
#include "pds_ros/node_main_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "aero");
  return pds::rosio::runNode("pds_aero", [] {
    pds::rosio::AeroNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
    return 0;
  });
}
