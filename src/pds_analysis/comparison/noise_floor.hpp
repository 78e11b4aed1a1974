// The noise level of a recorded flight, in the units of the comparison cost: the cost between the
// flight and a copy of it whose measured columns are smoothed (Savitzky-Golay, 0.5 s, quadratic),
// i.e. what a perfect model would still score against this flight's sensor noise.
#pragma once

#include "pds_analysis/comparison/comparison.hpp"

namespace pds::analysis {

replay::DropRecord smoothedRecord(const replay::DropRecord& record, double window_s);
// Cost and per-channel RMS (SI) of the flight's noise.
WeightedResiduals noiseFloor(const FlightTarget& target, const CompareOptions& o);

}  // namespace pds::analysis
