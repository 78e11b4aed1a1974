// Node parameters become typed values, checked once; every problem names the parameter.
#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "pds_dynamics/scenario.hpp"

namespace pds::rosio {

// A parameter is missing or unusable: the message starts with its resolved name.
class ParameterError : public std::runtime_error {
 public:
  ParameterError(const std::string& resolved_name, const std::string& what)
      : std::runtime_error("parameter " + resolved_name + ": " + what) {}
};

// The scenario the node runs: `~scenario`, else `scenario` in the node's namespace (a path to a
// pds-scenario/1 file), with the overlays of `~overlays` / `overlays` (list of paths) applied in
// order. A bad file becomes a ParameterError that names the parameter and carries the loader's
// message (file and key).
dynamics::Scenario scenarioFromParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

// Optional parameters with a default; values out of range are a ParameterError.
double nonNegativeParam(const ros::NodeHandle& pnh, const std::string& name, double fallback);
double positiveParam(const ros::NodeHandle& pnh, const std::string& name, double fallback);
bool boolParam(const ros::NodeHandle& pnh, const std::string& name, bool fallback);
std::string stringParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& fallback);
std::vector<std::string> stringListParam(const ros::NodeHandle& pnh, const std::string& name);

}  // namespace pds::rosio
