#include "pds_aero/piecewise_linear_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include "pds_common/angles.hpp"

namespace pds::aero {


OutOfRangeError::OutOfRangeError(std::string table, double alpha_rad, double lo_rad, double hi_rad) {
  std::ostringstream s;
  s << "aero table " << table << " looked up at alpha " << alpha_rad * kRadToDeg
    << " deg, outside its breakpoints [" << lo_rad * kRadToDeg << ", " << hi_rad * kRadToDeg
    << "] deg (out_of_range: error)";
  message_ = s.str();
}

PiecewiseLinearTable::PiecewiseLinearTable(std::string name, std::vector<double> alpha_rad,
                                           std::vector<double> values)
    : name_(std::move(name)), alpha_rad_(std::move(alpha_rad)), values_(std::move(values)) {
  if (alpha_rad_.size() != values_.size())
    throw std::invalid_argument(name_ + ": " + std::to_string(alpha_rad_.size()) + " breakpoints but " +
                                std::to_string(values_.size()) + " values (lengths must be equal)");
  if (alpha_rad_.size() < 2)
    throw std::invalid_argument(name_ + ": at least two breakpoints are needed, got " +
                                std::to_string(alpha_rad_.size()));
  for (std::size_t i = 0; i < alpha_rad_.size(); ++i) {
    if (!std::isfinite(alpha_rad_[i]) || !std::isfinite(values_[i]))
      throw std::invalid_argument(name_ + ": entry " + std::to_string(i) + " is not a finite number");
    if (i > 0 && !(alpha_rad_[i] > alpha_rad_[i - 1])) {
      std::ostringstream s;
      s << name_ << ": breakpoints must strictly increase, got " << alpha_rad_[i] * kRadToDeg
        << " deg after " << alpha_rad_[i - 1] * kRadToDeg << " deg (entry " << i << ")";
      throw std::invalid_argument(s.str());
    }
  }
}

std::size_t PiecewiseLinearTable::segmentOf(double alpha_rad) const {
  // Tables hold about a dozen breakpoints: a linear scan beats binary search here.
  std::size_t i = 1;
  const std::size_t last = alpha_rad_.size() - 1;
  while (i < last && alpha_rad >= alpha_rad_[i]) ++i;
  return i - 1;
}

double PiecewiseLinearTable::at(double alpha_rad, bool& out_of_range) const {
  if (alpha_rad <= alpha_rad_.front()) {
    if (alpha_rad < alpha_rad_.front()) out_of_range = true;
    return values_.front();
  }
  if (alpha_rad >= alpha_rad_.back()) {
    if (alpha_rad > alpha_rad_.back()) out_of_range = true;
    return values_.back();
  }
  const std::size_t i = segmentOf(alpha_rad);
  const double f = (alpha_rad - alpha_rad_[i]) / (alpha_rad_[i + 1] - alpha_rad_[i]);
  return values_[i] + f * (values_[i + 1] - values_[i]);
}

double PiecewiseLinearTable::slopeAt(double alpha_rad) const {
  if (alpha_rad <= alpha_rad_.front() || alpha_rad >= alpha_rad_.back()) return 0.0;
  const std::size_t i = segmentOf(alpha_rad);
  return (values_[i + 1] - values_[i]) / (alpha_rad_[i + 1] - alpha_rad_[i]);
}

double PiecewiseLinearTable::weightOf(std::size_t k, double alpha_rad) const {
  if (alpha_rad <= alpha_rad_.front()) return k == 0 ? 1.0 : 0.0;
  if (alpha_rad >= alpha_rad_.back()) return k + 1 == alpha_rad_.size() ? 1.0 : 0.0;
  const std::size_t i = segmentOf(alpha_rad);
  const double f = (alpha_rad - alpha_rad_[i]) / (alpha_rad_[i + 1] - alpha_rad_[i]);
  if (k == i) return 1.0 - f;
  if (k == i + 1) return f;
  return 0.0;
}

}  // namespace pds::aero
