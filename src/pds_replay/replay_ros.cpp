#include "pds_replay/replay_ros.hpp"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>

#include <sstream>

#include "pds/DropRecordMeta.h"
#include "pds_common/input_error.hpp"
#include "pds_replay/record_bag_ros.hpp"
#include "pds_ros/clock_hold_ros.hpp"
#include "pds_ros/conversions_ros.hpp"
#include "pds_ros/params_ros.hpp"
#include "pds_ros/peer_watch_ros.hpp"
#include "pds_ros/wait_ros.hpp"

namespace pds::rosio {

namespace {
replay::DropRecord loadDrop(const ros::NodeHandle& pnh, std::string& source) {
  const std::string record = stringParam(pnh, "record", "");
  const std::string bag = stringParam(pnh, "bag", "");
  if (record.empty() == bag.empty())
    throw ParameterError(pnh.resolveName("record"),
                         "set exactly one of " + pnh.resolveName("record") + " (a drop record) and " +
                             pnh.resolveName("bag") + " (a bag)");
  const std::string param = pnh.resolveName(record.empty() ? "bag" : "record");
  source = record.empty() ? bag : record;
  try {
    return record.empty() ? recordFromBag(bag, stringParam(pnh, "bag_namespace", "")) : replay::readDropRecord(record);
  } catch (const InputError& e) {
    throw ParameterError(param, "'" + source + "' is unusable: " + e.what());
  }
}

bool isFinal(const std::string& state) { return state == "ended" || state == "stopped" || state == "failed"; }

// How often, following /clock, the replay checks that the clock's node is still there.
constexpr double kWatchPeriod_s = 0.25;
// A replay that cannot start stays up this long with its latched "failed" run_status, so
// listeners that are still connecting hear it.
constexpr double kFailureLinger_s = 1.0;
}  // namespace

ReplayNode::ReplayNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  status_pub_ = nh_.advertise<pds::RunStatus>("run_status", 1, true);
  replay::DropRecord record;
  try {
    record = loadDrop(pnh_, source_);
  } catch (const std::exception& e) {
    // A checker (test/rostest/run_checker.py) hears why, then the node exits with its error
    // (or, with ~exit_on_failure false, once shut down: a launch whose nodes are not required).
    pds::RunStatus s;
    s.state = "failed";
    s.ended_by = e.what();
    status_pub_.publish(s);
    if (!boolParam(pnh_, "exit_on_failure", true)) {
      ROS_FATAL_STREAM(e.what());
      ros::waitForShutdown();
    }
    ros::WallDuration(kFailureLinger_s).sleep();
    throw;
  }
  drive_clock_ = boolParam(pnh_, "drive_clock", false);
  realtime_factor_ = nonNegativeParam(pnh_, "realtime_factor", 0.0);
  end_with_ = stringParam(pnh_, "end_with", "");
  samples_ = std::make_unique<ReplaySamples>(std::move(record), stringParam(pnh_, "world_frame", "world"),
                                             stringParam(pnh_, "frame_prefix", "flight/"));
  state_pub_ = nh_.advertise<pds::PdsState>("state", 0);
  derived_pub_ = nh_.advertise<pds::FlightDerived>("derived", 0);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("vehicle/odom", 0);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 0);
  meta_pub_ = nh_.advertise<pds::DropRecordMeta>("record_meta", 1, true);
  std::vector<ros::Publisher> gate{state_pub_, derived_pub_, odom_pub_, tf_pub_, meta_pub_, status_pub_};
  if (drive_clock_) {
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 0);
    gate.push_back(clock_pub_);
  }
  std::optional<ClockHold> hold;  // a recorder waits for a valid time: the record's first
  if (drive_clock_) hold.emplace(clock_pub_, samples_->time(0));
  counts_.publish(meta_pub_, toMsg(samples_->record().meta));
  ROS_INFO_STREAM("replaying '" << samples_->record().meta.name << "' (" << samples_->size() << " samples, t = "
                                << samples_->time(0) << " .. " << samples_->time(samples_->size() - 1) << " s) from "
                                << source_ << (drive_clock_ ? ", driving /clock" : ", following /clock"));
  // No run_status before the gate: its first message tells a waiting simulation the replay is ready.
  waitForSubscribers(nh_, pnh_, gate);
}

