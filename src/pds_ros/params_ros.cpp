#include "pds_ros/params_ros.hpp"

#include <ros/param.h>

#include <cmath>

#include "pds_common/input_error.hpp"

namespace pds::rosio {

namespace {
// The first of `~name` and `name` (node namespace) that is set, as its resolved name.
std::string whichParam(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, const std::string& name) {
  if (pnh.hasParam(name)) return pnh.resolveName(name);
  if (nh.hasParam(name)) return nh.resolveName(name);
  return "";
}

double numberParam(const ros::NodeHandle& pnh, const std::string& name, double fallback) {
  if (!pnh.hasParam(name)) return fallback;
  double v = 0.0;
  if (!pnh.getParam(name, v)) {
    int i = 0;
    if (!pnh.getParam(name, i)) throw ParameterError(pnh.resolveName(name), "expected a number");
    v = i;
  }
  if (!std::isfinite(v)) throw ParameterError(pnh.resolveName(name), "expected a finite number");
  return v;
}
}  // namespace

dynamics::Scenario scenarioFromParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  const std::string param = whichParam(nh, pnh, "scenario");
  if (param.empty())
    throw ParameterError(pnh.resolveName("scenario"),
                         "not set (nor " + nh.resolveName("scenario") + "): expected the path of a scenario YAML");
  std::string path;
  if (!ros::param::get(param, path) || path.empty())
    throw ParameterError(param, "expected the path of a scenario YAML (a non-empty string)");
  dynamics::Scenario scenario;
  try {
    scenario = dynamics::loadScenario(path);
  } catch (const InputError& e) {
    throw ParameterError(param, "scenario '" + path + "' is unusable: " + e.what());
  }
  const std::string overlays_param = whichParam(nh, pnh, "overlays");
  if (overlays_param.empty()) return scenario;
  std::vector<std::string> overlays;
  if (!ros::param::get(overlays_param, overlays))
    throw ParameterError(overlays_param, "expected a list of overlay paths");
  for (std::size_t i = 0; i < overlays.size(); ++i) {
    try {
      dynamics::applyScenarioOverlay(scenario, overlays[i]);
    } catch (const InputError& e) {
      throw ParameterError(overlays_param + "[" + std::to_string(i) + "]",
                           "overlay '" + overlays[i] + "' is unusable: " + e.what());
    }
  }
  return scenario;
}

double nonNegativeParam(const ros::NodeHandle& pnh, const std::string& name, double fallback) {
  const double v = numberParam(pnh, name, fallback);
  if (v < 0.0) throw ParameterError(pnh.resolveName(name), "expected a number >= 0, got " + std::to_string(v));
  return v;
}

double positiveParam(const ros::NodeHandle& pnh, const std::string& name, double fallback) {
  const double v = numberParam(pnh, name, fallback);
  if (!(v > 0.0)) throw ParameterError(pnh.resolveName(name), "expected a number > 0, got " + std::to_string(v));
  return v;
}

bool boolParam(const ros::NodeHandle& pnh, const std::string& name, bool fallback) {
  if (!pnh.hasParam(name)) return fallback;
  bool v = fallback;
  if (!pnh.getParam(name, v)) throw ParameterError(pnh.resolveName(name), "expected true or false");
  return v;
}

std::string stringParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& fallback) {
  if (!pnh.hasParam(name)) return fallback;
  std::string v;
  if (!pnh.getParam(name, v)) throw ParameterError(pnh.resolveName(name), "expected a string");
  return v;
}

std::vector<std::string> stringListParam(const ros::NodeHandle& pnh, const std::string& name) {
  if (!pnh.hasParam(name)) return {};
  std::vector<std::string> v;
  if (!pnh.getParam(name, v)) throw ParameterError(pnh.resolveName(name), "expected a list of strings");
  return v;
}

}  // namespace pds::rosio
