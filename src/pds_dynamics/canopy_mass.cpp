#include "pds_dynamics/canopy_mass.hpp"

#include <algorithm>

namespace pds::dynamics {

CanopyMass canopyMass(const ParafoilParams& p, double rho_kgpm3, double area_m2, double area_rate_m2ps) {
  CanopyMass m;
  area_m2 = std::max(area_m2, 0.0);
  // The enclosed air's weight is carried by its buoyancy, so only its inertia enters the model.
  m.air_kg = rho_kgpm3 * p.enclosed_volume_per_area_m * area_m2;
  m.mass_kg = p.structural_mass_kg + m.air_kg;
  const bool span_grows = area_m2 / p.final_area_m2 > kMinSpanFraction;
  m.span_m = canopySpan_m(p, area_m2);
  const double b = m.span_m, c = p.chord_m;
  // Flat-plate inertia about its own centre (span b along x-roll, chord along pitch).
  const double mp = m.mass_kg;
  m.inertia_kgm2 = Eigen::Vector3d(mp * b * b / 12.0, mp * c * c / 12.0, mp * (b * b + c * c) / 12.0);
  if (!p.enclosed_air_momentum || area_m2 <= 0.0) return m;
  // The density's change with altitude is left out: under 0.1 %/s at a 10 m/s descent, against
  // an area that doubles within seconds.
  m.air_rate_kgps = rho_kgpm3 * p.enclosed_volume_per_area_m * area_rate_m2ps;
  const double b_rate = span_grows ? p.span_m * area_rate_m2ps / p.final_area_m2 : 0.0;
  // d/dt (m (b^2, c^2, b^2 + c^2) / 12), the structure's mass constant.
  const double bb_rate = 2.0 * b * b_rate;
  m.inertia_rate_kgm2ps = (Eigen::Vector3d(b * b, c * c, b * b + c * c) * m.air_rate_kgps +
                           Eigen::Vector3d(bb_rate, 0.0, bb_rate) * m.mass_kg) / 12.0;
  return m;
}

}  // namespace pds::dynamics
