#include "pds_analysis/identification/trim_refit.hpp"

#include <stdexcept>

#include "pds_analysis/identification/fit_basins.hpp"
#include "pds_common/input_error.hpp"

namespace pds::analysis {

std::vector<std::size_t> flightsFlippedByFound(const std::vector<DiagnosisFlight>& as_given,
                                               const std::vector<DiagnosisFlight>& with_found) {
  if (as_given.size() != with_found.size())
    throw std::invalid_argument("flightsFlippedByFound: the same flights needed as given and with what was found");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < as_given.size(); ++i)
    if (as_given[i].inOwnTrim() && !with_found[i].inOwnTrim()) out.push_back(i);
  return out;
}

std::optional<TrimRefit> refitForFlippedTrims(const std::vector<DiagnosisFlight>& as_given,
                                              const std::vector<DiagnosisFlight>& with_found,
                                              const dynamics::Scenario& found_model, const DiagnosisOptions& opt) {
  TrimRefit out;
  out.flipped = flightsFlippedByFound(as_given, with_found);
  if (out.flipped.empty()) return std::nullopt;
  const aero::AeroTable& table = with_found.front().scenario.aero;
  AeroFitOptions a = refitOptions(opt, opt.threads);
  a.starts = 0;  // pds_fit's default: up to kAutoStarts, until one keeps every flight's basin
  // Telling the basins a start ends in needs no 1e-4 convergence: its late steps gain under 0.2 %
  // each (the bench's two-at-once pair); the start that is the refit is taken on to it.
  a.search_relative_cost_tolerance = kTrimSearchRelativeCostTolerance;
  if (opt.progress) a.progress = [&opt](const std::string& line) { opt.progress("trim refit: " + line); };
  AeroFitResult r;
  try {
    r = fitAeroTable(fitFlightsOf(with_found), table, refitBounds(table, opt), a);
  } catch (const InputError& e) {
    // pds_fit's message names its --bounds option; here the entries are the diagnosis' own.
    const std::string what = e.what(), prefix = e.file() + ": ";
    out.failure = e.where().empty() && what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
    out.flights = with_found;
    return out;
  }
  out.starts_tried = r.starts.empty() ? 1 : static_cast<int>(r.starts.size());
  out.fit_cost_before = r.initial_cost;
  out.fit_cost_after = r.final_cost;
  out.simulations = r.simulations;
  out.table = r.table;
  out.keeps_trims = true;
  dynamics::Scenario refitted = found_model;
  refitted.aero = r.table;
  for (const DiagnosisFlight& f : with_found) {
    out.flights.push_back(rebaseDiagnosisFlight(f, refitted, opt.compare));
    out.simulations += 1;
    // pds_fit's own basin rule (fit_basins.hpp): the right side of the split, and the refitted
    // table's stable trim nearest the model's settling the one nearest the flight's.
    const DiagnosisFlight& g = out.flights.back();
    out.keeps_trims = out.keeps_trims && inFlightBasin(g.scenario, g.model_trim, g.flight_trim);
  }
  return out;
}

}  // namespace pds::analysis
