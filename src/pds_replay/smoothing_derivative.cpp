#include "pds_replay/smoothing_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace pds::replay {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Samples whose offset from the window edge is within this fraction of the window still count,
// so that 50 Hz times written as decimals do not flicker in and out of the window.
constexpr double kWindowEdgeTolerance = 1e-9;
// A fit whose triangular factor has a diagonal this small relative to the largest is singular.
constexpr double kRankTolerance = 1e-12;
constexpr int kSamplesBeyondCoefficients = 1;

// Least-squares polynomial coefficients c (y ~ sum c_k u^k) by Householder QR of the Vandermonde
// matrix; u is the time offset scaled to about [-1, 1] so the columns stay well conditioned.
std::optional<std::vector<double>> fitPolynomial(const std::vector<double>& u, std::vector<double> y, int order) {
  const std::size_t rows = u.size();
  const std::size_t cols = static_cast<std::size_t>(order) + 1;
  std::vector<double> a(rows * cols);  // column-major
  for (std::size_t r = 0; r < rows; ++r) {
    double power = 1.0;
    for (std::size_t c = 0; c < cols; ++c, power *= u[r]) a[c * rows + r] = power;
  }
  double largest_diagonal = 0.0;
  std::vector<double> diagonal(cols);
  for (std::size_t k = 0; k < cols; ++k) {
    double norm = 0.0;
    for (std::size_t r = k; r < rows; ++r) norm += a[k * rows + r] * a[k * rows + r];
    norm = std::sqrt(norm);
    const double alpha = a[k * rows + k] > 0.0 ? -norm : norm;
    diagonal[k] = alpha;
    largest_diagonal = std::max(largest_diagonal, std::abs(alpha));
    if (norm == 0.0) return std::nullopt;
    // Householder vector v = x - alpha e_k stored in place of column k.
    a[k * rows + k] -= alpha;
    double v_norm2 = 0.0;
    for (std::size_t r = k; r < rows; ++r) v_norm2 += a[k * rows + r] * a[k * rows + r];
    if (v_norm2 == 0.0) continue;
    const auto reflect = [&](double* x) {
      double dot = 0.0;
      for (std::size_t r = k; r < rows; ++r) dot += a[k * rows + r] * x[r];
      const double scale = 2.0 * dot / v_norm2;
      for (std::size_t r = k; r < rows; ++r) x[r] -= scale * a[k * rows + r];
    };
    for (std::size_t c = k + 1; c < cols; ++c) reflect(&a[c * rows]);
    reflect(y.data());
  }
  for (std::size_t k = 0; k < cols; ++k)
    if (std::abs(diagonal[k]) <= kRankTolerance * largest_diagonal) return std::nullopt;
  std::vector<double> coefficients(cols);
  for (std::size_t k = cols; k-- > 0;) {
    double sum = y[k];
    for (std::size_t c = k + 1; c < cols; ++c) sum -= a[c * rows + k] * coefficients[c];
    coefficients[k] = sum / diagonal[k];
  }
  return coefficients;
}

void checkArguments(const std::vector<double>& t_s, const std::vector<double>& y, double window_s, int poly_order) {
  if (t_s.size() != y.size())
    throw std::invalid_argument("smoothAndDifferentiate: " + std::to_string(t_s.size()) + " times but " +
                                std::to_string(y.size()) + " values");
  if (!(window_s > 0.0) || !std::isfinite(window_s))
    throw std::invalid_argument("smoothAndDifferentiate: window_s must be a finite number > 0");
  if (poly_order < 1 || poly_order > kMaxSmoothingOrder)
    throw std::invalid_argument("smoothAndDifferentiate: poly_order must be 1.." + std::to_string(kMaxSmoothingOrder));
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (!std::isfinite(t_s[i]) || (i > 0 && !(t_s[i] > t_s[i - 1])))
      throw std::invalid_argument("smoothAndDifferentiate: t_s must be finite and strictly increasing (sample " +
                                  std::to_string(i) + ")");
  }
}

}  // namespace

SmoothedSeries smoothAndDifferentiate(const std::vector<double>& t_s, const std::vector<double>& y, double window_s,
                                      int poly_order) {
  checkArguments(t_s, y, window_s, poly_order);
  SmoothedSeries out{std::vector<double>(y.size(), kNaN), std::vector<double>(y.size(), kNaN)};

  std::vector<double> valid_t, valid_y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    valid_t.push_back(t_s[i]);
    valid_y.push_back(y[i]);
  }
  const std::size_t min_samples = static_cast<std::size_t>(poly_order) + 1 + kSamplesBeyondCoefficients;
  if (valid_t.size() < min_samples) return out;

  const double half_s = 0.5 * window_s;
  const double tolerance_s = kWindowEdgeTolerance * window_s;
  const double first_s = valid_t.front();
  const double last_s = valid_t.back();
  std::vector<double> u, window_y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    const double t = t_s[i];
    double lo_s = t - half_s;
    double hi_s = t + half_s;
    if (lo_s < first_s) {  // shift inward, keeping the full width where the data allow
      lo_s = first_s;
      hi_s = first_s + window_s;
    } else if (hi_s > last_s) {
      hi_s = last_s;
      lo_s = last_s - window_s;
    }
    const auto begin = std::lower_bound(valid_t.begin(), valid_t.end(), lo_s - tolerance_s);
    const auto end = std::upper_bound(valid_t.begin(), valid_t.end(), hi_s + tolerance_s);
    const auto count = static_cast<std::size_t>(end - begin);
    if (count < min_samples) continue;
    u.clear();
    window_y.clear();
    for (auto it = begin; it != end; ++it) {
      u.push_back((*it - t) / half_s);
      window_y.push_back(valid_y[static_cast<std::size_t>(it - valid_t.begin())]);
    }
    const auto c = fitPolynomial(u, window_y, poly_order);
    if (!c) continue;
    out.value[i] = (*c)[0];
    out.derivative[i] = (*c)[1] / half_s;
  }
  return out;
}

}  // namespace pds::replay
