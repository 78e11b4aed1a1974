// Benchmark (not a test) of the aero fit on two synthetic flights (p3d5_like: low trim, p3d3_like:
// high trim; made with a known table, sensor noise on) from the same starting table (the prior):
// the study's random search with a fixed budget, then lm, and how many simulations and how much
// wall time lm needs to reach the random search's final cost.
// Usage: bench_fit [budget=2000] [threads=2] [duration_s=120]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "../test/unit/diagnosis_test_support.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_common/heap_retention.hpp"

using namespace pds;

int main(int argc, char** argv) {
  retainFreedHeapMemory();  // as pds_fit does
  const long budget = argc > 1 ? std::atol(argv[1]) : 2000;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const double duration_s = argc > 3 ? std::atof(argv[3]) : 120.0;
  dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  const aero::AeroTable prior = base.aero;
  aero::AeroTable truth = prior;
  // The truth: every visited-looking entry changed by a few percent, alternating sign.
  int k = 0;
  for (const aero::TableEntry& e : truth.entries()) {
    if (e.alpha_rad < -0.1 || e.alpha_rad > 1.3) continue;
    truth.setValue(e, truth.value(e) * ((k % 2) ? 1.06 : 0.94) + ((k % 3) ? 0.0 : 0.005));
    ++k;
  }
  std::vector<analysis::FitFlight> flights;
  std::uint64_t seed = 900;
  for (const char* v : {"p3d5_like.yaml", "p3d3_like_pitch.yaml"}) {
    dynamics::Scenario s = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + v);
    s.duration_s = duration_s;
    s.aero = truth;
    flights.push_back(analysis::prepareFitFlight(base, test::syntheticFlight(s, {}, seed++), analysis::CompareOptions{}));
  }
  const analysis::FitBounds bounds = analysis::relativeFitBounds(prior, 0.3, 0.05);
  analysis::AeroFitOptions o;
  o.lm.threads = threads;
  o.method = analysis::FitMethod::kRandom;
  o.budget = budget;
  const analysis::AeroFitResult rr = analysis::fitAeroTable(flights, prior, bounds, o);
  int fitted = 0;
  for (const auto& c : rr.coefficients) fitted += c.fitted_flag;
  std::printf("flights: 2 x %.0f s; coefficients fitted: %d of 35 (the others unvisited)\n", duration_s, fitted);
  std::printf("random: cost %.4g -> %.4g, %ld simulations, %.2f s (1 thread)\n", rr.initial_cost, rr.final_cost,
              rr.simulations, rr.wall_s);
  o.method = analysis::FitMethod::kLm;
  const analysis::AeroFitResult rl = analysis::fitAeroTable(flights, prior, bounds, o);
  std::printf("lm (%d threads, %s): cost %.4g -> %.6g, %ld simulations (%ld with sensitivities), %.2f s, %d iterations (%s)\n",
              threads, rl.jacobian.c_str(), rl.initial_cost, rl.final_cost, rl.simulations, rl.sensitivity_simulations,
              rl.wall_s, rl.iterations, rl.stop_reason.c_str());
  bool reached = false;
  for (const analysis::CostPoint& p : rl.cost_history)
    if (p.cost <= rr.final_cost) {
      std::printf("lm reached random's final cost %.4g after %ld simulations, %.2f s (random: %ld simulations, %.2f s)\n",
                  rr.final_cost, p.simulations, p.wall_s, rr.simulations, rr.wall_s);
      reached = true;
      break;
    }
  if (!reached) std::printf("lm did not reach random's final cost %.4g\n", rr.final_cost);
  if (std::getenv("PDS_BENCH_FD")) {
    o.jacobian = analysis::JacobianMethod::kFiniteDifferences;
    const analysis::AeroFitResult rf = analysis::fitAeroTable(flights, prior, bounds, o);
    std::printf("lm with finite differences: cost %.4g -> %.4g, %ld simulations, %.2f s, %d iterations (%s)\n",
                rf.initial_cost, rf.final_cost, rf.simulations, rf.wall_s, rf.iterations, rf.stop_reason.c_str());
  }
  double err_r = 0.0, err_l = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < rl.coefficients.size(); ++i) {
    if (!rl.coefficients[i].fitted_flag) continue;
    const double t = truth.value(truth.entries()[i]);
    err_r += std::abs(rr.coefficients[i].fitted - t);
    err_l += std::abs(rl.coefficients[i].fitted - t);
    ++n;
  }
  std::printf("mean |fitted - truth| over fitted coefficients: random %.4f, lm %.4f\n", err_r / n, err_l / n);
  return 0;
}
