#include "pds_analysis/identification/fit_basins.hpp"

#include <cmath>

#include "pds_analysis/report/run_summary.hpp"
#include "pds_common/angles.hpp"
#include "pds_common/readable_number.hpp"

namespace pds::analysis {
namespace {
// Whether the stable trim of the scenario's table nearest `a` is the one nearest `b`.
bool sameBasin(const dynamics::Scenario& sc, double a_rad, double b_rad) {
  const std::vector<aero::Trim> trims = tableTrims(sc);
  auto nearest = [&](double alpha) {
    int best = -1;
    for (std::size_t k = 0; k < trims.size(); ++k)
      if (trims[k].stable() && (best < 0 || std::abs(trims[k].alpha_rad - alpha) < std::abs(trims[best].alpha_rad - alpha)))
        best = static_cast<int>(k);
    return best;
  };
  const int na = nearest(a_rad);
  return na >= 0 && na == nearest(b_rad);
}

std::string degText(const dynamics::TrimOutcome& t) { return fixedText(degrees(t.settled_alpha_rad), 2) + " deg"; }
}  // namespace

bool inFlightBasin(const dynamics::Scenario& model, const dynamics::TrimOutcome& model_trim,
                   const dynamics::TrimOutcome& flight_trim) {
  return model_trim.high_trim == flight_trim.high_trim &&
         sameBasin(model, model_trim.settled_alpha_rad, flight_trim.settled_alpha_rad);
}

std::vector<FlightBasin> fitBasins(const std::vector<FitFlight>& flights, const AeroFitResult& r) {
  std::vector<FlightBasin> out;
  for (const FitFlight& f : flights) {
    FlightBasin b;
    b.flight = f.target.name;
    b.flight_trim = flightTrim(f.target, f.scenario.trim_split_alpha_rad);
    dynamics::Scenario before = f.scenario;
    before.aero = r.prior;
    b.model_before = dynamics::Simulator(before).run().summary.trim;
    dynamics::Scenario after = f.scenario;
    after.aero = r.table;
    after.effects.insert(after.effects.end(), r.effects.begin(), r.effects.end());
    b.model_after = dynamics::Simulator(after).run().summary.trim;
    b.before_in_flight_basin = inFlightBasin(before, b.model_before, b.flight_trim);
    b.after_in_flight_basin = inFlightBasin(after, b.model_after, b.flight_trim);
    out.push_back(b);
  }
  return out;
}

std::string basinWarnings(const std::vector<FlightBasin>& basins) {
  std::string out;
  for (const FlightBasin& b : basins) {
    if (b.after_in_flight_basin) continue;
    out += "the fitted model settles " + b.flight + " at " + degText(b.model_after) + ", the flight at " +
           degText(b.flight_trim) + ", another trim: " +
           (b.lostByTheFit() ? "the fit moved it out of the flight's basin (the prior table: " + degText(b.model_before) + ")"
                             : "the prior table (" + degText(b.model_before) + ") did not settle it in the flight's basin either") +
           "\n";
  }
  return out;
}

std::string basinLine(const FlightBasin& b) {
  return b.flight + " settles at " + degText(b.flight_trim) + "; the model at " +
         fixedText(degrees(b.model_before.settled_alpha_rad), 2) + " (prior) and " + degText(b.model_after) + " (fitted)";
}

std::string startLine(const FitStart& s) {
  std::string line = "start " + std::to_string(s.start) + ": ";
  if (s.diverged) line += "diverged at its start";
  else line += "cost " + significantText(s.cost, 6) + (s.keeps_basins ? ", every flight in its own basin" : ", some flight in another basin");
  return line + (s.chosen ? " (the fit)" : "");
}

}  // namespace pds::analysis
