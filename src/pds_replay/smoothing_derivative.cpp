#include "pds_replay/smoothing_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pds_common/slow_progress.hpp"

namespace pds::replay {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Samples whose offset from the window edge is within this fraction of the window still count,
// so that 50 Hz times written as decimals do not flicker in and out of the window.
constexpr double kWindowEdgeTolerance = 1e-9;
// A fit whose triangular factor has a diagonal this small relative to the largest is singular.
constexpr double kRankTolerance = 1e-12;
constexpr int kSamplesBeyondCoefficients = 1;

// Smoothing weights of a window: the polynomial's value and slope at u = 0 are linear in the
// samples, value = sum w0_r y_r and slope (per unit u) = sum w1_r y_r, with w_k the rows k of the
// least-squares pseudo-inverse R^-1 Q^T of the Vandermonde matrix (Householder QR; u is the time
// offset scaled to about [-1, 1] so the columns stay well conditioned). Returns false if the fit is
// rank deficient.
bool polynomialWeights(const std::vector<double>& u, int order, std::vector<double>& w0, std::vector<double>& w1) {
  const std::size_t rows = u.size();
  const std::size_t cols = static_cast<std::size_t>(order) + 1;
  std::vector<double> a(rows * cols);  // column-major
  for (std::size_t r = 0; r < rows; ++r) {
    double power = 1.0;
    for (std::size_t c = 0; c < cols; ++c, power *= u[r]) a[c * rows + r] = power;
  }
  double largest_diagonal = 0.0;
  std::vector<double> diagonal(cols), v_norm2(cols, 0.0);
  const auto reflect = [&](std::size_t k, double* x) {  // x -= 2 v (v.x) / |v|^2, v in column k
    if (v_norm2[k] == 0.0) return;
    double dot = 0.0;
    for (std::size_t r = k; r < rows; ++r) dot += a[k * rows + r] * x[r];
    const double scale = 2.0 * dot / v_norm2[k];
    for (std::size_t r = k; r < rows; ++r) x[r] -= scale * a[k * rows + r];
  };
  for (std::size_t k = 0; k < cols; ++k) {
    double norm = 0.0;
    for (std::size_t r = k; r < rows; ++r) norm += a[k * rows + r] * a[k * rows + r];
    norm = std::sqrt(norm);
    const double alpha = a[k * rows + k] > 0.0 ? -norm : norm;
    diagonal[k] = alpha;
    largest_diagonal = std::max(largest_diagonal, std::abs(alpha));
    if (norm == 0.0) return false;
    // Householder vector v = x - alpha e_k stored in place of column k.
    a[k * rows + k] -= alpha;
    for (std::size_t r = k; r < rows; ++r) v_norm2[k] += a[k * rows + r] * a[k * rows + r];
    for (std::size_t c = k + 1; c < cols; ++c) reflect(k, &a[c * rows]);
  }
  for (std::size_t k = 0; k < cols; ++k)
    if (std::abs(diagonal[k]) <= kRankTolerance * largest_diagonal) return false;
  // w_k = Q [R^-T e_k; 0], Q = H_0 H_1 ... H_{cols-1}; R(k, c) = a[c * rows + k] for c > k.
  const auto weightsOf = [&](std::size_t k, std::vector<double>& w) {
    w.assign(rows, 0.0);
    for (std::size_t i = 0; i < cols; ++i) {
      double sum = i == k ? 1.0 : 0.0;
      for (std::size_t c = 0; c < i; ++c) sum -= a[i * rows + c] * w[c];
      w[i] = sum / diagonal[i];
    }
    for (std::size_t h = cols; h-- > 0;) reflect(h, w.data());
  };
  weightsOf(0, w0);
  weightsOf(1, w1);
  return true;
}

// Window offsets this close (in units of the half window) share one set of weights: the interior
// windows of evenly sampled data differ only by the rounding of their times.
constexpr double kSameWindowTolerance = 1e-10;

bool sameWindow(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= kSameWindowTolerance)) return false;
  return true;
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
  SmoothedSeries out;
  smoothAndDifferentiate(t_s, y, window_s, poly_order, out);
  return out;
}

void smoothAndDifferentiate(const std::vector<double>& t_s, const std::vector<double>& y, double window_s,
                            int poly_order, SmoothedSeries& out) {
  checkArguments(t_s, y, window_s, poly_order);
  out.value.assign(y.size(), kNaN);
  out.derivative.assign(y.size(), kNaN);

  std::vector<double> valid_t, valid_y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    valid_t.push_back(t_s[i]);
    valid_y.push_back(y[i]);
  }
  const std::size_t min_samples = static_cast<std::size_t>(poly_order) + 1 + kSamplesBeyondCoefficients;
  if (valid_t.size() < min_samples) return;

  const double half_s = 0.5 * window_s;
  const double tolerance_s = kWindowEdgeTolerance * window_s;
  const double first_s = valid_t.front();
  const double last_s = valid_t.back();
  std::vector<double> u, cached_u, w0, w1;
  bool cached_ok = false;
  SlowProgress progress("smoothing and differentiating samples", y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    progress.update(i);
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
    for (auto it = begin; it != end; ++it) u.push_back((*it - t) / half_s);
    if (cached_u.empty() || !sameWindow(u, cached_u)) {
      cached_ok = polynomialWeights(u, poly_order, w0, w1);
      cached_u.swap(u);
    }
    if (!cached_ok) continue;
    const double* window_y = valid_y.data() + (begin - valid_t.begin());
    double value = 0.0, slope = 0.0;
    for (std::size_t r = 0; r < count; ++r) {
      value += w0[r] * window_y[r];
      slope += w1[r] * window_y[r];
    }
    out.value[i] = value;
    out.derivative[i] = slope / half_s;
  }
}

}  // namespace pds::replay
