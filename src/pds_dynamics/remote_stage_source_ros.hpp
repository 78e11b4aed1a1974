// The dynamics node's StageSource: asks the pds_staging node instead of a local sequencer. Each
// update() is one lockstep exchange (a StagingRequest, then the StagingStatus with the same seq),
// waited for on a callback queue of its own, so the Simulator sees exactly the answers a
// LocalStageSource would give and a ROS run equals the batch run.
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>

#include <cstdint>
#include <optional>

#include "pds/StagingStatus.h"
#include "pds_dynamics/stage_source.hpp"

namespace pds::rosio {

class RemoteStageSource : public dynamics::StageSource {
 public:
  // Starts a new run on the staging node (a reset request) and waits for its answer: the initial
  // area and the first timed start. timeout_s bounds every exchange (wall time).
  RemoteStageSource(const ros::NodeHandle& nh, double timeout_s, double t0_s);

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

  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;  // only the staging answers: waiting on it cannot deadlock the node
  ros::Publisher request_pub_;
  ros::Subscriber status_sub_;
  double timeout_s_;
  std::uint64_t seq_;
  std::uint32_t answers_ = 0;
  std::optional<pds::StagingStatus> answer_;
  pds::StagingStatus last_;
  staging::StageSchedule realised_;
  std::optional<double> next_timed_start_;
};

}  // namespace pds::rosio
