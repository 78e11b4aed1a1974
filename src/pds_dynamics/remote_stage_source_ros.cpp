#include "pds_dynamics/remote_stage_source_ros.hpp"

#include <ros/ros.h>

#include <sstream>
#include <stdexcept>

#include "pds/StagingRequest.h"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace {
constexpr double kPollPeriod_s = 0.05;
// An answer normally takes well under a millisecond; one this late has the staging node's
// liveness checked (again at this period) while the bounded wait goes on.
constexpr double kProbePeriod_s = 0.2;
}  // namespace

RemoteStageSource::RemoteStageSource(const ros::NodeHandle& nh, double start_timeout_s, double answer_timeout_s,
                                     double t0_s)
    : nh_(nh), start_timeout_s_(start_timeout_s), answer_timeout_s_(answer_timeout_s),
      // Unique per run, so an answer latched for an earlier run is never taken for this one's.
      seq_(ros::WallTime::now().toNSec()) {
  // Latched both ways: a request or answer sent before the connection is up arrives when it is.
  request_pub_ = nh_.advertise<pds::StagingRequest>("staging/request", 0, true);
  ros::SubscribeOptions ops;
  ops.initByFullCallbackType<const ros::MessageEvent<const pds::StagingStatus>&>(
      "staging/status", 0, [this](const ros::MessageEvent<const pds::StagingStatus>& e) { onStatus(e); });
  ops.callback_queue = &queue_;
  ops.transport_hints = ros::TransportHints().tcpNoDelay();
  status_sub_ = nh_.subscribe(ops);
  exchange(true, t0_s, 0.0);
  if (!answerer_.empty()) watch_ = PeerWatch({answerer_});
}

void RemoteStageSource::onStatus(const ros::MessageEvent<const pds::StagingStatus>& e) {
  if (e.getConstMessage()->seq != seq_) return;
  answer_ = *e.getConstMessage();
  answerer_ = e.getPublisherName();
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
  const ros::WallTime asked = ros::WallTime::now();
  const double timeout_s = reset ? start_timeout_s_ : answer_timeout_s_;
  ros::WallTime next_probe = asked + ros::WallDuration(kProbePeriod_s);
  while (!answer_) {
    if (!ros::ok()) throw std::runtime_error("shut down while waiting for the staging node");
    const ros::WallTime now = ros::WallTime::now();
    if (reset && now > asked + ros::WallDuration(timeout_s)) {
      std::ostringstream msg;
      msg << "no answer from the staging node (pds_staging, " << status_sub_.getTopic() << ") within " << timeout_s
          << " s to the request at t = " << t_s << " s on " << request_pub_.getTopic()
          << ": is pds_staging running with the same scenario?";
      throw std::runtime_error(msg.str());
    }
    if (!reset) {
      std::optional<PeerLoss> loss;
      if (now > next_probe) {
        next_probe = now + ros::WallDuration(kProbePeriod_s);
        loss = watch_.lost();
      }
      if (loss || now > asked + ros::WallDuration(timeout_s)) {
        std::ostringstream msg;
        msg << (loss ? loss->who : "node " + answerer_) << " stopped answering at t = " << t_s << " s (";
        if (loss)
          msg << loss->why;
        else
          msg << "no stage update for " << timeout_s << " s";
        msg << " on " << status_sub_.getTopic() << "): ending the drop";
        throw PeerLost(msg.str());
      }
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
