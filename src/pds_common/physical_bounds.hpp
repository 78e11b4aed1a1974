// The one table of sane ranges for physical inputs, used by every reader of them (scenario, drop
// record metadata, study parameters, ROS parameters): a value outside its range is a typo or a
// unit slip (1e30 kg, 1e6 deg), refused at load with the file and key named. The ranges are wide:
// anything a real or imagined heavy-drop system could have loads.
#pragma once

#include <string>

namespace pds {

struct PhysicalRange {
  double lo, hi;     // inclusive
  const char* unit;  // as written in the files ("kg", "deg", ...)
};

namespace bounds {
inline constexpr PhysicalRange kVehicleMass_kg{1.0, 1e6, "kg"};
inline constexpr PhysicalRange kParafoilMass_kg{0.01, 1e5, "kg"};
inline constexpr PhysicalRange kInertia_kgm2{1e-3, 1e10, "kg m^2"};
inline constexpr PhysicalRange kDragArea_m2{0.0, 1e4, "m^2"};
inline constexpr PhysicalRange kArea_m2{0.0, 1e5, "m^2"};        // canopy and stage areas
// A canopy section's thickness / chord, and its spanwise arc's height / span (Lissaman & Brown).
inline constexpr PhysicalRange kThicknessRatio{0.01, 0.5, "(t/c)"};
inline constexpr PhysicalRange kArcRatio{0.0, 0.5, "(a/b)"};
inline constexpr PhysicalRange kLength_m{0.01, 1000.0, "m"};     // span, chord, lines, confluence to CG
inline constexpr PhysicalRange kMountingAngle_deg{-90.0, 90.0, "deg"};  // rigging, hanging: tilts below a right angle
inline constexpr PhysicalRange kEulerAngle_deg{-360.0, 360.0, "deg"};
inline constexpr PhysicalRange kRecordedAngle_deg{-1e6, 1e6, "deg"};  // a recorder may unwrap the yaw
inline constexpr PhysicalRange kAcceleration_mps2{-1e5, 1e5, "m/s^2"};
inline constexpr PhysicalRange kAltitude_m{-500.0, 1e5, "m"};
inline constexpr PhysicalRange kDensity_kgpm3{0.0, 10.0, "kg/m^3"};
inline constexpr PhysicalRange kGravity_mps2{1.0, 30.0, "m/s^2"};
inline constexpr PhysicalRange kSpeed_mps{-1e4, 1e4, "m/s"};     // velocity components, wind
inline constexpr PhysicalRange kBodyRate_dps{-1e5, 1e5, "deg/s"};
inline constexpr PhysicalRange kTime_s{-1e7, 1e7, "s"};           // release and stage start times
inline constexpr PhysicalRange kInflation_s{0.0, 1e4, "s"};
inline constexpr PhysicalRange kDuration_s{1e-3, 1e6, "s"};
inline constexpr PhysicalRange kOutputRate_hz{1e-3, 1e5, "Hz"};
// Output samples of one simulation (duration_s * output_rate_hz): at most 1e7, about 2 GB of states.
inline constexpr double kMaxOutputSamples = 1e7;
}  // namespace bounds

// "" when lo <= value <= hi; else "expected LO to HI UNIT, got VALUE".
std::string rangeProblem(const PhysicalRange& range, double value);

// "" when duration_s * rate_hz gives 1 to bounds::kMaxOutputSamples output samples; else why not.
std::string sampleCountProblem(double duration_s, double rate_hz);

// A number for a message: six significant digits, so 1e308 stays "1e+308", not 309 digits.
std::string shortNumber(double value);

}  // namespace pds
