// What a cost on a page counts, in words (plain UTF-8 text; pages escape it): one wording for the
// comparison, fit and diagnosis pages and comparison.json, made from the options the cost was
// computed with, so that two pages whose costs differ say why.
#pragma once

#include <string>

#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

// "sum over the weighted channels (...) of weight x mean over the compared samples of
// ((model - flight) / scale)^2", the channels with their weights, and the Vh and C_L, C_D rules.
std::string trajectoryCostText(const CompareOptions& o);

// Empty for pds_compare's own rule (Vh skipped where the FADS wind is flagged unreliable); else
// why these options keep those samples and what that does to the cost.
std::string windRuleDifference(const CompareOptions& o);

}  // namespace pds::analysis
