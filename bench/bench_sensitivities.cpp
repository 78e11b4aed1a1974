// Benchmark (not a test): the cost of one lm Jacobian on a 120 s flight with the entries a
// P3D5-like drop visits: a plain model evaluation, the forward-sensitivity run alone, and the
// whole sensitivityResiduals (run + one central difference of the output map per entry).
#include <benchmark/benchmark.h>

#include "../test/unit/diagnosis_test_support.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/numerics/sensitivity_jacobian.hpp"
#include "pds_common/heap_retention.hpp"

using namespace pds;

namespace {
const bool kHeapRetained = (retainFreedHeapMemory(), true);  // as pds_fit does

struct Setup {
  analysis::CompareOptions o;
  analysis::FitFlight flight;
  std::vector<aero::TableEntry> entries;
  Setup() {
    dynamics::Scenario s = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/p3d5_like.yaml");
    const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
    flight = analysis::prepareFitFlight(base, test::syntheticFlight(s, {}, 3), o);
    analysis::AeroFitOptions fo;
    const auto visits = analysis::visitedEntries({flight}, base.aero, fo);
    const auto all = base.aero.entries();
    for (std::size_t e = 0; e < all.size(); ++e)
      if (visits[0][e]) entries.push_back(all[e]);
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}
}  // namespace

static void BM_PlainEvaluation120s(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(analysis::evaluateModel(s.flight.scenario, {}, s.flight.target, s.o).cost);
}
BENCHMARK(BM_PlainEvaluation120s)->Unit(benchmark::kMillisecond);

static void BM_SensitivityRunOnly120s(benchmark::State& state) {
  const Setup& s = setup();
  long sens_evals = 0;
  for (auto _ : state) {
    dynamics::Simulator sim(s.flight.scenario, {}, nullptr, s.flight.target.inputs);
    sim.enableTableSensitivities(s.entries, std::vector<double>(s.entries.size(), 0.1));
    const auto r = sim.run();
    sens_evals = r.summary.sensitivity_rhs_evaluations;
    benchmark::DoNotOptimize(r.samples.size());
  }
  state.counters["entries"] = static_cast<double>(s.entries.size());
  state.counters["sens_rhs_evals"] = static_cast<double>(sens_evals);
}
BENCHMARK(BM_SensitivityRunOnly120s)->Unit(benchmark::kMillisecond);

static void BM_SensitivityJacobian120s(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state)
    benchmark::DoNotOptimize(analysis::sensitivityResiduals(s.flight.scenario, s.flight.target, s.o, s.entries,
                                                            std::vector<double>(s.entries.size(), 1e-3)).J.size());
  state.counters["entries"] = static_cast<double>(s.entries.size());
}
BENCHMARK(BM_SensitivityJacobian120s)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
