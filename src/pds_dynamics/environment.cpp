#include "pds_dynamics/environment.hpp"

#include <algorithm>

#include "pds_common/us1976_atmosphere.hpp"

namespace pds::dynamics {

double interpolateHeld(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double f = (xq - x[i]) / (x[i + 1] - x[i]);
  return y[i] + f * (y[i + 1] - y[i]);
}

double Environment::densityAt(double alt_m) const {
  if (atmosphere_.model == AtmosphereSpec::Model::kTable) return interpolateHeld(atmosphere_.alt_m, atmosphere_.rho_kgpm3, alt_m);
  return us1976(alt_m).density_kgpm3;
}

Eigen::Vector3d Environment::windAt(double alt_m) const {
  Eigen::Vector3d w(wind_.steady_n_mps, wind_.steady_e_mps, 0.0);
  if (!wind_.alt_m.empty()) {
    w.x() += interpolateHeld(wind_.alt_m, wind_.n_mps, alt_m);
    w.y() += interpolateHeld(wind_.alt_m, wind_.e_mps, alt_m);
  }
  return w;
}

}  // namespace pds::dynamics
