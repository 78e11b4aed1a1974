// Degrees and radians: SI (radians) inside, degrees only where a person reads them.
#pragma once

#include <cmath>

namespace pds {

inline constexpr double kRadToDeg = 180.0 / M_PI;
inline constexpr double kDegToRad = M_PI / 180.0;

inline double degrees(double rad) { return rad * kRadToDeg; }

// `a` moved by whole periods into [-period/2, period/2] (period 2 pi for radians, 360 for degrees).
inline double wrapAngle(double a, double period) { return a - period * std::round(a / period); }

}  // namespace pds
