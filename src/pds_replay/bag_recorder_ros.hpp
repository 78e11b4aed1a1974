// The pds_bag_recorder node: records the suite's topics to a bag without losing a message and
// knows when it holds a whole drop. rosbag record subscribes with a queue of 100 and drops
// messages when a drop runs faster than it drains them; this recorder's queues are unbounded,
// and each watched run's final RunStatus says how many messages of each topic to expect.
//   parameters ~bag (path; written as BAG.partial and renamed when complete), ~regex (topics to
//              record, default "/pds/.*|/flight/.*|/tf|/tf_static"), ~exclude (default
//              "/pds/staging/request"), ~complete_when (RunStatus topics, e.g. /pds/run_status;
//              empty: record until shut down), ~discovery_period_s (0.1)
//   publishes  status (pds/RunStatus, latched: "recording", then "complete" once the bag is closed)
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

namespace pds::rosio {

class BagRecorder {
 public:
  // Opens BAG.partial. Throws ParameterError naming the parameter for a bad path or expression.
  BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  // Records until complete (then closes the bag, reports and stays up until shut down) or until
  // shut down (then keeps BAG.partial and returns 1 when runs were watched).
  int run();

 private:
  void discover(const ros::WallTimerEvent&);
  void onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& e, const std::string& topic);
  bool complete() const;
  void finish();
  void publishStatus(const std::string& state);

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
  ros::WallTimer discovery_;
};

}  // namespace pds::rosio
