// Google Benchmark: the 120 s default V-132 drop (goal: 12 ms or less on one core, i.e. 10,000x
// real time). Reports the right-hand-side evaluations per drop as a counter.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "pds_dynamics/simulator.hpp"

namespace {
const pds::dynamics::Scenario& defaultScenario() {
  static const pds::dynamics::Scenario s = pds::dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  return s;
}

void BM_DefaultDrop120s(benchmark::State& state) {
  long rhs = 0, steps = 0;
  for (auto _ : state) {
    pds::dynamics::Simulator sim(defaultScenario());
    const pds::dynamics::SimulationResult r = sim.run();
    benchmark::DoNotOptimize(r.samples.back().alpha_rad);
    rhs = r.summary.rhs_evaluations;
    steps = r.summary.steps;
  }
  state.counters["rhs_evals"] = static_cast<double>(rhs);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["x_realtime"] = benchmark::Counter(120.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultDrop120s)->Unit(benchmark::kMillisecond);

// The same drop as a sweep runs it: every sample seen, none kept (Simulator::runSummary).
void BM_DefaultDrop120sSummaryOnly(benchmark::State& state) {
  for (auto _ : state) {
    pds::dynamics::Simulator sim(defaultScenario());
    double peak_load_n = 0.0;
    const pds::dynamics::SimulationSummary s =
        sim.runSummary([&](const pds::dynamics::ModelSnapshot& x) { peak_load_n = std::max(peak_load_n, x.line_force_ned.norm()); });
    benchmark::DoNotOptimize(s.trim.settled_alpha_rad);
    benchmark::DoNotOptimize(peak_load_n);
  }
  state.counters["x_realtime"] = benchmark::Counter(120.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultDrop120sSummaryOnly)->Unit(benchmark::kMillisecond);

void BM_RightHandSide(benchmark::State& state) {
  const pds::dynamics::PdsModel model(defaultScenario());
  pds::dynamics::StateVector x = model.initialState();
  pds::staging::StageSchedule realised = defaultScenario().schedule;
  double xdot[pds::dynamics::State::kSize];
  for (auto _ : state) {
    model.derivatives(1.0, x.data(), {&realised}, xdot);
    benchmark::DoNotOptimize(xdot[0]);
  }
}
BENCHMARK(BM_RightHandSide);
}  // namespace

BENCHMARK_MAIN();
