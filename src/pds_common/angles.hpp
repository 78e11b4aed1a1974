// Degrees and radians: SI (radians) inside, degrees only where a person reads them.
#pragma once

#include <cmath>

namespace pds {

inline constexpr double kRadToDeg = 180.0 / M_PI;
inline constexpr double kDegToRad = M_PI / 180.0;

inline double degrees(double rad) { return rad * kRadToDeg; }

}  // namespace pds
