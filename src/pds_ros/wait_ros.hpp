// Start gates: a node waits for its listeners and inputs instead of sleeping. Every wait has a
// timeout whose error names what was missing.
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <ros/subscribe_options.h>
#include <ros/time.h>

#include <boost/shared_ptr.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace pds::rosio {

// Waits until each topic listed in `~wait_for_subscribers` has enough subscribers. Entries are
// "TOPIC" (at least one) or "TOPIC:N"; TOPIC must be one of `publishers` (relative names resolve
// in `nh`'s namespace). Timeout `~wait_timeout_s` (default 60 s). Throws ParameterError for a
// bad entry, std::runtime_error on timeout or shutdown.
void waitForSubscribers(const ros::NodeHandle& nh, const ros::NodeHandle& pnh,
                        const std::vector<ros::Publisher>& publishers);

// Waits for one message on each topic of `~wait_for_topics` (any type; meant for latched "ready"
// topics such as another node's run_status). Same timeout parameter. A pds/RunStatus that reports
// "failed" (a replay whose record cannot be read) is a std::runtime_error with its reason.
void waitForTopics(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

// The next message of type M on `topic` (a latched one arrives at once), waiting at most
// timeout_s of wall time (ros::topic::waitForMessage measures its timeout in sim time, which a
// node that drives /clock itself has not started yet). Null on timeout or shutdown.
template <class M>
boost::shared_ptr<const M> waitForMessageWall(const ros::NodeHandle& nh, const std::string& topic, double timeout_s) {
  ros::CallbackQueue queue;
  boost::shared_ptr<const M> got;
  ros::SubscribeOptions ops;
  ops.template init<M>(topic, 1, [&got](const boost::shared_ptr<const M>& m) { got = m; });
  ops.callback_queue = &queue;
  ros::NodeHandle n(nh);
  ros::Subscriber sub = n.subscribe(ops);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!got && n.ok() && ros::WallTime::now() < deadline) queue.callAvailable(ros::WallDuration(0.05));
  return got;
}

// One message of type M from a (latched) topic, or std::runtime_error naming the topic and the
// node expected to publish it.
template <class M>
M waitForLatched(const ros::NodeHandle& nh, const std::string& topic, double timeout_s, const std::string& publisher) {
  const auto msg = waitForMessageWall<M>(nh, topic, timeout_s);
  if (!msg)
    throw std::runtime_error("no message on " + nh.resolveName(topic) + " within " + std::to_string(timeout_s) +
                             " s: is " + publisher + " running?");
  return *msg;
}

// The end of a node that has finished its run: waits until each RunStatus topic of
// `~end_after_topics` (e.g. a recorder's) reports "complete" (timeout `~wait_timeout_s`), then stays
// up until shutdown when `~exit_at_end` is false, else lingers `~linger_s` (default 0.5 s, so the
// TCP queues to slow listeners drain) and returns. With may_stay_up false (a run that failed for
// want of another node) it never stays up. A run that succeeded with `~end_launch` true (default
// false) ends the roslaunch that started it (launch_end_ros.hpp) and stays up until shut down;
// without a roslaunch to end, it warns and ends as without ~end_launch.
void awaitEnd(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, bool may_stay_up = true,
              bool succeeded = true);

}  // namespace pds::rosio
