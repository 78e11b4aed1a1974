// Runs of a study: which parameter values run i has, the scenario they make, one run's result, and
// many runs on local threads. Run i depends only on (study, scenario, i): the order or place in
// which runs execute changes nothing in their results.
#pragma once

#include <functional>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/run_result.hpp"
#include "pds_sweep/study.hpp"

namespace pds::sweep {

struct RunSpec {
  long index = 0;
  long point = 0;          // grid point or Monte Carlo sample
  bool combined = false;   // the compare_combined variant of the point
  std::vector<double> values;  // one per Study::parameterNames()
};

// Runs are numbered point * variantCount() + variant (variant 0 separate, 1 combined); grid points
// in full-factorial order, the first axis slowest; Monte Carlo sample p draws from (seed, p).
RunSpec runSpec(const Study& study, long index);

// The scenario of a run: the study's duration and output rate, every parameter, then the combines.
// Throws pds::InputError or std::invalid_argument when the values make no usable scenario.
dynamics::Scenario scenarioForRun(const dynamics::Scenario& base, const Study& study, const RunSpec& run);

// Never throws for a bad run: an unusable scenario is kInvalid, a failed simulation kDiverged.
RunResult executeRun(const dynamics::Scenario& base, const Study& study, const RunSpec& run);

// Executes the runs listed in `todo` on `threads` threads. on_done sees each result as it finishes
// (one call at a time, in completion order). Once should_stop() returns true no new run starts; the
// runs in progress finish and are reported. Returns the number of runs done.
long runParallel(const dynamics::Scenario& base, const Study& study, const std::vector<long>& todo, int threads,
                 const std::function<bool()>& should_stop, const std::function<void(const RunResult&)>& on_done);

}  // namespace pds::sweep
