#include "pds_common/linear_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pds_common/angles.hpp"

namespace pds {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double difference(double y0, double y1, double angle_period) {
  return angle_period > 0.0 ? wrapAngle(y1 - y0, angle_period) : y1 - y0;
}
}  // namespace

double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq, OutsideTable outside) {
  if (x.empty() || std::isnan(xq)) return kNaN;
  const bool hold = outside == OutsideTable::kHoldEnds;
  if (xq <= x.front()) return hold || xq == x.front() ? y.front() : kNaN;
  if (xq >= x.back()) return hold || xq == x.back() ? y.back() : kNaN;
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
  const double f = (xq - x[i]) / (x[i + 1] - x[i]);
  return y[i] + f * (y[i + 1] - y[i]);
}

void interpolateAscending(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& xq,
                          double end_tolerance, double angle_period, std::vector<double>& out) {
  out.assign(xq.size(), kNaN);
  if (x.empty()) return;
  std::size_t j = 0;
  for (std::size_t i = 0; i < xq.size(); ++i) {
    const double q = xq[i];
    if (q < x.front() - end_tolerance || q > x.back() + end_tolerance) continue;
    if (x.size() == 1 || q >= x.back()) {
      out[i] = y.back();
      continue;
    }
    if (q <= x.front()) {
      out[i] = y.front();
      continue;
    }
    while (j + 2 < x.size() && x[j + 1] < q) ++j;
    const double f = (q - x[j]) / (x[j + 1] - x[j]);
    out[i] = y[j] + f * difference(y[j], y[j + 1], angle_period);
  }
}

double interpolateFinite(const std::vector<double>& x, const std::vector<double>& y, double xq, double angle_period) {
  if (x.empty() || std::isnan(xq)) return kNaN;
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin());
  std::size_t before = hi;  // hi: none yet
  for (std::size_t i = hi; i-- > 0;)
    if (std::isfinite(y[i])) {
      before = i;
      break;
    }
  if (before == hi) return kNaN;
  if (x[before] == xq) return y[before];
  for (std::size_t after = hi; after < y.size(); ++after)
    if (std::isfinite(y[after])) {
      // The later sample unwrapped next to the earlier one, then linear.
      const double y0 = y[before], y1 = angle_period > 0.0 ? y0 + difference(y0, y[after], angle_period) : y[after];
      const double f = (xq - x[before]) / (x[after] - x[before]);
      return y0 + f * (y1 - y0);
    }
  return kNaN;
}

}  // namespace pds
