#include "pds_analysis/numerics/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace pds::analysis {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double sumSquares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

std::vector<double> clampToBounds(const LmProblem& p, std::vector<double> x) {
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], p.lower[i], p.upper[i]);
  return x;
}
}  // namespace

void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t t = std::min<std::size_t>(n, threads > 0 ? static_cast<std::size_t>(threads) : hw);
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  std::vector<std::thread> pool;
  for (std::size_t k = 0; k < t; ++k)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < n && !failed; i = next++) {
        try {
          f(i);
        } catch (...) {
          if (!failed.exchange(true)) error = std::current_exception();
        }
      }
    });
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

LmResult levenbergMarquardt(const LmProblem& p, const LmOptions& o) {
  const std::size_t n = p.x0.size();
  if (p.lower.size() != n || p.upper.size() != n || p.fd_step.size() != n || (!p.names.empty() && p.names.size() != n))
    throw std::invalid_argument("levenbergMarquardt: parameter vectors differ in length");
  for (std::size_t i = 0; i < n; ++i)
    if (!(p.lower[i] < p.upper[i]) || !(p.fd_step[i] > 0.0))
      throw std::invalid_argument("levenbergMarquardt: parameter " + std::to_string(i) + " has empty bounds or step");

  LmResult res;
  std::atomic<long> evaluations{0}, failed{0};
  auto evaluate = [&](const std::vector<double>& x, std::vector<double>& r) {
    ++evaluations;
    const bool ok = p.residuals(x, r);
    if (!ok) ++failed;
    return ok;
  };

  std::vector<double> x = clampToBounds(p, p.x0), r;
  Eigen::MatrixXd J;
  long jacobian_evaluations = 0;
  if (!evaluate(x, r)) throw std::runtime_error("levenbergMarquardt: the model cannot be evaluated at the start point");
  const std::size_t m = r.size();
  double cost = sumSquares(r);
  res.initial_cost = cost;
  res.cost_history.push_back(cost);

  J.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  auto jacobian = [&](const std::vector<double>& at, const std::vector<double>& r_at) {
    if (p.jacobian) {
      Eigen::MatrixXd J_at;
      ++jacobian_evaluations;
      if (p.jacobian(at, r_at, J_at) && J_at.rows() == static_cast<Eigen::Index>(m) &&
          J_at.cols() == static_cast<Eigen::Index>(n)) {
        J = std::move(J_at);
      } else {
        ++failed;
        J.setZero();  // no information: the next trial steps are plain descent on lambda alone
      }
      return;
    }
    parallelFor(n, o.threads, [&](std::size_t j) {
      std::vector<double> xj = at, rj;
      double h = p.fd_step[j];
      if (xj[j] + h > p.upper[j]) h = -h;  // step inward at the upper bound
      xj[j] += h;
      if (!evaluate(xj, rj) || rj.size() != m) {
        J.col(static_cast<Eigen::Index>(j)).setZero();  // no information in this direction
        return;
      }
      for (std::size_t i = 0; i < m; ++i) J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (rj[i] - r_at[i]) / h;
    });
  };

  double lambda = o.initial_lambda, nu = 2.0;
  jacobian(x, r);
  Eigen::Map<const Eigen::VectorXd> rv0(r.data(), static_cast<Eigen::Index>(m));
  Eigen::MatrixXd A = J.transpose() * J;
  Eigen::VectorXd g = J.transpose() * rv0;
  res.stop_reason = "iteration limit";
  for (int it = 1; it <= o.max_iterations; ++it) {
    res.iterations = it;
    bool accepted = false;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      Eigen::MatrixXd Ad = A;
      Ad.diagonal().array() += lambda * (1.0 + A.diagonal().array());
      const Eigen::VectorXd step = Ad.ldlt().solve(-g);
      std::vector<double> x_new(n);
      for (std::size_t i = 0; i < n; ++i) x_new[i] = x[i] + step(static_cast<Eigen::Index>(i));
      x_new = clampToBounds(p, x_new);
      std::vector<double> r_new;
      const double cost_new = evaluate(x_new, r_new) && r_new.size() == m ? sumSquares(r_new) : kInf;
      // Gain ratio of the actual to the predicted decrease (Nielsen).
      Eigen::VectorXd dx(n);
      for (std::size_t i = 0; i < n; ++i) dx(static_cast<Eigen::Index>(i)) = x_new[i] - x[i];
      const double predicted = -(2.0 * g.dot(dx) + dx.dot(A * dx));
      const double rho = predicted > 0.0 ? (cost - cost_new) / predicted : -1.0;
      if (cost_new < cost && rho > 0.0) {
        accepted = true;
        const double improvement = (cost - cost_new) / std::max(cost, 1e-300);
        double span_step = 0.0;
        for (std::size_t i = 0; i < n; ++i) span_step = std::max(span_step, std::abs(dx(static_cast<Eigen::Index>(i))) / (p.upper[i] - p.lower[i]));
        x = x_new;
        r = r_new;
        cost = cost_new;
        lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2.0;
        res.cost_history.push_back(cost);
        if (o.on_iteration) o.on_iteration({it, cost, lambda, evaluations.load() + jacobian_evaluations});
        if (improvement < o.relative_cost_tolerance) {
          res.converged = true;
          res.stop_reason = "cost change below tolerance";
        } else if (span_step < o.step_tolerance) {
          res.converged = true;
          res.stop_reason = "step below tolerance";
        }
        jacobian(x, r);
        Eigen::Map<const Eigen::VectorXd> rv(r.data(), static_cast<Eigen::Index>(m));
        A = J.transpose() * J;
        g = J.transpose() * rv;
      } else {
        ++res.rejected_steps;
        lambda *= nu;
        nu *= 2.0;
      }
    }
    if (!accepted) {
      res.converged = true;
      res.stop_reason = "no step reduces the cost (at a minimum within the bounds)";
      break;
    }
    if (res.converged) break;
  }

  res.x = x;
  res.cost = cost;
  res.evaluations = evaluations.load();
  res.jacobian_evaluations = jacobian_evaluations;
  res.failed_evaluations = failed.load();
  res.jacobian = J;
  res.residuals = r;
  // Residuals of smoothed 50 Hz records are correlated in time, so they hold fewer independent
  // samples than entries: the variance estimate is scaled by the integrated autocorrelation time
  // tau = 1 + 2 sum_k rho_k (summed until rho_k first drops below zero; Sokal, "Monte Carlo
  // methods in statistical mechanics", 1997), i.e. m / tau effective samples.
  double den = 0.0;
  for (std::size_t i = 0; i < m; ++i) den += r[i] * r[i];
  double tau = 1.0;
  constexpr std::size_t kMaxLag = 200;
  for (std::size_t k = 1; k < std::min(kMaxLag, m) && den > 0.0; ++k) {
    double num = 0.0;
    for (std::size_t i = k; i < m; ++i) num += r[i] * r[i - k];
    const double rho_k = num / den;
    if (rho_k <= 0.0) break;
    tau += 2.0 * rho_k;
  }
  const double dof = static_cast<double>(m > n ? m - n : 1);
  const double s2 = cost / dof * tau;
  res.autocorrelation_time = tau;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::VectorXd inv_s = svd.singularValues();
  const double tol = 1e-12 * std::max(1.0, inv_s.maxCoeff());
  for (Eigen::Index i = 0; i < inv_s.size(); ++i) inv_s(i) = inv_s(i) > tol ? 1.0 / inv_s(i) : 0.0;
  res.covariance = s2 * svd.matrixV() * inv_s.asDiagonal() * svd.matrixU().transpose();
  res.std_error.resize(n);
  res.at_bound.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    res.std_error[i] = std::sqrt(std::max(0.0, res.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))));
    const double span = p.upper[i] - p.lower[i];
    res.at_bound[i] = x[i] <= p.lower[i] + 1e-9 * span || x[i] >= p.upper[i] - 1e-9 * span;
  }
  return res;
}

}  // namespace pds::analysis
