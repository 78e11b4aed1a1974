#include "pds_ros/wait_ros.hpp"

#include <topic_tools/shape_shifter.h>

#include <ros/ros.h>
#include <sstream>

#include "pds/RunStatus.h"
#include "pds_ros/launch_end_ros.hpp"
#include "pds_ros/params_ros.hpp"
#include "pds_ros/peer_watch_ros.hpp"

namespace pds::rosio {

namespace {
constexpr double kDefaultWaitTimeout_s = 60.0;
// How often a waiting node re-checks its subscriber counts (a poll of a condition, not a delay).
constexpr double kPollPeriod_s = 0.005;
// Not a synchronisation: listeners wait for run_status and count samples, and a recorder is waited
// for explicitly (~end_after_topics). This only lets queues to slow listeners drain before exit.
constexpr double kDefaultLinger_s = 0.5;
constexpr double kPeerCheckPeriod_s = 0.25;

struct Need {
  ros::Publisher publisher;
  unsigned count;
};

std::vector<Need> parseNeeds(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                             const std::vector<ros::Publisher>& publishers) {
  const std::string param = pnh.resolveName("wait_for_subscribers");
  std::vector<Need> needs;
  const auto entries = stringListParam(pnh, "wait_for_subscribers");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::string topic = entries[i];
    unsigned count = 1;
    const auto colon = topic.rfind(':');
    if (colon != std::string::npos) {
      try {
        const int n = std::stoi(topic.substr(colon + 1));
        if (n < 1) throw std::invalid_argument("count");
        count = static_cast<unsigned>(n);
      } catch (const std::exception&) {
        throw ParameterError(param + "[" + std::to_string(i) + "]",
                             "expected TOPIC or TOPIC:N with N >= 1, got '" + entries[i] + "'");
      }
      topic = topic.substr(0, colon);
    }
    const std::string resolved = nh.resolveName(topic);
    bool found = false;
    std::ostringstream known;
    for (const ros::Publisher& p : publishers) {
      known << " " << p.getTopic();
      if (p.getTopic() == resolved) {
        needs.push_back({p, count});
        found = true;
      }
    }
    if (!found)
      throw ParameterError(param + "[" + std::to_string(i) + "]",
                           "'" + resolved + "' is not a topic this node publishes; it publishes:" + known.str());
  }
  return needs;
}
}  // namespace

void waitForSubscribers(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                        const std::vector<ros::Publisher>& publishers) {
  const std::vector<Need> needs = parseNeeds(nh, pnh, publishers);
  if (needs.empty()) return;
  const double timeout_s = positiveParam(pnh, "wait_timeout_s", kDefaultWaitTimeout_s);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (true) {
    std::ostringstream missing;
    for (const Need& n : needs)
      if (n.publisher.getNumSubscribers() < n.count)
        missing << " " << n.publisher.getTopic() << " (" << n.publisher.getNumSubscribers() << " of " << n.count << ")";
    if (missing.str().empty()) return;
    if (!ros::ok()) throw std::runtime_error("shut down while waiting for subscribers to" + missing.str());
    if (ros::WallTime::now() > deadline)
      throw std::runtime_error("no subscribers after " + std::to_string(timeout_s) + " s (" +
                               pnh.resolveName("wait_timeout_s") + ") on" + missing.str());
    ROS_INFO_STREAM_THROTTLE(5.0, "waiting for subscribers to" << missing.str());
    ros::WallDuration(kPollPeriod_s).sleep();
  }
}

void waitForTopics(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  const auto topics = stringListParam(pnh, "wait_for_topics");
  if (topics.empty()) return;
  const double timeout_s = positiveParam(pnh, "wait_timeout_s", kDefaultWaitTimeout_s);
  for (const std::string& t : topics) {
    ROS_INFO_STREAM("waiting for a message on " << nh.resolveName(t));
    const auto m = waitForMessageWall<topic_tools::ShapeShifter>(nh, t, timeout_s);
    if (!m)
      throw std::runtime_error("no message on " + nh.resolveName(t) + " within " + std::to_string(timeout_s) + " s (" +
                               pnh.resolveName("wait_for_topics") + ")");
    if (m->getDataType() == ros::message_traits::datatype<pds::RunStatus>())
      if (const auto status = m->instantiate<pds::RunStatus>(); status && status->state == "failed")
        throw std::runtime_error(nh.resolveName(t) + " reports a failed run instead of a ready one: " + status->ended_by);
  }
}

void awaitEnd(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, bool may_stay_up, bool succeeded) {
  const bool end_launch = boolParam(pnh, "end_launch", false);
  const double timeout_s = positiveParam(pnh, "wait_timeout_s", kDefaultWaitTimeout_s);
  const double linger_s = nonNegativeParam(pnh, "linger_s", kDefaultLinger_s);
  for (const std::string& topic : stringListParam(pnh, "end_after_topics")) {
    ROS_INFO_STREAM("waiting for " << nh.resolveName(topic) << " to report complete");
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    // A recorder that is gone will not report: stop waiting for it.
    PeerWatch watch;
    try {
      watch = PeerWatch(publishersOf(nh.resolveName(topic)));
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("cannot watch the publisher of " << nh.resolveName(topic) << ": " << e.what());
    }
    ros::WallTime next_check = ros::WallTime::now();
    while (ros::ok()) {
      const double left_s = (deadline - ros::WallTime::now()).toSec();
      const auto s = left_s > 0.0 ? waitForMessageWall<pds::RunStatus>(nh, topic, left_s) : nullptr;
      if (s && s->state == "complete") break;
      if (!s) {
        ROS_ERROR_STREAM(nh.resolveName(topic) << " did not report complete within " << timeout_s << " s");
        break;
      }
      if (ros::WallTime::now() > next_check) {
        next_check = ros::WallTime::now() + ros::WallDuration(kPeerCheckPeriod_s);
        if (const auto loss = watch.lost()) {
          ROS_ERROR_STREAM(loss->who << " stopped answering before " << nh.resolveName(topic) << " reported complete ("
                                     << loss->why << ")");
          break;
        }
      }
    }
  }
  if (may_stay_up && succeeded && end_launch && ros::ok()) {
    ros::WallDuration(linger_s).sleep();
    std::string why;
    if (endLaunch(why)) {
      ROS_INFO("run complete: ending the launch");
      ros::waitForShutdown();
      return;
    }
    ROS_WARN_STREAM(pnh.resolveName("end_launch") << ": " << why << "; exiting instead");
  }
  if (may_stay_up && !boolParam(pnh, "exit_at_end", true)) {
    ros::waitForShutdown();
    return;
  }
  ros::WallDuration(linger_s).sleep();
}

}  // namespace pds::rosio
