// Bounded Levenberg-Marquardt on a residual vector (Marquardt 1963; Nielsen's damping update,
// IMM-REP-1999-05), with the Jacobian from the problem (e.g. forward sensitivities) or by
// one-sided finite differences whose columns are evaluated in parallel. A failed evaluation (a diverged simulation) counts as an infinite cost: the step
// is rejected and the damping raised.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace pds::analysis {

struct LmProblem {
  std::vector<std::string> names;
  std::vector<double> x0, lower, upper;
  std::vector<double> fd_step;  // absolute finite-difference step per parameter
  // Fills r (same length every call); returns false when the model cannot be evaluated there.
  std::function<bool(const std::vector<double>& x, std::vector<double>& r)> residuals;
  // Optional: the Jacobian (r.size() x n) at x, whose residuals from `residuals` are r (the start
  // point's, or the accepted trial's: not evaluated again). When set, it replaces the finite
  // differences; a point where it fails (the model diverges) counts as failed.
  std::function<bool(const std::vector<double>& x, const std::vector<double>& r, Eigen::MatrixXd& J)> jacobian;
};

struct LmIteration {
  int iteration;
  double cost;
  double lambda;
  long evaluations;  // so far: plain residual evaluations plus Jacobian evaluations
};

struct LmOptions {
  int max_iterations = 25;
  double relative_cost_tolerance = 1e-4;  // stop when a step improves the cost by less than this fraction
  double step_tolerance = 1e-6;           // stop when the step is below this fraction of the bounds' span
  // Marquardt's damping, relative to the curvature: the step solves (A + lambda diag(1 + A)) dx = -g,
  // so lambda is dimensionless (it is not scaled by the residuals' units).
  double initial_lambda = 1e-3;
  int threads = 0;  // 0: all hardware threads
  std::function<void(const LmIteration&)> on_iteration;
};

struct LmResult {
  std::vector<double> x;
  double cost = 0.0;  // sum r^2
  double initial_cost = 0.0;
  std::vector<double> cost_history;  // after each accepted iteration, starting with the initial cost
  int iterations = 0;
  long evaluations = 0;  // residual evaluations (each one model run per flight)
  long jacobian_evaluations = 0;  // LmProblem::jacobian calls
  bool converged = false;
  std::string stop_reason;
  // Evaluations the model could not make (a diverged simulation): each counted as an infinite cost
  // (a trial step rejected, or a Jacobian column set to zero).
  long failed_evaluations = 0;
  int rejected_steps = 0;  // trial steps that did not lower the cost (lambda raised)
  Eigen::MatrixXd jacobian;    // at the solution
  std::vector<double> residuals;  // at the solution
  // s^2 (J^T J)^-1, s^2 = cost / (m - n) times the residuals' integrated autocorrelation time;
  // pseudo-inverse if singular.
  Eigen::MatrixXd covariance;
  double autocorrelation_time = 1.0;  // in residual entries
  std::vector<double> std_error;
  std::vector<bool> at_bound;
};

LmResult levenbergMarquardt(const LmProblem& problem, const LmOptions& options = {});

// Runs f(i) for i in [0, n) on up to `threads` threads (0: all), in no particular order.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

}  // namespace pds::analysis
