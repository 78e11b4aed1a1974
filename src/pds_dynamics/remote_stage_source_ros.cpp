#include "pds_dynamics/remote_stage_source_ros.hpp"

#include <ros/ros.h>

#include <sstream>
#include <stdexcept>

#include "pds/StagingRequest.h"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace {
constexpr double kPollPeriod_s = 0.05;
}

RemoteStageSource::RemoteStageSource(const ros::NodeHandle& nh, double timeout_s, double t0_s)
    : nh_(nh), timeout_s_(timeout_s),
      // Unique per run, so an answer latched for an earlier run is never taken for this one's.
      seq_(ros::WallTime::now().toNSec()) {
  // Latched both ways: a request or answer sent before the connection is up arrives when it is.
  request_pub_ = nh_.advertise<pds::StagingRequest>("staging/request", 0, true);
  ros::SubscribeOptions ops;
  ops.init<pds::StagingStatus>("staging/status", 0, [this](const pds::StagingStatus::ConstPtr& m) {
    if (m->seq == seq_) answer_ = *m;
  });
  ops.callback_queue = &queue_;
  ops.transport_hints = ros::TransportHints().tcpNoDelay();
  status_sub_ = nh_.subscribe(ops);
  exchange(true, t0_s, 0.0);
}

std::vector<staging::StageEvent> RemoteStageSource::update(double t_s, const staging::FlightCondition& condition) {
  return firedFromMsg(exchange(false, t_s, condition.dynamic_pressure_pa));
}

const pds::StagingStatus& RemoteStageSource::exchange(bool reset, double t_s, double q_pa) {
  pds::StagingRequest req;
  req.seq = ++seq_;
  req.reset = reset;
  req.t_s = t_s;
  req.dynamic_pressure_pa = q_pa;
  answer_.reset();
  request_pub_.publish(req);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s_);
  while (!answer_) {
    if (!ros::ok()) throw std::runtime_error("shut down while waiting for the staging node");
    if (ros::WallTime::now() > deadline) {
      std::ostringstream msg;
      msg << "no answer from the staging node (pds_staging, " << status_sub_.getTopic() << ") within " << timeout_s_
          << " s to the request at t = " << t_s << " s on " << request_pub_.getTopic()
          << ": is pds_staging running with the same scenario?";
      throw std::runtime_error(msg.str());
    }
    queue_.callAvailable(ros::WallDuration(kPollPeriod_s));
  }
  if (!answer_->error.empty())
    throw std::runtime_error("the staging node refused the request at t = " + std::to_string(t_s) +
                             " s: " + answer_->error);
  ++answers_;
  last_ = *answer_;
  realised_ = realisedFromMsg(last_);  // assigned in place: the Simulator holds a reference to it
  next_timed_start_ = last_.has_next_timed_start ? std::optional<double>(last_.next_timed_start_s) : std::nullopt;
  return last_;
}

}  // namespace pds::rosio
