// The pds_bag_recorder node: records the suite's topics to a bag without losing a message and
// knows when it holds a whole drop. rosbag record subscribes with a queue of 100 and drops
// messages when a drop runs faster than it drains them; this recorder's queues are unbounded,
// and each watched run's final RunStatus says how many messages of each topic to expect.
//   parameters ~bag (path; written as BAG.partial and renamed when complete), ~regex (topics to
//              record, default "/pds/.*|/flight/.*|/tf|/tf_static"), ~exclude (default
//              "/pds/staging/request"), ~complete_when (RunStatus topics, e.g. /pds/run_status;
//              empty: record until shut down), ~discovery_period_s (0.1), ~chunk_threshold_bytes
//              (65536), ~watch_period_s (0.25)
//   publishes  status (pds/RunStatus, latched: "recording", then "complete" once the bag is closed)
// Under sim time (use_sim_time) it subscribes only once /clock runs, so the bag starts with the
// drop: its start time is the first sample's, the scenario's start in time since vehicle release.
// Faults: on shutdown (SIGINT, or SIGTERM, which the node turns into a shutdown) before the end,
// the bag is closed, so it is indexed and readable, and kept as BAG.partial. So it is when the
// node publishing a watched RunStatus topic is found gone before its final status (checked every
// ~watch_period_s): then the node logs ROS_FATAL naming that node and exits 1. A recorder killed
// with SIGKILL cannot close its bag: BAG.partial then has no index, and `rosbag reindex
// BAG.partial` recovers every chunk but the one that was open (at most ~chunk_threshold_bytes).
#pragma once

#include <ros/node_handle.h>
#include <ros/wall_timer.h>
#include <rosbag/bag.h>
#include <topic_tools/shape_shifter.h>

#include <boost/regex.hpp>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pds/RunStatus.h"
#include "pds_ros/peer_watch_ros.hpp"

namespace pds::rosio {

class BagRecorder {
 public:
  // Opens BAG.partial. Throws ParameterError naming the parameter for a bad path or expression.
  BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  // Records until complete (then closes the bag, reports and stays up until shut down) or until
  // shut down (then keeps BAG.partial and returns 1 when runs were watched; throws PeerLost when a
  // watched run's node was lost).
  int run();

 private:
  void discover(const ros::WallTimerEvent&);
  void onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& e, const std::string& topic);
  bool complete() const;
  void finish();
  void publishStatus(const std::string& state);
  // Ends the recording when a watched run's node is gone before its final status.
  void watchRuns(const ros::WallTimerEvent&);

  ros::NodeHandle nh_;
  std::filesystem::path bag_path_, partial_path_;
  boost::regex include_, exclude_;
  std::vector<std::string> complete_when_;
  rosbag::Bag bag_;
  bool finished_ = false;
  std::map<std::string, ros::Subscriber> subs_;
  std::map<std::string, std::uint32_t> counts_;
  std::map<std::string, pds::RunStatus> finals_;
  ros::Publisher status_pub_;
  ros::WallTimer discovery_, watch_timer_;
  std::map<std::string, PeerWatch> watches_;  // per complete_when topic, its publishers
  std::string suspect_, lost_;
};

}  // namespace pds::rosio
