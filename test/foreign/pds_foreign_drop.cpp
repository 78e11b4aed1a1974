// pds_foreign_drop: generates the mismatch bench from its manifest with the foreign truth model.
//   pds_foreign_drop --bench test/foreign/bench.yaml --out DIR [--case ID]
//     writes every drop (NAME.csv, NAME.yaml, NAME_truth.yaml) and DIR/index.tsv; exits 1 when a
//     drop does not settle in its trim band.
//   pds_foreign_drop --bench FILE --scan CASE --staging NAME [--from DEG --to DEG --step DEG]
//     prints the settled canopy alpha against the initial vehicle pitch (to choose a pair's pitches).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "foreign_bench.hpp"

namespace {
void usage() {
  std::cerr << "usage: pds_foreign_drop --bench FILE --out DIR [--case ID]\n"
               "       pds_foreign_drop --bench FILE --scan CASE --staging NAME [--from DEG --to DEG --step DEG]\n";
}
}  // namespace

int main(int argc, char** argv) {
  std::string bench_path, out, only, scan, staging;
  double from = -20.0, to = 10.0, step = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--bench") bench_path = next();
    else if (a == "--out") out = next();
    else if (a == "--case") only = next();
    else if (a == "--scan") scan = next();
    else if (a == "--staging") staging = next();
    else if (a == "--from") from = std::stod(next());
    else if (a == "--to") to = std::stod(next());
    else if (a == "--step") step = std::stod(next());
    else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else {
      std::cerr << "pds_foreign_drop: unknown argument '" << a << "'\n";
      usage();
      return 2;
    }
  }
  if (bench_path.empty() || (out.empty() && scan.empty())) {
    usage();
    return 2;
  }
  try {
    const pds_foreign::Bench bench = pds_foreign::readBench(bench_path);
    if (!scan.empty()) {
      for (const auto& c : bench.cases) {
        if (c.id != scan) continue;
        pds_foreign::BenchDrop d = c.drops.front();
        if (!staging.empty()) d.staging = staging;
        for (double pitch = from; pitch <= to + 1e-9; pitch += step) {
          d.initial_pitch_deg = pitch;
          const auto run = pds_foreign::simulate(pds_foreign::dropParams(bench, c, d), pds_foreign::dropInitial(d),
                                                 bench.duration_s, bench.rate_hz);
          std::printf("%s staging %s initial pitch %7.2f deg: settled alpha %7.3f deg\n", c.id.c_str(),
                      d.staging.c_str(), pitch, run.settled_alpha_deg);
        }
        return 0;
      }
      std::cerr << "pds_foreign_drop: no case '" << scan << "' in " << bench_path << "\n";
      return 2;
    }
    std::filesystem::create_directories(out);
    std::ofstream index(std::filesystem::path(out) / "index.tsv");
    index << "case\texpect\tlow\thigh\tlow_alpha_deg\thigh_alpha_deg\tcomparable\n";
    int misses = 0;
    for (const auto& c : bench.cases) {
      if (!only.empty() && c.id != only) continue;
      const auto drops = pds_foreign::generateCase(bench, c, out);
      std::string expect, comparable;
      for (const auto& e : c.expect) expect += (expect.empty() ? "" : ",") + e;
      for (const auto& [k, v] : c.comparable) comparable += (comparable.empty() ? "" : ";") + k + "=" + std::to_string(v);
      index << c.id << "\t" << expect << "\t" << drops[0].name << "\t" << drops[1].name << "\t"
            << drops[0].settled_alpha_deg << "\t" << drops[1].settled_alpha_deg << "\t"
            << (comparable.empty() ? "-" : comparable) << "\n";
      for (std::size_t i = 0; i < drops.size(); ++i) {
        const bool ok = pds_foreign::inTrimBand(c.drops[i].trim, drops[i].settled_alpha_deg);
        std::printf("%-24s settled %7.3f deg (%s trim %s)\n", drops[i].name.c_str(), drops[i].settled_alpha_deg,
                    c.drops[i].trim.c_str(), ok ? "ok" : "MISSED");
        misses += ok ? 0 : 1;
      }
    }
    if (!index) throw std::runtime_error("cannot write " + (std::filesystem::path(out) / "index.tsv").string());
    if (misses) {
      std::cerr << "pds_foreign_drop: " << misses << " drop(s) missed their trim band\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "pds_foreign_drop: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
