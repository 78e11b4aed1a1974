// The one place that talks to SUNDIALS CVODE (6.x API). Owns the solver with RAII, keeps C++
// exceptions from crossing the C boundary, and restarts the solver where the right-hand side has
// a kink (stage events). Outputs are interpolated by CVODE (CV_NORMAL), never forced by the step.
#pragma once

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "pds_dynamics/scenario.hpp"

namespace pds::dynamics {

// CVODE failed: flag and time of failure, plus the message of an exception the RHS threw.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double t_s) : std::runtime_error(what), t_s_(t_s) {}
  double t_s() const { return t_s_; }

 private:
  double t_s_;
};

class CvodeIntegrator {
 public:
  // rhs(t, x, xdot) may throw; the exception is rethrown from advanceTo().
  using Rhs = std::function<void(double, const double*, double*)>;

  CvodeIntegrator(int n, Rhs rhs, const IntegratorSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // (Re)starts the solver at t0 from x0 (history discarded: use at every kink of the RHS).
  void restart(double t0, const double* x0);
  // Integrates to t_out (<= t_stop) without stepping past t_stop, writing x(t_out).
  void advanceTo(double t_out, double t_stop, double* x_out);

  long rhsEvaluations() const;
  long steps() const;
  double lastStep() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pds::dynamics
