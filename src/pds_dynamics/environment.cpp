#include "pds_dynamics/environment.hpp"

#include "pds_common/linear_interpolation.hpp"
#include "pds_common/us1976_atmosphere.hpp"

namespace pds::dynamics {

double Environment::densityAt(double alt_m) const {
  if (atmosphere_.model == AtmosphereSpec::Model::kTable)
    return interpolateLinear(atmosphere_.alt_m, atmosphere_.rho_kgpm3, alt_m, OutsideTable::kHoldEnds);
  return us1976(alt_m).density_kgpm3;
}

Eigen::Vector3d Environment::windAt(double alt_m) const {
  Eigen::Vector3d w(wind_.steady_n_mps, wind_.steady_e_mps, 0.0);
  if (!wind_.alt_m.empty()) {
    w.x() += interpolateLinear(wind_.alt_m, wind_.n_mps, alt_m, OutsideTable::kHoldEnds);
    w.y() += interpolateLinear(wind_.alt_m, wind_.e_mps, alt_m, OutsideTable::kHoldEnds);
  }
  return w;
}

}  // namespace pds::dynamics
