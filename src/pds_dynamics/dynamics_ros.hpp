// The pds_dynamics node: integrates the drop with the core Simulator (SUNDIALS), exactly as the
// batch pds_sim does, with the stage source answered by the pds_staging node (lockstep) and the
// aero table and effects taken once from the pds_aero node's latched topic. Drives sim time (/clock) as fast as
// the computation allows, or at ~realtime_factor x real time when that is > 0.
//   publishes  everything DropPublisher lists, plus record_meta (pds/DropRecordMeta, latched;
//              republished as stages fire) and run_status (pds/RunStatus, latched; the final one
//              carries per-topic message counts, the staging node's answers and events included)
//   parameters scenario, overlays, ~world_frame ("world"), ~realtime_factor (0), ~marker_rate_hz
//              (10), ~aero_timeout_s (30), ~staging_timeout_s (30: the first answer, at start),
//              ~staging_answer_timeout_s (2: every answer during the drop), start gate (wait_ros.hpp:
//              ~wait_for_subscribers, ~wait_for_topics, ~wait_timeout_s), and the end:
//              ~exit_at_end (true; false: stay up until shut down), ~end_after_topics (RunStatus
//              topics, e.g. a recorder's, that must report "complete" before the exit), ~linger_s
//              (0.5 s before the exit, so queues to slow listeners drain)
// Faults: a staging node that stops answering during the drop (no answer within
// ~staging_answer_timeout_s, or its process found gone while an answer is late) and an aero node
// whose process is gone (checked 4 times a second of wall time) end the drop: a "failed" run_status,
// then ROS_FATAL naming the node and a non-zero exit, even with ~exit_at_end false.
#pragma once

#include <ros/node_handle.h>

#include <memory>
#include <string>

#include "pds_dynamics/drop_publisher_ros.hpp"
#include "pds_dynamics/remote_stage_source_ros.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_ros/peer_watch_ros.hpp"
#include "pds_ros/topic_counts_ros.hpp"

namespace pds::rosio {

class DynamicsNode {
 public:
  // Loads the scenario, takes the aero table, starts a run on the staging node and waits for the
  // start gate. Throws ParameterError / std::runtime_error with what was missing.
  DynamicsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  // Integrates and publishes the drop; returns the exit code once it ended.
  int run();

 private:
  void takeAeroTable(double timeout_s);
  void publishStatus(const std::string& state, const std::string& ended_by);
  void publishRealisedStages();
  // Throws PeerLost when the aero node's process is gone.
  void checkAeroNode(double t_s) const;

  ros::NodeHandle nh_, pnh_;
  dynamics::Scenario scenario_;
  double realtime_factor_ = 0.0;
  std::uint32_t table_revision_ = 0;
  TopicCounts counts_;
  std::unique_ptr<DropPublisher> out_;
  const RemoteStageSource* stages_ = nullptr;  // owned by sim_
  std::unique_ptr<dynamics::Simulator> sim_;
  replay::DropRecordMeta meta_;
  std::size_t events_seen_ = 0;
  std::uint32_t samples_ = 0;
  double last_t_s_ = 0.0;
  ros::Publisher meta_pub_, status_pub_;
  ros::Subscriber table_sub_;
  PeerWatch aero_watch_;
};

}  // namespace pds::rosio
