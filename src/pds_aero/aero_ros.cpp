#include "pds_aero/aero_ros.hpp"

#include <ros/ros.h>

#include "pds_common/input_error.hpp"
#include "pds_dynamics/effect_registry.hpp"
#include "pds_ros/conversions_ros.hpp"
#include "pds_ros/params_ros.hpp"

namespace pds::rosio {

namespace {
constexpr double kDefaultPollPeriod_s = 1.0;
}

AeroNode::AeroNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {
  key_ = paramsKey();
  current_ = load();
  table_pub_ = nh_.advertise<pds::AeroTable>("aero_table", 1, true);
  publish();
  lookup_srv_ = nh_.advertiseService("aero_lookup", &AeroNode::onLookup, this);
  poll_timer_ = nh_.createWallTimer(ros::WallDuration(positiveParam(pnh_, "param_poll_s", kDefaultPollPeriod_s)),
                                    &AeroNode::onPoll, this);
}

std::string AeroNode::paramsKey() const {
  std::string key;
  for (const char* name : {"scenario", "overlays", "table"}) {
    XmlRpc::XmlRpcValue v;
    if (pnh_.getParam(name, v) || nh_.getParam(name, v)) key += std::string(name) + "=" + v.toXml() + ";";
  }
  return key;
}

AeroNode::Loaded AeroNode::load() const {
  const dynamics::Scenario scenario = scenarioFromParams(nh_, pnh_);
  Loaded l{scenario.aero,
           {scenario.parafoil.line_length_m, scenario.parafoil.chord_m, scenario.parafoil.rigging_angle_rad},
           scenario.effects,
           dynamics::createEffects(scenario.effects, scenario.source),
           scenario.source};
  const std::string table_path = stringParam(pnh_, "table", "");
  if (!table_path.empty()) {
    try {
      l.table = aero::loadAeroTable(table_path);
    } catch (const InputError& e) {
      throw ParameterError(pnh_.resolveName("table"), "aero table '" + table_path + "' is unusable: " + e.what());
    }
    l.source = table_path;
  }
  return l;
}

void AeroNode::publish() {
  ++revision_;
  pds::AeroTable m = toMsg(current_.table, current_.geometry, current_.effects, current_.source, revision_);
  m.header.stamp = ros::Time::now();
  table_pub_.publish(m);
  ROS_INFO_STREAM("aero table '" << current_.table.name() << "' revision " << revision_ << " from "
                                 << current_.source << " with " << current_.effects.size() << " effect(s)");
}

void AeroNode::onPoll(const ros::WallTimerEvent&) {
  const std::string key = paramsKey();
  if (key == key_) return;
  key_ = key;
  try {
    current_ = load();
    publish();
  } catch (const std::exception& e) {
    // A running node keeps serving the last good table rather than exit on a bad edit.
    ROS_ERROR_STREAM("parameters changed but the table could not be reloaded (keeping revision " << revision_
                                                                                                 << "): " << e.what());
  }
}

bool AeroNode::onLookup(pds::AeroLookup::Request& req, pds::AeroLookup::Response& res) {
  try {
    bool out_of_range = false;
    aero::AeroCoefficients c = current_.table.at(req.alpha_rad, out_of_range);
    // As the model applies them (pds_model.cpp), quasi-steady: no pitch rate.
    dynamics::EffectContext ctx;
    ctx.t_s = req.time_in_stage_s;
    ctx.stage_start_s = 0.0;
    ctx.stage = req.stage;
    ctx.alpha_rad = req.alpha_rad;
    ctx.chord_m = current_.geometry.chord_m;
    for (const auto& e : current_.effect_objects) e->modifyCanopyAero(ctx, c);
    res.effects = static_cast<std::uint32_t>(current_.effect_objects.size());
    res.CL = c.CL;
    res.CD = c.CD;
    res.CM = c.CM;
    res.cm_conf = aero::cmConfluence(c, req.alpha_rad, current_.geometry);
    res.out_of_range = out_of_range;
    res.revision = revision_;
    return true;
  } catch (const std::exception& e) {
    ROS_ERROR_STREAM("lookup at alpha " << req.alpha_rad << " rad failed: " << e.what());
    return false;
  }
}

}  // namespace pds::rosio
