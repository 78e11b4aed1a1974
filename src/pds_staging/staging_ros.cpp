#include "pds_staging/staging_ros.hpp"

#include <ros/ros.h>

#include "pds_ros/conversions_ros.hpp"
#include "pds_ros/params_ros.hpp"
#include "pds_ros/wait_ros.hpp"

namespace pds::rosio {

StagingNode::StagingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh) {
  const dynamics::Scenario scenario = scenarioFromParams(nh_, pnh);
  planned_ = scenario.schedule;
  sequencer_.emplace(planned_);
  status_pub_ = nh_.advertise<pds::StagingStatus>("staging/status", 0, true);
  events_pub_ = nh_.advertise<pds::StageEvent>("staging/events", 0);
  ROS_INFO_STREAM("staging '" << scenario.name << "': " << planned_.stages.size() << " stages from "
                              << scenario.source);
  waitForSubscribers(nh_, pnh, {status_pub_, events_pub_});
  // Requests are taken only now, so every listener named in the gate sees every answer.
  request_sub_ = nh_.subscribe("staging/request", 0, &StagingNode::onRequest, this,
                               ros::TransportHints().tcpNoDelay());
}

void StagingNode::onRequest(const pds::StagingRequest::ConstPtr& req) {
  if (!req->reset && req->seq <= last_seq_) {
    // A latched request delivered again (a reconnection): answer it again, advance nothing.
    if (req->seq == last_seq_) status_pub_.publish(last_status_);
    return;
  }
  last_seq_ = req->seq;
  last_status_ = serve(*req);
  for (const auto& e : last_status_.fired) events_pub_.publish(e);
  status_pub_.publish(last_status_);
}

pds::StagingStatus StagingNode::serve(const pds::StagingRequest& req) {
  if (req.reset) {
    sequencer_.emplace(planned_);
    ROS_INFO_STREAM("new run from t = " << req.t_s << " s");
    return toStatusMsg(*sequencer_, req.seq, req.t_s, {});
  }
  try {
    const auto fired = sequencer_->update(req.t_s, {req.dynamic_pressure_pa});
    for (const auto& e : fired)
      ROS_INFO_STREAM("stage " << e.stage_index + 1 << " fired at t = " << e.fired_s << " s ("
                               << triggerName(planned_, e.stage_index) << " trigger)");
    return toStatusMsg(*sequencer_, req.seq, req.t_s, fired);
  } catch (const std::exception& e) {
    pds::StagingStatus refused = last_status_;
    refused.seq = req.seq;
    refused.fired.clear();
    refused.error = e.what();
    ROS_ERROR_STREAM("request at t = " << req.t_s << " s refused: " << e.what());
    return refused;
  }
}

}  // namespace pds::rosio
