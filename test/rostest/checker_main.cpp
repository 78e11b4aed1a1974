// main() of the rostest checkers: gtest inside a ROS node.
#include <gtest/gtest.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "pds_checker");
  ros::NodeHandle nh;  // keeps the node up for the whole test run
  return RUN_ALL_TESTS();
}
