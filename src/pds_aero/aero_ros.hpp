// The pds_aero node: owns the parafoil aero database and the scenario's effects. Publishes the
// table latched, reloads it when its parameters change, and answers single lookups.
//   publishes  aero_table  (pds/AeroTable, latched; revision increments at every reload)
//   service    aero_lookup (pds/AeroLookup: alpha, stage and time into it in; C_L, C_D, C_M and
//              Cm_conf out, with the effects applied)
//   parameters scenario, overlays, ~table (a pds-aero-table/1 file overriding the scenario's),
//              ~param_poll_s (how often parameter changes are looked for, default 1 s)
// The dynamics takes the table once from the latched topic; it never calls the service.
#pragma once

#include <ros/node_handle.h>
#include <ros/wall_timer.h>

#include <string>
#include <vector>

#include "pds/AeroLookup.h"
#include "pds_aero/aero_table.hpp"
#include "pds_aero/confluence_moment.hpp"
#include "pds_dynamics/effect.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::rosio {

class AeroNode {
 public:
  // Throws ParameterError naming the parameter when the scenario or table is unusable.
  AeroNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

 private:
  struct Loaded {
    aero::AeroTable table;
    aero::CanopyGeometry geometry;
    std::vector<dynamics::EffectSpec> effects;
    dynamics::EffectList effect_objects;
    std::string source;
  };
  // The parameters that define the table, as text (a change of any reloads it).
  std::string paramsKey() const;
  Loaded load() const;
  void publish();
  void onPoll(const ros::WallTimerEvent&);
  bool onLookup(pds::AeroLookup::Request& req, pds::AeroLookup::Response& res);

  ros::NodeHandle nh_, pnh_;
  Loaded current_;
  std::string key_;
  std::uint32_t revision_ = 0;
  ros::Publisher table_pub_;
  ros::ServiceServer lookup_srv_;
  ros::WallTimer poll_timer_;
};

}  // namespace pds::rosio
