// Goodness of fit of a model output against a measured one, as system identification reports it.
#pragma once

#include <cstddef>
#include <limits>

namespace pds::analysis {

struct FitMetrics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t n = 0;
  double rmse = kNaN;           // sqrt(mean r^2), r = model - flight
  double bias = kNaN;           // mean r
  double fit_percent = kNaN;    // 100 (1 - ||y - yhat|| / ||y - mean(y)||), MATLAB `compare`'s NRMSE fit
  double theil_u = kNaN;        // sqrt(mean r^2) / (sqrt(mean yhat^2) + sqrt(mean y^2)): 0 perfect, 1 worst
  double max_abs_error = kNaN;  // largest |r|
  double max_error_t_s = kNaN;  // its time (the record's time_s: s since vehicle release)
};

// Adds pairs one at a time (flight y, residual r = yhat - y already wrapped for angles, time).
class FitAccumulator {
 public:
  void add(double y, double r, double t_s);
  FitMetrics result() const;
  std::size_t size() const { return n_; }

 private:
  std::size_t n_ = 0;
  double sum_r_ = 0.0, sum_r2_ = 0.0, sum_yhat2_ = 0.0, sum_y2_ = 0.0;
  double mean_y_ = 0.0, m2_y_ = 0.0;  // Welford: sum (y - mean)^2 without cancellation
  double max_abs_ = -1.0, max_t_s_ = 0.0;
};

}  // namespace pds::analysis
