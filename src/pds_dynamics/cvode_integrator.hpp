// The one place that talks to SUNDIALS CVODES (6.x API). Owns the solver with RAII, keeps C++
// exceptions from crossing the C boundary, and restarts the solver where the right-hand side has
// a kink (stage events). Outputs are interpolated by CVODES (CV_NORMAL), never forced by the step.
// Optionally integrates forward sensitivities dx/dp alongside the state (staggered corrector,
// sensitivity error control on), carried across restarts.
#pragma once

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

  // sensitivity_rhs(t, x, xdot, j, s_j, sdot_j) fills sdot_j = (df/dx) s_j + df/dp_j.
  using SensitivityRhs = std::function<void(double, const double*, const double*, int, const double*, double*)>;

  CvodeIntegrator(int n, Rhs rhs, const IntegratorSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // (Re)starts the solver at t0 from x0 (history discarded: use at every kink of the RHS).
  void restart(double t0, const double* x0);
  // Integrates to t_out (<= t_stop) without stepping past t_stop, writing x(t_out).
  void advanceTo(double t_out, double t_stop, double* x_out);

  // Before the first restart(): integrate ns sensitivities from zero; p_scale[j] is the typical
  // magnitude of parameter j (it scales the sensitivities' error tolerances, CVodeSensEEtolerances).
  void enableSensitivities(int ns, SensitivityRhs sensitivity_rhs, const std::vector<double>& p_scale);
  // dx/dp at the last output of advanceTo() (zeros before it), row-major: [j * n + i] = dx_i/dp_j.
  const std::vector<double>& sensitivities() const;

  long rhsEvaluations() const;
  long steps() const;
  double lastStep() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pds::dynamics
