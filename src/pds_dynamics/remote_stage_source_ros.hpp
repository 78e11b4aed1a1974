// The dynamics node's StageSource: asks the pds_staging node instead of a local sequencer. Each
// update() is one lockstep exchange (a StagingRequest, then the StagingStatus with the same seq),
// waited for on a callback queue of its own, so the Simulator sees exactly the answers a
// LocalStageSource would give and a ROS run equals the batch run.
#pragma once

#include <ros/callback_queue.h>
#include <ros/message_event.h>
#include <ros/node_handle.h>

#include <cstdint>
#include <optional>
#include <string>

#include "pds/StagingStatus.h"
#include "pds_dynamics/stage_source.hpp"
#include "pds_ros/peer_watch_ros.hpp"

namespace pds::rosio {

class RemoteStageSource : public dynamics::StageSource {
 public:
  // Starts a new run on the staging node (a reset request) and waits for its answer: the initial
  // area and the first timed start. start_timeout_s bounds that first exchange (the staging node
  // may still be starting), answer_timeout_s every later one (wall time). During the drop a late
  // answer also has the answering node's liveness checked, so a killed staging node ends the
  // drop at once with a PeerLost naming it.
  RemoteStageSource(const ros::NodeHandle& nh, double start_timeout_s, double answer_timeout_s, double t0_s);

  std::vector<staging::StageEvent> update(double t_s, const staging::FlightCondition& condition) override;
  std::optional<double> nextTimedStart() const override { return next_timed_start_; }
  const staging::StageSchedule& realised() const override { return realised_; }

  // The last status the staging node sent (current stage, area, sequencer state).
  const pds::StagingStatus& lastStatus() const { return last_; }
  // Answers received so far: the staging node published as many on statusTopic().
  std::uint32_t answers() const { return answers_; }
  std::string statusTopic() const { return status_sub_.getTopic(); }

 private:
  const pds::StagingStatus& exchange(bool reset, double t_s, double q_pa);
  void onStatus(const ros::MessageEvent<const pds::StagingStatus>& e);

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;  // only the staging answers: waiting on it cannot deadlock the node
  ros::Publisher request_pub_;
  ros::Subscriber status_sub_;
  double start_timeout_s_, answer_timeout_s_;
  std::string answerer_;  // the node that answered the reset, watched during the drop
  PeerWatch watch_;
  std::uint64_t seq_;
  std::uint32_t answers_ = 0;
  std::optional<pds::StagingStatus> answer_;
  pds::StagingStatus last_;
  staging::StageSchedule realised_;
  std::optional<double> next_timed_start_;
};

}  // namespace pds::rosio
