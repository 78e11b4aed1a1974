#include "pds_dynamics/effect.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pds::dynamics {

double FlightInputs::relativeYawAt(double t) const {
  if (t_s.empty()) return 0.0;
  if (t <= t_s.front()) return relative_yaw_rad.front();
  if (t >= t_s.back()) return relative_yaw_rad.back();
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_s.begin()) - 1;
  const double f = (t - t_s[i]) / (t_s[i + 1] - t_s[i]);
  return relative_yaw_rad[i] + f * (relative_yaw_rad[i + 1] - relative_yaw_rad[i]);
}

void Effect::setParameter(const std::string& name, double v) {
  for (EffectParameter& p : params_) {
    if (p.name != name) continue;
    std::ostringstream why;
    if (!std::isfinite(v)) why << "must be a finite number";
    else if (v < p.lower || v > p.upper) why << "must lie in [" << p.lower << ", " << p.upper << "] " << p.unit << ", got " << v;
    else if (p.discrete && v != std::round(v)) why << "must be a whole number, got " << v;
    if (!why.str().empty()) throw std::invalid_argument("effect " + id() + " parameter " + name + " " + why.str());
    p.value = v;
    parametersChanged();
    return;
  }
  std::string known;
  for (const EffectParameter& p : params_) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("effect " + id() + " has no parameter '" + name + "' (it has: " + known + ")");
}

double Effect::parameter(const std::string& name) const {
  for (const EffectParameter& p : params_)
    if (p.name == name) return p.value;
  throw std::invalid_argument("effect " + id() + " has no parameter '" + name + "'");
}

}  // namespace pds::dynamics
