#include "pds_replay/bag_recorder_ros.hpp"

#include <ros/master.h>
#include <ros/ros.h>

#include <algorithm>
#include <optional>

#include "pds_common/input_error.hpp"
#include "pds_common/whole_line.hpp"
#include "pds_replay/record_bag_ros.hpp"
#include "pds_ros/params_ros.hpp"

namespace pds::rosio {

namespace {
constexpr const char* kDefaultRegex = "/pds/.*|/flight/.*|/tf|/tf_static";
constexpr const char* kDefaultExclude = "/pds/staging/request";
// rosbag's default is 768 KiB. A chunk gets its index only when it is closed, so a recorder killed
// with SIGKILL loses the open chunk even after `rosbag reindex`: smaller chunks bound that loss
// (64 KiB is about 0.4 s of a drop) at a small cost in index size.
constexpr double kDefaultChunkThreshold_bytes = 64 * 1024;
constexpr double kDefaultWatchPeriod_s = 0.25;

bool isFinal(const std::string& state) { return state == "ended" || state == "stopped" || state == "failed"; }

boost::regex regexParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& fallback) {
  const std::string text = stringParam(pnh, name, fallback);
  try {
    return boost::regex(text);
  } catch (const boost::regex_error& e) {
    throw ParameterError(pnh.resolveName(name), "'" + text + "' is not a regular expression: " + e.what());
  }
}
}  // namespace

