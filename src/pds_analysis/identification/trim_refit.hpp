// The study's own step when an effect mends one flight and flips another ("Modifying and Optimizing
// PDS": the table was re-optimised with the corrections in): when everything the diagnosis found
// sends some flight's free simulation out of the flight's own trim, which the model as given
// reached, the table is refitted with the found effects held at their fitted values (pds_fit's lm
// with its basin-keeping starts). Kept only when every flight then settles in its own trim; when
// none of the starts gets there, that is a finding about the model's trim boundary, reported as such.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/diagnosis.hpp"

namespace pds::analysis {

// The refit's multi-start search stops each start once a step gains under this fraction of the
// cost (AeroFitOptions::search_relative_cost_tolerance); the refit itself converges to the lm default.
inline constexpr double kTrimSearchRelativeCostTolerance = 1e-2;

struct TrimRefit {
  std::vector<std::size_t> flipped;  // flights in their own trim as given, out of it with everything found
  int starts_tried = 0;              // the fit's lm starts (pds_fit's auto: up to 6)
  double fit_cost_before = 0.0, fit_cost_after = 0.0;  // pds_fit's trajectory cost, all flights
  long simulations = 0;
  bool keeps_trims = false;  // with the refitted table every flight settles in its own basin (inFlightBasin)
  std::string failure;       // why no refit could run (no table entry the flights visit); "" when it ran
  aero::AeroTable table;     // the refitted table (used only when keeps_trims)
  // Against base + everything found + the refitted table: cost_before and model_trim anew.
  std::vector<DiagnosisFlight> flights;
};

// The flights out of their own trim with everything found that reached it as given (same flights,
// in order); empty: nothing to refit for.
std::vector<std::size_t> flightsFlippedByFound(const std::vector<DiagnosisFlight>& as_given,
                                               const std::vector<DiagnosisFlight>& with_found);

// The refit for `with_found` (the flights against `found_model`: base + everything found), when some
// flight was flipped (else nullopt). Entries: refitBounds(opt); the effects stay as found. When no
// entry can be fitted, `failure` says why and `flights` are `with_found`.
std::optional<TrimRefit> refitForFlippedTrims(const std::vector<DiagnosisFlight>& as_given,
                                              const std::vector<DiagnosisFlight>& with_found,
                                              const dynamics::Scenario& found_model, const DiagnosisOptions& opt);

}  // namespace pds::analysis
