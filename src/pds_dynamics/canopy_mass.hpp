// The inflating canopy's mass properties at one instant: its structure plus the air it encloses,
// the flat-plate inertia of a span that grows with the inflated area, and the rates at which the
// inflation changes them. One function, for the model (pds_model.cpp), the equation-error view
// and the canopy drawn in rviz.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

// The staged canopy keeps at least this fraction of its span (cells open along the span).
inline constexpr double kMinSpanFraction = 0.1;

struct CanopyMass {
  double air_kg = 0.0;           // enclosed air
  double mass_kg = 0.0;          // structure + enclosed air
  double span_m = 0.0;
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();  // about its centre, parafoil body axes
  // What the momentum balance takes from the inflation (zero with parafoil.enclosed_air_momentum
  // off): the air taken in per second, and d(inertia)/dt.
  double air_rate_kgps = 0.0;
  Eigen::Vector3d inertia_rate_kgm2ps = Eigen::Vector3d::Zero();
};

// The opened span at an inflated area: cells open along the span, down to kMinSpanFraction.
inline double canopySpan_m(const ParafoilParams& p, double area_m2) {
  return p.span_m * std::max(area_m2 / p.final_area_m2, kMinSpanFraction);
}

// rho at the canopy; area and its rate after the staging effects.
CanopyMass canopyMass(const ParafoilParams& p, double rho_kgpm3, double area_m2, double area_rate_m2ps);

}  // namespace pds::dynamics