void ReplayNode::publishStatus(const std::string& state, const std::string& ended_by) {
  pds::RunStatus s;
  const double t = next_ == 0 ? samples_->time(0) : samples_->time(next_ - 1);
  s.header.stamp = stampOf(t);
  s.state = state;
  s.scenario = samples_->record().meta.name;
  s.samples_published = static_cast<std::uint32_t>(next_);
  s.t_s = t;
  s.ended_by = ended_by;
  counts_.publishStatus(status_pub_, s);
}

void ReplayNode::publishSample(std::size_t i) {
  if (drive_clock_) {
    rosgraph_msgs::Clock c;
    c.clock = stampOf(samples_->time(i));
    counts_.publish(clock_pub_, c);
  }
  counts_.publish(state_pub_, samples_->state(i));
  counts_.publish(derived_pub_, samples_->derived(i));
  counts_.publish(odom_pub_, samples_->odometry(i));
  if (const auto frame = samples_->vehicleFrame(i)) {
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(*frame);
    counts_.publish(tf_pub_, tf);
  }
}

void ReplayNode::publishUpTo(double t_s) {
  for (; next_ < samples_->size() && samples_->time(next_) <= t_s; ++next_) publishSample(next_);
}

void ReplayNode::onClock(const rosgraph_msgs::Clock::ConstPtr& c) {
  if (clock_watch_.empty()) {
    try {
      clock_watch_ = PeerWatch(publishersOf("/clock"));  // the clock's node is up now
    } catch (const std::exception& e) {
      ROS_WARN_STREAM_ONCE("cannot watch the node driving /clock: " << e.what());
    }
  }
  last_clock_s_ = c->clock.toSec();
  publishUpTo(last_clock_s_);
}

void ReplayNode::checkClockSource() {
  const auto loss = clock_watch_.lost();
  // Seen twice in a row: the simulation's last messages can still be on their way when it exits.
  const std::string now = loss ? loss->who + " (" + loss->why + ")" : "";
  if (loss && now == clock_suspect_) {
    std::ostringstream msg;
    msg << loss->who << ", which drives /clock, stopped answering at t = " << last_clock_s_ << " s (" << loss->why
        << "): ending the replay";
    publishStatus("failed", msg.str());
    throw PeerLost(msg.str());
  }
  clock_suspect_ = now;
}

void ReplayNode::onSimulationStatus(const pds::RunStatus::ConstPtr& s) {
  if (isFinal(s->state)) simulation_end_s_ = s->t_s;
}

int ReplayNode::run() {
  publishStatus("running", "");
  if (drive_clock_) {
    const ros::WallTime wall0 = ros::WallTime::now();
    const double t0 = samples_->time(0);
    for (; next_ < samples_->size() && ros::ok(); ++next_) {
      if (realtime_factor_ > 0.0)
        ros::WallTime::sleepUntil(wall0 + ros::WallDuration((samples_->time(next_) - t0) / realtime_factor_));
      publishSample(next_);
    }
  } else {
    // Beside the simulation: each /clock tick releases the samples it has reached; the simulation's
    // end releases everything up to its last time (the last tick may not have arrived yet).
    clock_sub_ = nh_.subscribe("/clock", 0, &ReplayNode::onClock, this, ros::TransportHints().tcpNoDelay());
    if (!end_with_.empty()) end_sub_ = nh_.subscribe(end_with_, 1, &ReplayNode::onSimulationStatus, this);
    ros::WallTime next_check = ros::WallTime::now();
    while (next_ < samples_->size() && ros::ok() && !simulation_end_s_) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.1));
      if (!simulation_end_s_ && ros::WallTime::now() > next_check) {
        next_check = ros::WallTime::now() + ros::WallDuration(kWatchPeriod_s);
        checkClockSource();
      }
    }
    if (simulation_end_s_) publishUpTo(*simulation_end_s_);
  }
  const bool complete = next_ == samples_->size();
  publishStatus(complete ? "ended" : "stopped",
                complete ? "end of record" : simulation_end_s_ ? "end of the simulation" : "shutdown");
  ROS_INFO_STREAM("replay '" << samples_->record().meta.name << "' " << (complete ? "ended" : "stopped") << " after "
                             << next_ << " samples");
  awaitEnd(nh_, pnh_);
  return 0;
}

}  // namespace pds::rosio
