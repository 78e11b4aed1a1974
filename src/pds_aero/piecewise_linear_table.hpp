// One coefficient against alpha: the study's step functions with linear interpolation between
// steps ("Modifying and Optimizing PDS"), i.e. values at strictly increasing alpha breakpoints.
#pragma once

#include <string>
#include <vector>

namespace pds::aero {

// What a lookup outside the breakpoints does. kHold returns the end value (and the caller counts
// such lookups); kError throws pds::aero::OutOfRangeError.
enum class OutOfRangePolicy { kHold, kError };

class OutOfRangeError : public std::exception {
 public:
  OutOfRangeError(std::string table, double alpha_rad, double lo_rad, double hi_rad);
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

class PiecewiseLinearTable {
 public:
  PiecewiseLinearTable() = default;
  // Throws std::invalid_argument when the breakpoints are not strictly increasing, the lengths
  // differ, fewer than two points are given, or a value is not finite.
  PiecewiseLinearTable(std::string name, std::vector<double> alpha_rad, std::vector<double> values);

  // Linear interpolation; out_of_range is set (not cleared) when alpha lies outside the table.
  double at(double alpha_rad, bool& out_of_range) const;
  // Slope d(value)/d(alpha) of the segment holding alpha (0 outside the table).
  double slopeAt(double alpha_rad) const;
  // d(at(alpha))/d(values[k]): the interpolation weight of breakpoint k at alpha.
  double weightOf(std::size_t k, double alpha_rad) const;

  const std::string& name() const { return name_; }
  const std::vector<double>& alphaRad() const { return alpha_rad_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& mutableValues() { return values_; }
  double minAlphaRad() const { return alpha_rad_.front(); }
  double maxAlphaRad() const { return alpha_rad_.back(); }

 private:
  std::size_t segmentOf(double alpha_rad) const;
  std::string name_;
  std::vector<double> alpha_rad_;
  std::vector<double> values_;
};

}  // namespace pds::aero
