#include "pds_dynamics/effect.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pds_common/linear_interpolation.hpp"

namespace pds::dynamics {

double FlightInputs::Series::at(double t) const {
  if (t_s.empty()) return 0.0;
  return interpolateLinear(t_s, value, t, OutsideTable::kHoldEnds);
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
