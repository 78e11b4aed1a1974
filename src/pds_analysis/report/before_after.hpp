// Each flight against the model before and after a change (the fitted table, a diagnosed effect),
// as pds_compare would show it with that change as its overlay: the fit and diagnosis reports
// write it into their own comparison/ folder and show its channel plots.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pds_analysis/report/comparison_output.hpp"

namespace pds::analysis {

struct BeforeAfterFlight {
  const FlightTarget* target;
  dynamics::Scenario before, after;
};

// The flights' ids are "f<k>_<name>" as pds_compare makes them. Throws dynamics::SimulationError
// when a model cannot fly a flight.
ComparisonRun beforeAfterComparison(const std::vector<BeforeAfterFlight>& flights, const std::string& before_label,
                                    const std::string& after_label, const CompareOptions& o,
                                    const std::string& model_source, const std::string& change);

// A file-name safe version of a flight name (letters, digits, - and _ kept).
std::string fileSafeName(const std::string& s);

// The <img> tags of the comparison's channel plots (before and after on each), relative to the
// report that holds the comparison in `folder`; only the named channels when `channels` is not
// empty. Empty when the comparison has no plots.
std::string beforeAfterPlotsHtml(const ComparisonRun& run, const std::string& folder,
                                 const std::vector<std::string>& channels = {});

}  // namespace pds::analysis
