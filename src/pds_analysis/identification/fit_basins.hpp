// Each flight's basin across a fit: the flight's settled trim (dynamics::settledTrim over its last
// 10 s, as reduced) beside the model's with the prior and with the fitted table (and effects), so a
// fit that wins cost by flying a flight into another trim is seen, not hidden in the cost. The
// model is in the flight's basin when both settle on the same side of the scenario's
// trim_split_alpha (low or high) and the table's stable trim (Cm_conf = 0) nearest the model's
// settled alpha is the one nearest the flight's: a table that moved its low trim to 27 deg does not
// hold a flight at 9 deg, nor one at 50 deg when it has a stable trim at 51.
#pragma once

#include <string>
#include <vector>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_dynamics/simulator.hpp"

namespace pds::analysis {

struct FlightBasin {
  std::string flight;
  dynamics::TrimOutcome flight_trim, model_before, model_after;
  bool before_in_flight_basin = true, after_in_flight_basin = true;
  bool lostByTheFit() const { return before_in_flight_basin && !after_in_flight_basin; }
};

// Whether `model` (a flight's scenario with some table and effects), which settled at `model_trim`,
// is in the basin of the flight that settled at `flight_trim` (the rule above).
bool inFlightBasin(const dynamics::Scenario& model, const dynamics::TrimOutcome& model_trim,
                   const dynamics::TrimOutcome& flight_trim);

// Simulates each flight's scenario with the prior table and with the fit's table and effects.
// (A table without a stable trim counts every model as outside the flight's basin.)
std::vector<FlightBasin> fitBasins(const std::vector<FitFlight>& flights, const AeroFitResult& r);

// "" when the fitted model settles each flight in the flight's basin; else one line per flight that
// it does not, naming both trims.
std::string basinWarnings(const std::vector<FlightBasin>& basins);
// One line: where the flight settles and where the model does with the prior and the fitted table.
std::string basinLine(const FlightBasin& b);
// One line: a multi-start fit's start, its end's cost and whether it keeps every flight's basin.
std::string startLine(const FitStart& s);

}  // namespace pds::analysis
