// summary.json of a sweep: outcome counts, the acceptable (low-trim) range along every grid axis
// with the grid values that bound it, load envelopes, the combined-stages comparison, and for Monte
// Carlo the probability of the low trim.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_sweep/run_result.hpp"
#include "pds_sweep/study.hpp"

namespace pds::sweep {

// `results`: every run of the study, in index order.
nlohmann::json sweepSummary(const Study& study, const dynamics::Scenario& scenario, const std::vector<RunResult>& results);

// Percentile p (0..100) of `v` by linear interpolation between order statistics (Hyndman & Fan
// type 7, the default of numpy and R). NaN for an empty set.
double percentile(std::vector<double> v, double p);

}  // namespace pds::sweep
