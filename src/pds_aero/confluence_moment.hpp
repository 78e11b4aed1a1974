// C_m about the confluence point and the trims it implies (the study, Figure 8 discussion:
// "transferring the axis of rotation from the quarter chord where C_M is found to the confluence
// point of the parafoil lines. It is dependent on the values for C_D and C_L").
#pragma once

#include <vector>

#include "pds_aero/aero_table.hpp"

namespace pds::aero {

struct CanopyGeometry {
  double line_length_m = 28.0;   // confluence point to the canopy quarter chord
  double chord_m = 11.8;
  double rigging_angle_rad = 0.0;  // canopy chord pitched nose-down from the normal to the lines
};

// Axis labels of the moment coefficients (the force coefficients' are in the comparison channels).
inline constexpr const char* kCmLabel = "pitching moment coefficient C_M (quarter chord)";
inline constexpr const char* kCmConfLabel = "moment coefficient about the confluence point Cm_conf";

// Cm_conf = C_M + (R/c) (C_D cos(alpha + mu) - C_L sin(alpha + mu)): the aero force acting at the
// quarter chord, a distance R above the confluence point along the lines, transferred to the
// confluence point; alpha + mu is the angle of the relative wind to the line-normal axis.
double cmConfluence(const AeroCoefficients& c, double alpha_rad, const CanopyGeometry& g);
double cmConfluence(const AeroTable& table, double alpha_rad, const CanopyGeometry& g);

struct Trim {
  double alpha_rad;
  double slope_per_rad;  // dCm_conf/dalpha at the crossing
  bool stable() const { return slope_per_rad < 0.0; }
};

// Every zero crossing of Cm_conf over [lo, hi], found on a fine grid and refined by bisection.
std::vector<Trim> findTrims(const AeroTable& table, const CanopyGeometry& g, double lo_rad, double hi_rad);

}  // namespace pds::aero
