#include "pds_dynamics/dynamics_ros.hpp"

#include <ros/ros.h>

#include <sstream>

#include "pds/AeroTable.h"
#include "pds/DropRecordMeta.h"
#include "pds/RunStatus.h"
#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_ros/clock_hold_ros.hpp"
#include "pds_ros/conversions_ros.hpp"
#include "pds_ros/params_ros.hpp"
#include "pds_ros/peer_watch_ros.hpp"
#include "pds_ros/wait_ros.hpp"

namespace pds::rosio {

namespace {
constexpr double kDefaultTimeout_s = 30.0;
// During the drop: an answer normally takes well under a millisecond.
constexpr double kDefaultAnswerTimeout_s = 2.0;
// How often, in wall time, the drop checks that the aero node is still there.
constexpr double kPeerCheckPeriod_s = 0.25;
constexpr double kDefaultMarkerRate_hz = 10.0;

bool sameTable(const aero::AeroTable& a, const aero::AeroTable& b) {
  for (const auto c : {aero::Coefficient::kCL, aero::Coefficient::kCD, aero::Coefficient::kCM})
    if (a.table(c).alphaRad() != b.table(c).alphaRad() || a.table(c).values() != b.table(c).values()) return false;
  return a.policy() == b.policy();
}

bool sameEffects(const std::vector<dynamics::EffectSpec>& a, const std::vector<dynamics::EffectSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].id != b[i].id || a[i].params != b[i].params) return false;
  return true;
}
}  // namespace

DynamicsNode::DynamicsNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  scenario_ = scenarioFromParams(nh_, pnh_);
  realtime_factor_ = nonNegativeParam(pnh_, "realtime_factor", 0.0);
  const std::string world_frame = stringParam(pnh_, "world_frame", "world");
  const double marker_rate_hz = positiveParam(pnh_, "marker_rate_hz", kDefaultMarkerRate_hz);
  const double aero_timeout_s = positiveParam(pnh_, "aero_timeout_s", kDefaultTimeout_s);
  const double staging_timeout_s = positiveParam(pnh_, "staging_timeout_s", kDefaultTimeout_s);
  const double answer_timeout_s = positiveParam(pnh_, "staging_answer_timeout_s", kDefaultAnswerTimeout_s);
  stringListParam(pnh_, "end_after_topics");  // checked now, used at the end
  boolParam(pnh_, "exit_at_end", true);
  nonNegativeParam(pnh_, "linger_s", 0.0);

  takeAeroTable(aero_timeout_s);
  status_pub_ = nh_.advertise<pds::RunStatus>("run_status", 1, true);
  meta_pub_ = nh_.advertise<pds::DropRecordMeta>("record_meta", 1, true);
  out_ = std::make_unique<DropPublisher>(nh_, scenario_, world_frame, marker_rate_hz, counts_);
  last_t_s_ = scenario_.release_time_s;
  // Sim time starts at the scenario's start (deployment, in time since vehicle release) before
  // anything is published; listeners under use_sim_time (a bag recorder, the other nodes) wait
  // for a valid time.
  const ClockHold hold(out_->clockPublisher(), scenario_.release_time_s);
  publishStatus("waiting", "");
  meta_ = analysis::metaFromScenario(scenario_);
  counts_.publish(meta_pub_, toMsg(meta_));
  auto stages =
      std::make_unique<RemoteStageSource>(nh_, staging_timeout_s, answer_timeout_s, scenario_.release_time_s);
  stages_ = stages.get();
  sim_ = std::make_unique<dynamics::Simulator>(scenario_, dynamics::EffectList{}, std::move(stages));

  waitForTopics(nh_, pnh_);
  std::vector<ros::Publisher> gate = out_->publishers();
  gate.push_back(meta_pub_);
  gate.push_back(status_pub_);
  waitForSubscribers(nh_, pnh_, gate);
}

