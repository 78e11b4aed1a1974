// The weighted residuals of one flight and their Jacobian with respect to aero-table entries from
// ONE simulation: CVODES integrates the state's sensitivities to the entries alongside the state,
// and each Jacobian column is the change of the residuals when the outputs are moved to first
// order along a sensitivity (central difference of the algebraic output map, no re-integration).
// Stage times triggered by dynamic pressure are held at the run's own (their dependence on the
// table is not differentiated).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pds_aero/aero_table.hpp"
#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

struct SensitivityResiduals {
  std::vector<double> r;  // as evaluateModel(...).r
  Eigen::MatrixXd J;      // r.size() x entries.size(): d r / d (entry value)
  long rhs_evaluations = 0;              // state
  long sensitivity_rhs_evaluations = 0;  // sensitivities (one model evaluation per entry per call)
};

// `steps[j]` is the size of the one-sided output-map difference of entry j (the map is smooth: any
// small step gives the same column to first order); throws dynamics::SimulationError when the
// model diverges.
SensitivityResiduals sensitivityResiduals(const dynamics::Scenario& scenario, const FlightTarget& target,
                                          const CompareOptions& o, const std::vector<aero::TableEntry>& entries,
                                          const std::vector<double>& steps);

}  // namespace pds::analysis
