// What the state every run starts from adds to a candidate's parameter errors. Each run of the model
// starts from the record's state at that time (deployment start, and in the segmented view every
// restart), and that state carries the record's noise; the residual-based covariance takes it as
// exact. Linearised, as a consider covariance (Tapley, Schutz & Born, Statistical Orbit
// Determination, 2004, ch. 6): a start-state error e moves the residuals of the samples that run
// scores by S e, and the least-squares estimate by -(J^T J)^+ J^T S e. Errors at different starts
// are independent (different samples), so their variances add.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pds_analysis/identification/diagnosis.hpp"

namespace pds::analysis {

// The start-state variance of each fitted parameter, for the model `with` (the flights' scenarios
// plus these effects) whose weighted residuals over all `flights` (concatenated in order) are `r0`,
// with Jacobian `J`, at the estimate. The start-state errors: the vehicle's pitch and its north,
// east and down velocity, each with the flight's noise level in the matching channel
// (vehicle_pitch, Vh_nowind, Vz). Empty when a perturbed start does not run or r0 and J do not match
// the flights. `as_given` (optional, one per flight, entries may be null): each segmented flight's
// track of the model as given; a window whose rows of J are all zero (the effect does not act
// there) adds nothing whatever its start, and is then taken from it instead of being run (its
// samples then count in the cost's per-channel means as the model as given's do).
std::vector<double> startStateVariance(const std::vector<DiagnosisFlight>& flights,
                                       const std::vector<dynamics::EffectSpec>& with, const Eigen::MatrixXd& J,
                                       const std::vector<double>& r0, const CompareOptions& o, long& simulations,
                                       const std::vector<const ModelTrack*>& as_given = {});

}  // namespace pds::analysis
