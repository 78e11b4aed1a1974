// A sensitivity study (format pds-study/1): which parameters of a scenario vary, as a full-factorial
// grid or as Monte Carlo dispersions, and what each run records. Loaded once against the scenario
// it will run on, so every path and value problem is refused before any run starts.
//
//   format: pds-study/1
//   name: pitch_vs_stage2
//   duration_s: 60                 # optional: overrides the scenario's (sweeps are faster)
//   output_rate_hz: 50             # optional: overrides the scenario's output (peak sampling) rate
//   grid:                          # full factorial, first axis slowest
//     initial.pitch_deg: {from: -20, to: 20, steps: 21}
//     staging.stages[1].start_s: {values: [3.5, 4.11, 5.0]}
//   monte_carlo:                   # instead of grid
//     samples: 200
//     seed: 42
//     parameters:
//       initial.pitch_deg: {distribution: normal, mean: 2.5, sigma: 5}
//       aero.CL@10deg: {distribution: uniform, low: 0.7, high: 0.85}
//       effects.stage_lift_loss.factor: {distribution: lognormal, mu: -0.5, sigma: 0.1}
//   compare_combined: [1]          # also run every point with stage 1 combined with stage 2
//   record: [settled_alpha, trim, min_alpha, peak_line_load, peak_q_area, peak_vehicle_accel, diverged]
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/distributions.hpp"
#include "pds_sweep/parameter_path.hpp"

namespace pds::sweep {

struct GridAxis {
  ParameterPath path;
  std::vector<double> values;  // in the order given (from..to, or the list)
};

struct Dispersion {
  ParameterPath path;
  Distribution distribution;
};

struct MonteCarlo {
  long samples = 0;
  std::uint64_t seed = 0;
  std::vector<Dispersion> parameters;
};

// What a run can record (the table's measured columns); `record:` chooses among them.
const std::vector<std::string>& recordableQuantities();

struct Study {
  std::string name;
  std::string source;  // the study file
  std::string text;    // its bytes, for the resume fingerprint
  std::optional<double> duration_s, output_rate_hz;
  std::vector<GridAxis> grid;
  std::optional<MonteCarlo> monte_carlo;
  std::vector<int> compare_combined;  // 1-based stage numbers; empty: no comparison
  std::vector<std::string> record;    // subset of recordableQuantities(), in that order

  bool isGrid() const { return !monte_carlo; }
  std::vector<std::string> parameterNames() const;  // grid axes or dispersions, in file order
  long pointCount() const;                          // grid points or samples
  int variantCount() const { return compare_combined.empty() ? 1 : 2; }
  long runCount() const { return pointCount() * variantCount(); }
  bool records(const std::string& quantity) const;
};

// Throws pds::InputError naming the study file and key for anything it cannot run: an unknown
// format, key or parameter, a bad distribution (unknown name, sigma <= 0, low >= high), a missing
// seed, steps < 1, a value out of a parameter's bounds.
Study loadStudy(const std::filesystem::path& path, const dynamics::Scenario& scenario);
Study parseStudy(const std::string& yaml_text, const std::string& source, const dynamics::Scenario& scenario);

}  // namespace pds::sweep
