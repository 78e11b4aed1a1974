// The pds_replay node: plays a drop record (spec drop-record.md) or a bag in sim time, on the
// simulation's message types, under its own namespace (launch it in /flight), plus what the study
// derives from the vehicle's data (pds::replay::reduceFlight).
//   publishes  state (pds/PdsState; NaN where the record cannot know), derived (pds/FlightDerived),
//              vehicle/odom (nav_msgs/Odometry), /tf (world -> flight/vehicle), record_meta
//              (latched), run_status (latched; first sent once the start gate has passed, the final
//              one with per-topic counts), and /clock when it drives the clock
//   parameters ~record (a record's .csv, .yaml or stem) or ~bag (+ ~bag_namespace, default: the
//              first of /flight and /pds the bag holds); ~drive_clock (false: follow /clock, so
//              it runs beside the simulation on one time axis; true: publish /clock itself);
//              ~end_with (following /clock: a RunStatus topic, e.g. /pds/run_status, whose final
//              state ends the replay at that run's last time); ~realtime_factor (0: as fast as
//              possible; with drive_clock); ~world_frame ("world"); ~frame_prefix ("flight/");
//              start gate and end as pds_dynamics (wait_ros.hpp)
// Faults: a record or bag that cannot be read: a latched "failed" run_status naming it (for
// checkers), then ROS_FATAL naming it and exit 2 (with ~exit_on_failure false, default true: only
// once shut down, so a checker in a launch without required nodes surely hears it). Following /clock, a clock node (the simulation) found gone before its run ended (checked
// 4 times a second of wall time) ends the replay with a "failed" run_status, ROS_FATAL naming the
// node and a non-zero exit.
#pragma once

#include <ros/node_handle.h>
#include <rosgraph_msgs/Clock.h>

#include <memory>
#include <optional>

#include "pds/RunStatus.h"
#include "pds_replay/replay_samples_ros.hpp"
#include "pds_ros/peer_watch_ros.hpp"
#include "pds_ros/topic_counts_ros.hpp"

namespace pds::rosio {

class ReplayNode {
 public:
  // Reads the record and waits for the start gate. Throws ParameterError naming the parameter when
  // the record or bag is unusable.
  ReplayNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  int run();

 private:
  void publishUpTo(double t_s);
  void publishSample(std::size_t i);
  void publishStatus(const std::string& state, const std::string& ended_by);
  void onClock(const rosgraph_msgs::Clock::ConstPtr& c);
  void onSimulationStatus(const pds::RunStatus::ConstPtr& s);
  // Throws PeerLost when the node driving /clock is gone.
  void checkClockSource();

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<ReplaySamples> samples_;
  std::string source_;
  bool drive_clock_ = false;
  double realtime_factor_ = 0.0;
  std::string end_with_;
  std::optional<double> simulation_end_s_;
  PeerWatch clock_watch_;
  double last_clock_s_ = 0.0;
  std::string clock_suspect_;
  std::size_t next_ = 0;
  TopicCounts counts_;
  ros::Publisher state_pub_, derived_pub_, odom_pub_, tf_pub_, meta_pub_, status_pub_, clock_pub_;
  ros::Subscriber clock_sub_, end_sub_;
};

}  // namespace pds::rosio
