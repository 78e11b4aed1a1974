// pds_dynamics: the drop integration node (see dynamics_ros.hpp).
#include <ros/ros.h>

#include "pds_dynamics/dynamics_ros.hpp"
#include "pds_ros/node_main_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "dynamics");
  return pds::rosio::runNode("pds_dynamics", [] {
    pds::rosio::DynamicsNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  });
}