BagRecorder::BagRecorder(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh) {
  bag_path_ = stringParam(pnh, "bag", "");
  if (bag_path_.empty()) throw ParameterError(pnh.resolveName("bag"), "expected the path of the bag to write");
  partial_path_ = bag_path_.string() + ".partial";
  try {
    checkBagOutput(bag_path_);  // the finished bag replaces only a bag, never a user's file
  } catch (const InputError& e) {
    throw ParameterError(pnh.resolveName("bag"), e.what());
  }
  include_ = regexParam(pnh, "regex", kDefaultRegex);
  exclude_ = regexParam(pnh, "exclude", kDefaultExclude);
  for (const std::string& t : stringListParam(pnh, "complete_when")) complete_when_.push_back(nh_.resolveName(t));
  const double chunk_bytes = positiveParam(pnh, "chunk_threshold_bytes", kDefaultChunkThreshold_bytes);
  try {
    bag_.open(partial_path_.string(), rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw ParameterError(pnh.resolveName("bag"), "cannot write '" + partial_path_.string() + "': " + e.what());
  }
  bag_.setChunkThreshold(static_cast<std::uint32_t>(chunk_bytes));
  status_pub_ = ros::NodeHandle(pnh).advertise<pds::RunStatus>("status", 1, true);
  publishStatus("recording");
  // Under sim time nothing is recorded before the clock runs: a latched message taken at time 0
  // would start the bag at 0 s instead of with the drop (the clock's node holds it at the
  // scenario's start while it waits for its listeners).
  if (ros::Time::isSimTime()) {
    ROS_INFO("waiting for /clock");
    ros::Time::waitForValid();
  }
  discovery_ = nh_.createWallTimer(ros::WallDuration(positiveParam(pnh, "discovery_period_s", 0.1)),
                                   &BagRecorder::discover, this);
  discover({});
  if (!complete_when_.empty())
    watch_timer_ = nh_.createWallTimer(ros::WallDuration(positiveParam(pnh, "watch_period_s", kDefaultWatchPeriod_s)),
                                       &BagRecorder::watchRuns, this);
}

void BagRecorder::watchRuns(const ros::WallTimerEvent&) {
  if (finished_ || !lost_.empty()) return;
  std::optional<std::string> lost_now;
  for (const std::string& topic : complete_when_) {
    if (finals_.count(topic)) continue;
    PeerWatch& w = watches_[topic];
    if (w.empty()) {
      try {
        w = PeerWatch(publishersOf(topic));  // empty until the run's node has advertised
      } catch (const std::exception& e) {
        lost_now = e.what();
        break;
      }
    }
    if (const auto loss = w.lost()) {
      lost_now = loss->who + " stopped answering before " + topic + " reported the end of its run (" + loss->why + ")";
      break;
    }
  }
  // Seen twice in a row: a run's last messages can still be on their way when its node exits.
  if (lost_now && suspect_ == *lost_now) {
    lost_ = *lost_now;
    ros::requestShutdown();
  }
  suspect_ = lost_now.value_or("");
}

void BagRecorder::discover(const ros::WallTimerEvent&) {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return;
  for (const auto& t : topics) {
    if (subs_.count(t.name) || !boost::regex_match(t.name, include_) || boost::regex_match(t.name, exclude_)) continue;
    ros::SubscribeOptions ops;
    const std::string topic = t.name;
    ops.initByFullCallbackType<const ros::MessageEvent<const topic_tools::ShapeShifter>&>(
        topic, 0, [this, topic](const ros::MessageEvent<const topic_tools::ShapeShifter>& e) { onMessage(e, topic); });
    ops.transport_hints = ros::TransportHints().tcpNoDelay();
    subs_[topic] = nh_.subscribe(ops);
    ROS_INFO_STREAM("recording " << topic);
  }
}

void BagRecorder::onMessage(const ros::MessageEvent<const topic_tools::ShapeShifter>& e, const std::string& topic) {
  if (finished_) return;
  bag_.write(topic, std::max(ros::Time::now(), ros::TIME_MIN), *e.getConstMessage(), e.getConnectionHeaderPtr());
  ++counts_[topic];
  if (std::find(complete_when_.begin(), complete_when_.end(), topic) != complete_when_.end()) {
    const auto status = e.getConstMessage()->instantiate<pds::RunStatus>();
    if (status && isFinal(status->state)) finals_[topic] = *status;
  }
  if (!complete_when_.empty() && complete()) finish();
}

bool BagRecorder::complete() const {
  if (finals_.size() < complete_when_.size()) return false;
  std::map<std::string, std::uint32_t> expected;
  for (const auto& [watched, status] : finals_)
    for (std::size_t i = 0; i < status.topics.size() && i < status.counts.size(); ++i)
      if (subs_.count(status.topics[i])) expected[status.topics[i]] += status.counts[i];
  for (const auto& [topic, n] : expected) {
    const auto it = counts_.find(topic);
    if (it == counts_.end() || it->second < n) return false;
  }
  return true;
}

void BagRecorder::finish() {
  finished_ = true;
  bag_.close();
  std::filesystem::rename(partial_path_, bag_path_);
  std::uint32_t total = 0;
  for (const auto& [topic, n] : counts_) total += n;
  ROS_INFO_STREAM("bag " << bag_path_.string() << " complete: " << total << " messages on " << counts_.size()
                         << " topics");
  publishStatus("complete");
}

void BagRecorder::publishStatus(const std::string& state) {
  pds::RunStatus s;
  s.state = state;
  s.ended_by = bag_path_.string();
  for (const auto& [topic, n] : counts_) {
    s.topics.push_back(topic);
    s.counts.push_back(n);
  }
  status_pub_.publish(s);
}

int BagRecorder::run() {
  ros::spin();
  if (finished_) return 0;
  if (complete_when_.empty()) {
    finish();
    return 0;
  }
  // Shut down (SIGINT, SIGTERM, a lost run) before the end: what was recorded is closed, indexed
  // and readable, under the name that says it is not a whole drop.
  bag_.close();
  std::uint32_t total = 0;
  for (const auto& [topic, n] : counts_) total += n;
  const std::string what = "the bag so far (" + std::to_string(total) + " messages) is closed as " +
                           partial_path_.string();
  if (!lost_.empty()) throw PeerLost(lost_ + ": " + what);
  // After the shutdown rosconsole prints nothing: straight to stderr.
  errorLine("pds_bag_recorder: shut down before the watched runs were complete: " + what);
  return 1;
}

}  // namespace pds::rosio
