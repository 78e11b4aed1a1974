#include "pds_analysis/identification/diagnosis_rounds.hpp"

#include <chrono>
#include <stdexcept>

#include "pds_analysis/identification/view_combination.hpp"

namespace pds::analysis {

const char* roundsStopName(RoundsStop s) {
  switch (s) {
    case RoundsStop::kNothingSignificant: return "nothing_significant";
    case RoundsStop::kRoundLimit: return "round_limit";
  }
  return "?";
}

dynamics::Scenario DiagnosisRounds::withFound(dynamics::Scenario base) const {
  for (const CandidateVerdict& v : found) base.effects.push_back(fittedSpec(v));
  if (table) base.aero = *table;
  return base;
}

bool DiagnosisRounds::witnessAgrees() const {
  if (!witness || witness->ranking.empty() || rounds.empty() || rounds.front().result.ranking.empty()) return false;
  return witness->ranking.front().candidate.label == rounds.front().result.ranking.front().candidate.label;
}

const std::vector<DiagnosisFlight>& DiagnosisRounds::finalFlights() const {
  if (trimRefitKept()) return trim_refit->flights;
  return stop == RoundsStop::kRoundLimit ? after_limit : rounds.back().flights;
}

std::vector<const std::vector<DiagnosisFlight>*> DiagnosisRounds::flightsByModel() const {
  std::vector<const std::vector<DiagnosisFlight>*> m;
  for (const DiagnosisRound& r : rounds) m.push_back(&r.flights);
  if (stop == RoundsStop::kRoundLimit) m.push_back(&after_limit);
  if (trimRefitKept()) m.push_back(&trim_refit->flights);
  return m;
}

std::vector<std::size_t> DiagnosisRounds::outsideOwnTrim() const {
  std::vector<std::size_t> out;
  if (rounds.empty()) return out;
  const std::vector<DiagnosisFlight>& last = finalFlights();
  for (std::size_t i = 0; i < last.size(); ++i)
    if (!last[i].inOwnTrim()) out.push_back(i);
  return out;
}

std::vector<BasinChange> basinChanges(const std::vector<DiagnosisFlight>& before, const std::vector<DiagnosisFlight>& after,
                                      int round, const std::string& leader) {
  if (before.size() != after.size()) throw std::invalid_argument("basinChanges: the same flights needed before and after");
  std::vector<BasinChange> out;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (before[i].model_trim.high_trim != after[i].model_trim.high_trim)
      out.push_back({round, leader, i, before[i].model_trim, after[i].model_trim, after[i].flight_trim});
  return out;
}

DiagnosisRounds diagnoseInRounds(const dynamics::Scenario& base, std::vector<DiagnosisFlight> flights,
                                 const DiagnosisOptions& opt, int max_rounds) {
  if (max_rounds < 1) throw std::invalid_argument("diagnoseInRounds: max_rounds must be at least 1");
  const auto t0 = std::chrono::steady_clock::now();
  DiagnosisRounds out;
  const bool combined = combinesViews(opt);
  for (int k = 1;; ++k) {
    if (opt.progress) opt.progress("round " + std::to_string(k) + (k == 1 ? " (the model as given)" : " (with what earlier rounds found)"));
    DiagnosisRound round;
    // Views combined: every round's verdict is both views'; round 1's second view is also the witness.
    std::optional<DiagnosisResult> second;
    if (k == 1 && combined) second.emplace();
    round.result = diagnose(flights, opt, second ? &*second : nullptr);
    if (second) out.witness = std::move(second);
    round.flights = flights;  // a copy: the next round rebases `flights`
    out.simulations += round.result.simulations + static_cast<long>(flights.size());
    const bool found = round.result.verdict == Verdict::kEffectFound;
    if (found) {
      out.found.push_back(round.result.ranking.front());
      if (out.found.back().aero_refitted) out.table = out.found.back().table;
    }
    out.rounds.push_back(std::move(round));
    if (k == 1 && opt.witness && !combined) {
      if (opt.progress) opt.progress(std::string("round 1 seen by the ") + domainName(*opt.witness) + " view (a witness: it decides nothing)");
      out.witness = diagnose(out.rounds.front().flights, secondViewOptions(opt));
      out.simulations += out.witness->simulations;
    }
    if (k == 1 && out.witness) {
      if (opt.progress && !out.witness->ranking.empty())
        opt.progress(std::string(out.witnessAgrees() ? "the views agree: " : "the views DISAGREE: ") + domainName(*opt.witness) +
                     " leads with " + out.witness->ranking.front().candidate.label + ", " + domainName(opt.domain) + " with " +
                     (out.rounds.front().result.ranking.empty() ? std::string("nothing") : out.rounds.front().result.ranking.front().candidate.label));
    }
    if (!found) {
      out.stop = RoundsStop::kNothingSignificant;
      break;
    }
    // The next round's flights: against base + everything found so far.
    const dynamics::Scenario with = out.withFound(base);
    for (DiagnosisFlight& f : flights) f = rebaseDiagnosisFlight(std::move(f), with, opt.compare);
    for (BasinChange& c : basinChanges(out.rounds.back().flights, flights, k, out.found.back().candidate.label)) {
      if (opt.progress)
        opt.progress("adding " + c.leader + " moves flight " + flights[c.flight].target.name + "'s simulated drop to the " +
                     (c.after.high_trim ? "high" : "low") + " trim" + (c.intoFlightTrim() ? ", the flight's" : ", away from the flight's"));
      out.basin_changes.push_back(std::move(c));
    }
    if (k == max_rounds) {
      out.stop = RoundsStop::kRoundLimit;
      out.after_limit = std::move(flights);
      break;
    }
  }
  if (opt.refit_on_trim_flip && !out.found.empty() &&
      !flightsFlippedByFound(out.rounds.front().flights, out.finalFlights()).empty()) {
    if (opt.progress)
      opt.progress("everything found moves some flight's simulated drop out of the flight's own trim: refitting the "
                   "table with it held (the study's own step)");
    out.trim_refit = refitForFlippedTrims(out.rounds.front().flights, out.finalFlights(), out.withFound(base), opt);
    out.simulations += out.trim_refit->simulations;
    if (out.trim_refit->keeps_trims) out.table = out.trim_refit->table;
    if (opt.progress)
      opt.progress(out.trim_refit->keeps_trims
                       ? "trim refit: with the refitted table every flight settles in its own trim (the table goes into the overlay)"
                       : "trim refit: no start keeps every flight in its own trim: a finding about the model's trim boundary");
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace pds::analysis
