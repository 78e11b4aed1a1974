// Linear interpolation in a table (x, y), the one implementation behind the environment's density
// and wind tables, the flight reduction's density table, the flight inputs effects read, the
// comparison's alignment of a model on the flight's times and a record's state at its deployment
// start. Precondition of every function (not checked here, on the simulation's hot path): x
// strictly increasing and y.size() == x.size(); the readers of every table check it and name the
// file and key (scenario_yaml.cpp, drop_record_meta_reader.cpp, drop_record_csv.cpp).
#pragma once

#include <vector>

namespace pds {

// What a lookup outside [x.front(), x.back()] gives.
enum class OutsideTable { kHoldEnds, kNaN };

// y at xq, linear in the segment x[i] <= xq < x[i + 1] (so exactly y[i] at every x[i]); NaN for a
// NaN xq or an empty table.
double interpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq, OutsideTable outside);

// y at every xq[k] (ascending, one pass over the table) into `out`: NaN outside
// [x.front() - end_tolerance, x.back() + end_tolerance], the end value within the tolerance past an
// end. Linear in the segment x[j] < xq <= x[j + 1] (at an interior x[i], y[i - 1] + 1 * (y[i] -
// y[i - 1]): a NaN y[i - 1] gives NaN there). `angle_period` > 0 (2 pi, 360): y is an angle and each
// segment goes the shorter way round (the result is not wrapped).
void interpolateAscending(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& xq,
                          double end_tolerance, double angle_period, std::vector<double>& out);

// y at xq between the nearest samples with a finite y at or before xq and after it (a finite sample
// at xq itself: its value); NaN when either side has none. `angle_period` as above.
double interpolateFinite(const std::vector<double>& x, const std::vector<double>& y, double xq, double angle_period);

}  // namespace pds
