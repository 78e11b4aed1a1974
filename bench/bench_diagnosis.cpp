// Benchmark (not a test) of the default diagnosis of one low/high pair of the mismatch bench (issue
// 15, "Speed": within 60 s on 2 cores): the foreign model's case (default inflation_lag, whose
// effect is found in round 1), then pds_diagnose's defaults through the library: segmented view,
// every round's verdict combined with the trajectory view's and calibrated with the shipped
// config/diagnosis_null_calibration.yaml, rounds until nothing significant remains.
// Usage: bench_diagnosis [case=inflation_lag] [threads=2]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../test/unit/temp_dir_support.hpp"
#include "foreign_bench.hpp"
#include "pds_analysis/identification/diagnosis_rounds.hpp"
#include "pds_common/heap_retention.hpp"
#include "pds_replay/drop_record.hpp"

using namespace pds;

int main(int argc, char** argv) {
  retainFreedHeapMemory();  // as pds_diagnose does
  const std::string id = argc > 1 ? argv[1] : "inflation_lag";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::filesystem::path src(PDS_SOURCE_DIR);
  const pds_foreign::Bench bench = pds_foreign::readBench(src / "test/foreign/bench.yaml");
  const pds_foreign::BenchCase* c = nullptr;
  for (const auto& k : bench.cases)
    if (k.id == id) c = &k;
  if (!c) {
    std::fprintf(stderr, "bench_diagnosis: no case %s in test/foreign/bench.yaml\n", id.c_str());
    return 2;
  }
  test::TempDir dir("bench_diagnosis");
  const auto drops = pds_foreign::generateCase(bench, *c, dir.path());
  const dynamics::Scenario base = dynamics::loadScenario((src / "config/v132.yaml").string());
  analysis::DiagnosisOptions opt;
  opt.domain = analysis::DiagnosisDomain::kSegmented;
  opt.witness = analysis::DiagnosisDomain::kTrajectory;
  opt.calibration = analysis::loadNullCalibration((src / "config/diagnosis_null_calibration.yaml").string());
  opt.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<analysis::DiagnosisFlight> flights;
  for (const auto& d : drops)
    flights.push_back(analysis::prepareDiagnosisFlight(base, replay::readDropRecord((dir.path() / d.name).string()), opt.compare));
  const analysis::DiagnosisRounds r = analysis::diagnoseInRounds(base, std::move(flights), opt, 4);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("case %s: %zu round(s), found %s, %ld simulations, %.1f s wall on %d threads (issue 15 asks <= 60 s on 2 cores)\n",
              id.c_str(), r.rounds.size(), r.found.empty() ? "nothing" : r.found.front().candidate.label.c_str(), r.simulations,
              wall_s, threads);
  return 0;
}
