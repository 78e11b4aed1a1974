#include "pds_common/physical_bounds.hpp"

#include <cmath>
#include <sstream>

namespace pds {

std::string shortNumber(double value) {
  std::ostringstream o;
  o.precision(6);
  o << value;
  return o.str();
}

std::string rangeProblem(const PhysicalRange& range, double value) {
  if (value >= range.lo && value <= range.hi) return "";
  return "expected " + shortNumber(range.lo) + " to " + shortNumber(range.hi) + " " + range.unit + ", got " +
         shortNumber(value);
}

std::string sampleCountProblem(double duration_s, double rate_hz) {
  const double samples = std::floor(duration_s * rate_hz + 1e-9);
  if (samples >= 1.0 && samples <= bounds::kMaxOutputSamples) return "";
  return "duration_s * output_rate_hz = " + shortNumber(duration_s) + " s * " + shortNumber(rate_hz) + " Hz gives " +
         shortNumber(samples) + " output samples; expected 1 to " + shortNumber(bounds::kMaxOutputSamples);
}

}  // namespace pds
