// Air density and wind along the trajectory.
#pragma once

#include <Eigen/Core>

#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

class Environment {
 public:
  Environment(const AtmosphereSpec& atmosphere, const WindProfile& wind) : atmosphere_(atmosphere), wind_(wind) {}
  double densityAt(double alt_m) const;
  // Wind velocity (air mass motion) in NED; no vertical wind.
  Eigen::Vector3d windAt(double alt_m) const;

 private:
  AtmosphereSpec atmosphere_;
  WindProfile wind_;
};

}  // namespace pds::dynamics
