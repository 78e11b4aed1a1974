// pds_replay: replays a drop record or bag in sim time (see replay_ros.hpp).
#include <ros/ros.h>

#include "pds_replay/replay_ros.hpp"
#include "pds_ros/node_main_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "replay");
  return pds::rosio::runNode("pds_replay", [] {
    pds::rosio::ReplayNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  });
}
