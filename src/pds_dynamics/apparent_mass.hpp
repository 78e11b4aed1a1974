// The air a moving canopy sets in motion, as Lissaman and Brown give it for a ram-air parafoil
// ("Apparent mass effects on parafoil dynamics", AIAA-93-1236): added masses along the canopy's
// body axes (x tangential, y spanwise, z normal to the chord) and added inertias about them, at
// the canopy's centre. A staged canopy opens cells along the span, so the terms are those of the
// opened span b' = b S'/S (and vanish with S'; the spanwise B, which has no span in it, takes the
// fraction b'/b); the chord, the thickness ratio t/c and the arc ratio a/b stay the canopy's. The model applies them with Kirchhoff's equations (pds_model.cpp).
#pragma once

#include <Eigen/Core>

#include "pds_dynamics/effect.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

struct ApparentMass {
  Eigen::Vector3d mass_kg = Eigen::Vector3d::Zero();        // A (x), B (y), C (z)
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();   // I_A (roll), I_B (pitch), I_C (yaw)
  Eigen::Vector3d mass_rate_kgps = Eigen::Vector3d::Zero();       // d/dt while the span opens
  Eigen::Vector3d inertia_rate_kgm2ps = Eigen::Vector3d::Zero();
};

// rho at the canopy; area and its rate after the staging effects. The model takes
// apparentMassTensorScale() times these terms (parafoil.apparent_mass_tensor and the apparent_mass effect).
ApparentMass lissamanBrownTensor(const ParafoilParams& p, double rho_kgpm3, double area_m2, double area_rate_m2ps);
// Every term times `factor`.
ApparentMass scaled(ApparentMass am, double factor);
// How many times the tensor acts: parafoil.apparent_mass_tensor (1) plus the effects' scales.
double apparentMassTensorScale(const ParafoilParams& p, const EffectList& effects);

}  // namespace pds::dynamics
