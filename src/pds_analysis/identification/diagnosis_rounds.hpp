// Diagnosis in rounds: diagnose, add the leader (fitted) to the model, diagnose again, until no
// candidate is significant. Each round starts from everything found before it, so a model missing
// two effects gets both, the larger first, and the error can be followed round by round per flight.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/identification/trim_refit.hpp"

namespace pds::analysis {

struct DiagnosisRound {
  DiagnosisResult result;
  // As this round judged them (base + everything found before): each one's cost_before is its
  // free-simulation (trajectory) cost, whatever the domain, what pds_compare reports for that model.
  std::vector<DiagnosisFlight> flights;
};

enum class RoundsStop {
  kNothingSignificant,  // the last round's verdict is not effect_found
  kRoundLimit,          // max_rounds reached with an effect still found
};
const char* roundsStopName(RoundsStop s);

// A flight whose free simulation settles in the other trim once a round's leader is added: a
// finding about the model's trim boundary, whatever the cost did (issue: a mended flight can flip
// its partner to the other basin).
struct BasinChange {
  int round = 0;           // 1-based: the round whose leader was added
  std::string leader;      // that leader's label
  std::size_t flight = 0;  // index into the flights
  dynamics::TrimOutcome before, after, flight_trim;
  // Into the flight's own trim (a mend) or out of it (the model's trim boundary in the way).
  bool intoFlightTrim() const { return after.high_trim == flight_trim.high_trim; }
};
// The flights of `after` whose model trim is in the other basin than in `before` (same flights, in order).
std::vector<BasinChange> basinChanges(const std::vector<DiagnosisFlight>& before, const std::vector<DiagnosisFlight>& after,
                                      int round, const std::string& leader);

struct DiagnosisRounds {
  std::vector<DiagnosisRound> rounds;
  std::vector<CandidateVerdict> found;        // each round's leader, in order (fitted)
  std::optional<aero::AeroTable> table;       // the last refitted table among the leaders (--refit-aero)
  // Only when the rounds stopped at their limit: the flights with the last leader added too (else
  // the last round's flights are those with everything found).
  std::vector<DiagnosisFlight> after_limit;
  std::vector<BasinChange> basin_changes;     // every flight a leader moved to the other trim
  // When everything found flipped some flight out of its trim (options.refit_on_trim_flip): the
  // table refitted with it held; `table` is that table only when the refit keeps every trim.
  std::optional<TrimRefit> trim_refit;
  bool trimRefitKept() const { return trim_refit && trim_refit->keeps_trims; }
  RoundsStop stop = RoundsStop::kNothingSignificant;
  // options.witness's view of round 1 (the model as given), when asked for.
  std::optional<DiagnosisResult> witness;
  // Whether the witness' leader is round 1's (its candidate label); false without a witness.
  bool witnessAgrees() const;
  long simulations = 0;
  double wall_s = 0.0;
  const DiagnosisResult& last() const { return rounds.back().result; }
  // The flights against base + everything found, with the trim refit's table when it was kept
  // (cost_before: each flight's final cost).
  const std::vector<DiagnosisFlight>& finalFlights() const;
  // The flights as each model judged them: as given, then after each round's leader (and with the
  // trim refit's table when it was kept).
  std::vector<const std::vector<DiagnosisFlight>*> flightsByModel() const;
  // base + every effect found (and the refitted table): the scenario overlay.yaml describes.
  dynamics::Scenario withFound(dynamics::Scenario base) const;
  // The flights whose simulated drop, with everything found (finalFlights), settles outside the
  // flight's own trim: a finding about the model's trim boundary whether a found effect moved it
  // there (basin_changes) or the model as given already flew it there and nothing found moves it.
  std::vector<std::size_t> outsideOwnTrim() const;
};

// `flights` are prepared against `base` (prepareDiagnosisFlight); each later round takes them
// against base + everything found. max_rounds >= 1 (1: a single diagnosis of the model as given).
DiagnosisRounds diagnoseInRounds(const dynamics::Scenario& base, std::vector<DiagnosisFlight> flights,
                                 const DiagnosisOptions& options, int max_rounds);

}  // namespace pds::analysis
