// pds_bench_footprint: how far each bench case's hidden effect moves its records, against how far
// the analysed model is from them without it (bench_footprint.hpp).
//   pds_bench_footprint --bench test/foreign/bench.yaml --model config/v132.yaml --work DIR [--case ID]
// A TSV on stdout (case, drop, footprint, mismatch, ratio, where the drop settles with and without the
// effect, and whether the drop with it settles in its trim band); progress on stderr.
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

#include "bench_footprint.hpp"

namespace {
void usage() {
  std::cerr << "usage: pds_bench_footprint --bench FILE --model SCENARIO.yaml --work DIR [--case ID]\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string bench_path, model, work, only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--bench" || a == "--model" || a == "--work" || a == "--case") && i + 1 >= argc) {
      std::cerr << "pds_bench_footprint: " << a << " needs a value\n";
      return 2;
    }
    if (a == "--bench") bench_path = argv[++i];
    else if (a == "--model") model = argv[++i];
    else if (a == "--work") work = argv[++i];
    else if (a == "--case") only = argv[++i];
    else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else {
      std::cerr << "pds_bench_footprint: unknown argument '" << a << "'\n";
      usage();
      return 2;
    }
  }
  if (bench_path.empty() || model.empty() || work.empty()) {
    usage();
    return 2;
  }
  try {
    const pds_foreign::Bench bench = pds_foreign::readBench(bench_path);
    const pds::dynamics::Scenario base = pds::dynamics::loadScenario(model);
    std::printf("case\tdrop\tfootprint\tmismatch\tratio\tsettled_with_deg\tsettled_without_deg\tin_band\n");
    bool any = false;
    for (const pds_foreign::BenchCase& c : bench.cases) {
      if (!only.empty() && c.id != only) continue;
      any = true;
      std::cerr << "pds_bench_footprint: " << c.id << "\n";
      for (const pds_foreign::DropFootprint& f : pds_foreign::caseFootprint(bench, c, base, work)) {
        std::printf("%s\t%s\t%.6g\t%.6g\t%.4g\t%.2f\t%.2f\t%s\n", f.case_id.c_str(), f.trim.c_str(), f.footprint,
                    f.mismatch, f.ratio(), f.settled_with_deg, f.settled_without_deg, f.in_band ? "yes" : "no");
        std::fflush(stdout);
      }
    }
    if (!any) throw std::runtime_error("no case '" + only + "' in " + bench_path);
  } catch (const std::exception& e) {
    std::cerr << "pds_bench_footprint: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
