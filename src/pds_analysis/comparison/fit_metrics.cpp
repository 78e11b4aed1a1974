#include "pds_analysis/comparison/fit_metrics.hpp"

#include <cmath>

namespace pds::analysis {

void FitAccumulator::add(double y, double r, double t_s) {
  ++n_;
  const double yhat = y + r;
  sum_r_ += r;
  sum_r2_ += r * r;
  sum_yhat2_ += yhat * yhat;
  sum_y2_ += y * y;
  const double d = y - mean_y_;
  mean_y_ += d / static_cast<double>(n_);
  m2_y_ += d * (y - mean_y_);
  if (std::abs(r) > max_abs_) {
    max_abs_ = std::abs(r);
    max_t_s_ = t_s;
  }
}

FitMetrics FitAccumulator::result() const {
  FitMetrics m;
  m.n = n_;
  if (n_ == 0) return m;
  const double n = static_cast<double>(n_);
  m.rmse = std::sqrt(sum_r2_ / n);
  m.bias = sum_r_ / n;
  // MATLAB compare: fit = 100 (1 - ||y - yhat|| / ||y - mean(y)||); undefined for a constant y.
  if (m2_y_ > 0.0) m.fit_percent = 100.0 * (1.0 - std::sqrt(sum_r2_) / std::sqrt(m2_y_));
  // Theil (1966) inequality coefficient U.
  const double denom = std::sqrt(sum_yhat2_ / n) + std::sqrt(sum_y2_ / n);
  m.theil_u = denom > 0.0 ? m.rmse / denom : 0.0;
  m.max_abs_error = max_abs_;
  m.max_error_t_s = max_t_s_;
  return m;
}

}  // namespace pds::analysis