void DynamicsNode::takeAeroTable(double timeout_s) {
  const auto m = waitForLatched<pds::AeroTable>(nh_, "aero_table", timeout_s, "pds_aero");
  const std::string source = nh_.resolveName("aero_table") + " (revision " + std::to_string(m.revision) + ", from " +
                             m.source + ")";
  const aero::AeroTable table = tableFromMsg(m, source);
  if (!sameTable(table, scenario_.aero))
    ROS_WARN_STREAM("the aero node's table " << source << " differs from the one scenario " << scenario_.source
                                             << " names; this run uses the aero node's");
  scenario_.aero = table;
  // The aero node owns the effects too: the Simulator builds the ones it names.
  const auto effects = effectsFromMsg(m);
  if (!sameEffects(effects, scenario_.effects))
    ROS_WARN_STREAM("the aero node's effects " << source << " differ from scenario " << scenario_.source
                                               << "'s; this run uses the aero node's");
  scenario_.effects = effects;
  dynamics::createEffects(scenario_.effects, source);  // refuses unknown ones now, naming the topic
  table_revision_ = m.revision;
  aero_watch_ = PeerWatch(publishersOf(nh_.resolveName("aero_table")));
  table_sub_ = nh_.subscribe<pds::AeroTable>("aero_table", 1, [this](const pds::AeroTable::ConstPtr& t) {
    if (t->revision != table_revision_)
      ROS_WARN_STREAM("aero table revision " << t->revision << " published during the run: it applies to the next run");
  });
  ROS_INFO_STREAM("aero table '" << table.name() << "' and " << scenario_.effects.size() << " effect(s) from "
                                  << source);
}

void DynamicsNode::publishStatus(const std::string& state, const std::string& ended_by) {
  pds::RunStatus s;
  s.header.stamp = stampOf(last_t_s_);
  s.state = state;
  s.scenario = scenario_.name;
  s.samples_published = samples_;
  s.t_s = last_t_s_;
  s.ended_by = ended_by;
  counts_.publishStatus(status_pub_, s);
}

void DynamicsNode::publishRealisedStages() {
  const auto& events = sim_->stageEvents();
  if (events.size() == events_seen_) return;
  for (; events_seen_ < events.size(); ++events_seen_) {
    const auto k = static_cast<std::size_t>(events[events_seen_].stage_index);
    if (k < meta_.stages.size()) meta_.stages[k].start_s = events[events_seen_].fired_s;
  }
  counts_.publish(meta_pub_, toMsg(meta_));
}

int DynamicsNode::run() {
  publishStatus("running", "");
  const ros::WallTime wall0 = ros::WallTime::now();
  ros::WallTime next_check = wall0;
  auto emit = [&](const dynamics::ModelSnapshot& s) {
    if (realtime_factor_ > 0.0)
      ros::WallTime::sleepUntil(wall0 + ros::WallDuration((s.t_s - scenario_.release_time_s) / realtime_factor_));
    if (ros::WallTime::now() > next_check) {
      next_check = ros::WallTime::now() + ros::WallDuration(kPeerCheckPeriod_s);
      checkAeroNode(s.t_s);
    }
    out_->publish(s);
    publishRealisedStages();
    ++samples_;
    last_t_s_ = s.t_s;
  };
  std::string failure;
  bool peer_lost = false;
  try {
    const dynamics::ModelSnapshot& first = sim_->start();
    out_->publishStaticFrames(first.t_s);
    emit(first);
    while (!sim_->done() && ros::ok()) emit(sim_->step());
  } catch (const PeerLost& e) {
    failure = e.what();
    peer_lost = true;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  // The staging node's messages of this run, so a recorder knows when it holds them all.
  counts_.add(stages_->statusTopic(), stages_->answers());
  counts_.add(nh_.resolveName("staging/events"), static_cast<std::uint32_t>(sim_->stageEvents().size()));
  const std::string ended_by = !failure.empty() ? failure : sim_->done() ? sim_->endedBy() : "shutdown";
  publishStatus(failure.empty() && sim_->done() ? "ended" : "failed", ended_by);
  ROS_INFO_STREAM("drop '" << scenario_.name << "' ended by " << ended_by << " at t = " << last_t_s_ << " s: "
                           << samples_ << " samples in " << (ros::WallTime::now() - wall0).toSec() << " s wall");
  // A drop that lost a node ends the node too, even one told to stay up (~exit_at_end false).
  awaitEnd(nh_, pnh_, !peer_lost, failure.empty() && sim_->done());
  if (!failure.empty()) throw std::runtime_error(failure);
  return sim_->done() ? 0 : 1;
}

void DynamicsNode::checkAeroNode(double t_s) const {
  const auto loss = aero_watch_.lost();
  if (!loss) return;
  std::ostringstream msg;
  msg << loss->who << " (the aero table's owner, " << nh_.resolveName("aero_table") << ") stopped answering at t = "
      << t_s << " s (" << loss->why << "): ending the drop";
  throw PeerLost(msg.str());
}

}  // namespace pds::rosio
