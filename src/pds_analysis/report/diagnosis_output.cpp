#include "pds_analysis/report/diagnosis_output.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "pds_analysis/identification/view_combination.hpp"
#include "pds_analysis/report/cost_text.hpp"
#include "pds_common/angles.hpp"
#include "pds_common/physical_bounds.hpp"
#include "pds_common/readable_number.hpp"
#include "pds_common/run_index.hpp"

namespace pds::analysis {

namespace {
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

const char* trimName(const dynamics::TrimOutcome& t) {
  return !std::isfinite(t.settled_alpha_rad) ? "unknown" : t.high_trim ? "high" : "low";
}

nlohmann::json pairs(const std::vector<std::pair<std::string, double>>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, x] : v) j[k] = x;
  return j;
}
}  // namespace

nlohmann::json candidateJson(const CandidateVerdict& v, const std::vector<std::string>& flight_names) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : v.candidate.settings) params[name] = value;
  nlohmann::json estimates = nlohmann::json::array();
  for (const ParameterEstimate& p : v.params) {
    params[p.name] = p.value;
    estimates.push_back({{"name", p.name}, {"value", p.value}, {"std_error", finiteOrNull(p.std_error)},
                         {"start_state_std_error", finiteOrNull(p.start_state_std_error)},
                         {"model_form_std_error", finiteOrNull(p.model_form_std_error)},
                         {"null_value", p.null_value}, {"z", finiteOrNull(p.z)}, {"at_bound", p.at_bound}, {"unit", p.unit}});
  }
  nlohmann::json j = {{"effect", v.candidate.effect},
                      {"label", v.candidate.label},
                      {"description", v.candidate.description},
                      {"params", params},
                      {"estimates", estimates},
                      {"cost_before", v.cost_before},
                      {"cost_after", v.cost_after},
                      {"cost_reduction_pct", v.cost_reduction_pct},
                      {"held_out_reduction_pct", v.held_out_reduction_pct},
                      {"score", v.score},
                      {"significant", v.significant},
                      {"null_probability", finiteOrNull(v.null_probability)},
                      {"null_probability_any_candidate", finiteOrNull(v.null_probability_any)},
                      {"simulations", v.simulations},
                      {"diverged_evaluations", v.diverged_evaluations},
                      {"lm_cost_history", v.lm_cost_history}};
  if (std::isfinite(v.combined_held_out_pct)) {
    j["second_view_held_out_reduction_pct"] = finiteOrNull(v.second_view_held_out_pct);
    j["combined_held_out_reduction_pct"] = v.combined_held_out_pct;
  }
  if (v.failed) j["failure"] = v.failure;
  if (v.inert) j["inert"] = "the cost does not change anywhere in the candidate's range: not fitted";
  if (!v.held_out_estimates.empty()) {
    nlohmann::json held = nlohmann::json::array();
    for (const CandidateVerdict::HeldOutEstimate& e : v.held_out_estimates) {
      nlohmann::json trained_on = nlohmann::json::array(), values = nlohmann::json::object();
      for (std::size_t k : e.trained_on) trained_on.push_back(flight_names.at(k));
      for (std::size_t i = 0; i < e.values.size() && i < v.params.size(); ++i) values[v.params[i].name] = e.values[i];
      held.push_back({{"trained_on", trained_on}, {"params", values}});
    }
    j["held_out_estimates"] = held;
    j["restarted_from_held_out"] = v.restarted_from_held_out;
  }
  if (!v.blind_flights.empty()) {
    nlohmann::json blind = nlohmann::json::array();
    for (std::size_t k : v.blind_flights) blind.push_back(flight_names.at(k));
    j["blind_flights"] = blind;
  }
  if (!v.acts.stages.empty())
    j["acts"] = {{"t_since_release_s", {v.acts.t_start_s, v.acts.t_end_s}},
                 {"stages", v.acts.stages},
                 {"parafoil_alpha_deg", {v.acts.alpha_lo_deg, v.acts.alpha_hi_deg}},
                 {"channels", v.acts.channels}};
  if (!v.confounded.empty()) {
    nlohmann::json c = nlohmann::json::array();
    for (const auto& [entry, corr] : v.confounded) c.push_back({{"coefficient", entry}, {"abs_correlation", corr}});
    j["confounded_with"] = c;
  }
  return j;
}

nlohmann::json diagnosisJson(const DiagnosisResult& r, const std::vector<DiagnosisFlight>& flights, const DiagnosisOptions& o) {
  nlohmann::json j;
  j["format"] = "pds-diagnosis/1";
  j["domain"] = domainName(r.domain);
  j["verdict"] = verdictName(r.verdict);
  j["explanation"] = r.explanation;
  j["cost_before"] = r.cost_before;
  j["noise_floor_cost"] = r.noise_cost;
  if (r.domain == DiagnosisDomain::kEquationError) j["view_floor_cost"] = r.view_floor_cost;
  j["noise_factor"] = o.noise_factor;
  nlohmann::json fl = nlohmann::json::array();
  for (std::size_t k = 0; k < flights.size(); ++k) {
    nlohmann::json noise = nlohmann::json::object();
    for (const ChannelInfo& info : channelInfos())
      if (o.compare.weight[index(info.id)] > 0.0) noise[info.name] = flights[k].noise_channel_rms[index(info.id)] * info.display_per_si;
    nlohmann::json e = {{"name", flights[k].target.name}, {"cost_before", flights[k].cost_before},
                        {"noise_floor_cost", flights[k].noise_cost}, {"noise_rms_display_units", noise},
                        {"scenario_notes", flights[k].notes}};
    // cost_before above is the trajectory's (the simulated drop); the ranking's are in r.domain.
    if (r.domain != DiagnosisDomain::kTrajectory && k < r.flight_cost_before.size()) e["cost_before_in_domain"] = r.flight_cost_before[k];
    fl.push_back(e);
  }
  j["flights"] = fl;
  nlohmann::json ranking = nlohmann::json::array();
  for (const CandidateVerdict& v : r.ranking) ranking.push_back(candidateJson(v, r.flight_names));
  j["ranking"] = ranking;
  if (r.aero_refit.done)
    j["aero_refit"] = {{"cost_prior_table", r.aero_refit.cost_prior_table},
                       {"cost_refitted", r.aero_refit.cost_refitted},
                       {"coefficients", r.aero_refit.coefficients},
                       {"simulations", r.aero_refit.simulations},
                       {"note", "the table refitted alone is the base every candidate is judged against; each candidate "
                                "is then fitted jointly with the table (its table: the leader's fitted_table.yaml)"}};
  if (r.domain == DiagnosisDomain::kEquationError)
    j["equation_error"] = {{"residual", "(C_flight - C_predicted) q S' / (M g), over 0.01: force errors in 1 % of the weight"},
                           {"channels", {"CL", "CD"}},
                           {"held_out", "the candidate fitted without a flight, then held while the table is refitted on that flight alone"}};
  j["signature"] = {{"channels", pairs(r.channel_cost)}, {"stages", pairs(r.stage_cost)}, {"alpha_bins", pairs(r.alpha_bin_cost)}};
  j["options"] = {{"domain", domainName(o.domain)},
                  {"refit_aero", o.refit_aero},
                  {"parameter_penalty_pct", o.parameter_penalty_pct},
                  {"significance_z", o.significance_z},
                  {"min_held_out_reduction_pct", o.min_held_out_reduction_pct},
                  {"parafoil_pitch", replay::name(o.compare.parafoil_pitch)},
                  {"held_out", flights.size() >= 2 ? "leave one flight out" : "alternate time windows"}};
  if (o.domain == DiagnosisDomain::kSegmented) j["options"]["segment_window_s"] = o.segment_window_s;
  if (o.calibration) {
    const bool both = r.combined_with.has_value();
    j["calibration"] = {{"source", o.calibration->source},
                        {"generated_by", o.calibration->generated_by},
                        {"null_pairs", o.calibration->largest_held_out_pct.size()},
                        {"false_alarm_rate", o.false_alarm_rate},
                        {"held_out_bound_pct", predictiveBound(verdictNull(*o.calibration, both), o.false_alarm_rate)},
                        {"rule", both ? "significant: a combined held-out gain (the mean of the two views' gains, each "
                                        "clamped to 0-100 %) whose probability on a null pair (the largest of any "
                                        "candidate, Student-t predictive) is at most false_alarm_rate"
                                      : "significant: a held-out gain whose probability on a null pair (the largest of any "
                                        "candidate, Student-t predictive) is at most false_alarm_rate"}};
    if (both) {
      j["calibration"]["views"] = {domainName(r.domain), domainName(*r.combined_with)};
      j["second_view_cost_before"] = r.second_view_cost_before;
    }
  } else
    j["calibration"] = {{"source", nullptr}, {"rule", "uncalibrated: z >= significance_z and held out >= min_held_out_reduction_pct"}};
  j["simulations"] = r.simulations;  // no wall time (pds_diagnose prints it): same inputs, same bytes
  return j;
}

nlohmann::json diagnosisJson(const DiagnosisRounds& rounds, const DiagnosisOptions& o) {
  nlohmann::json j = diagnosisJson(rounds.last(), rounds.rounds.back().flights, o);
  j["format"] = "pds-diagnosis/2";  // /1 had one round and no `rounds`, `found`, `stop`
  nlohmann::json each = nlohmann::json::array();
  for (std::size_t k = 0; k < rounds.rounds.size(); ++k) {
    nlohmann::json r = diagnosisJson(rounds.rounds[k].result, rounds.rounds[k].flights, o);
    r.erase("format");
    r.erase("options");
    r["round"] = k + 1;
    each.push_back(std::move(r));
  }
  j["rounds"] = each;
  nlohmann::json found = nlohmann::json::array();
  for (std::size_t k = 0; k < rounds.found.size(); ++k) {
    nlohmann::json v = candidateJson(rounds.found[k], rounds.rounds.front().result.flight_names);
    v["round"] = k + 1;
    found.push_back(std::move(v));
  }
  j["found"] = found;
  j["stop"] = roundsStopName(rounds.stop);
  // Each flight's free simulation (cost and settled trim): the model as given, then after each leader.
  nlohmann::json fall = nlohmann::json::array(), trims = nlohmann::json::array();
  const std::vector<const std::vector<DiagnosisFlight>*> models = rounds.flightsByModel();
  for (std::size_t i = 0; i < models.front()->size(); ++i) {
    nlohmann::json cost = nlohmann::json::array(), alpha = nlohmann::json::array(), basin = nlohmann::json::array();
    for (const std::vector<DiagnosisFlight>* m : models) {
      cost.push_back((*m)[i].cost_before);
      alpha.push_back(finiteOrNull(degrees((*m)[i].model_trim.settled_alpha_rad)));
      basin.push_back(trimName((*m)[i].model_trim));
    }
    const DiagnosisFlight& f = (*models.front())[i];
    fall.push_back({{"flight", f.target.name}, {"cost", cost}});
    trims.push_back({{"flight", f.target.name},
                     {"flight_settled_alpha_deg", finiteOrNull(degrees(f.flight_trim.settled_alpha_rad))},
                     {"flight_trim", trimName(f.flight_trim)},
                     {"model_settled_alpha_deg", alpha},
                     {"model_trim", basin}});
  }
  j["trajectory_cost_by_round"] = fall;
  j["trim_by_round"] = trims;
  nlohmann::json changes = nlohmann::json::array();
  for (const BasinChange& c : rounds.basin_changes)
    changes.push_back({{"round", c.round},
                       {"leader", c.leader},
                       {"flight", (*models.front())[c.flight].target.name},
                       {"from", trimName(c.before)},
                       {"to", trimName(c.after)},
                       {"model_settled_alpha_deg", {finiteOrNull(degrees(c.before.settled_alpha_rad)),
                                                    finiteOrNull(degrees(c.after.settled_alpha_rad))}},
                       {"flight_trim", trimName(c.flight_trim)},
                       {"into_flight_trim", c.intoFlightTrim()},
                       {"note", c.intoFlightTrim() ? "with this effect the simulated drop reaches the flight's own trim"
                                                   : "a finding about the model's trim boundary: with this effect the "
                                                     "simulated drop leaves the flight's trim for the other basin"}});
  j["basin_changes"] = changes;
  nlohmann::json outside = nlohmann::json::array();
  for (std::size_t i : rounds.outsideOwnTrim()) {
    const DiagnosisFlight &given = (*models.front())[i], &last = (*models.back())[i];
    outside.push_back({{"flight", given.target.name},
                       {"flight_trim", trimName(given.flight_trim)},
                       {"model_trim_as_given", trimName(given.model_trim)},
                       {"model_trim_with_found", trimName(last.model_trim)},
                       {"note", given.inOwnTrim() ? "a found effect moved the simulated drop out of the flight's trim "
                                                    "(basin_changes): the model's trim boundary"
                                                  : "the model as given already flies this drop to the other trim and "
                                                    "nothing found moves it back: the model's trim boundary"}});
  }
  j["outside_own_trim"] = outside;
  if (rounds.trim_refit) {
    const TrimRefit& t = *rounds.trim_refit;
    nlohmann::json flipped = nlohmann::json::array(), after = nlohmann::json::array();
    for (std::size_t i : t.flipped) flipped.push_back((*models.front())[i].target.name);
    for (const DiagnosisFlight& f : t.flights)
      after.push_back({{"flight", f.target.name},
                       {"cost", f.cost_before},
                       {"model_settled_alpha_deg", finiteOrNull(degrees(f.model_trim.settled_alpha_rad))},
                       {"model_trim", trimName(f.model_trim)},
                       {"flight_trim", trimName(f.flight_trim)}});
    j["trim_refit"] = {{"flipped_by_found", flipped},
                       {"starts", t.starts_tried},
                       {"fit_cost", {t.fit_cost_before, t.fit_cost_after}},
                       {"keeps_trims", t.keeps_trims},
                       {"failure", t.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.failure)},
                       {"flights", after},
                       {"note", t.keeps_trims ? "the table refitted with everything found held keeps every flight in its "
                                                "own trim: it is the overlay's table (fitted_table.yaml)"
                                              : "a finding about the model's trim boundary: no refit start keeps every "
                                                "flight in its own trim with what was found; the overlay holds the "
                                                "effects alone"}};
  }
  if (rounds.witness) {
    const DiagnosisResult& w = *rounds.witness;
    nlohmann::json top = nlohmann::json::array();
    for (std::size_t i = 0; i < w.ranking.size() && i < 3; ++i)
      top.push_back({{"label", w.ranking[i].candidate.label},
                     {"held_out_reduction_pct", w.ranking[i].held_out_reduction_pct},
                     {"significant_uncalibrated", w.ranking[i].significant}});
    j["witness"] = {{"domain", domainName(w.domain)},
                    {"cost_before", w.cost_before},
                    {"leaders", top},
                    {"agrees_with_round_1", rounds.witnessAgrees()},
                    {"note", rounds.last().combined_with
                                 ? "round 1 (the model as given) in the second view, whose held-out gains every round's "
                                   "verdict combines (ranking: combined_held_out_reduction_pct); its own ranking here"
                                 : "round 1 (the model as given) seen by a second view, uncalibrated; it decides nothing"}};
  }
  j["simulations"] = rounds.simulations;
  return j;
}

std::string foundOverlayYaml(const DiagnosisRounds& r, const std::string& provenance) {
  if (r.found.empty()) return "";
  std::ostringstream o;
  o << std::setprecision(10);
  o << "# Scenario overlay written by pds_diagnose: adds every effect the rounds found, with its fitted parameters.\n";
  o << "# " << provenance << "\n";
  for (std::size_t k = 0; k < r.found.size(); ++k) {
    const CandidateVerdict& v = r.found[k];
    o << "# round " << k + 1 << ": " << v.candidate.label << ", cost " << v.cost_before << " -> " << v.cost_after << " ("
      << v.cost_reduction_pct << "% fitted, " << v.held_out_reduction_pct << "% held out)\n";
  }
  o << "# Use it: pds_compare --model SCENARIO --overlay THIS ..., or roslaunch pds deployment.launch overlay:=THIS\n";
  o << "format: pds-scenario/1\n";
  if (r.table)
    o << "aero: {table: fitted_table.yaml}  # "
      << (r.trimRefitKept() ? "refitted with the effects held, which had moved a flight out of its trim"
                            : "refitted jointly with the effects (--refit-aero)")
      << "\n";
  o << "effects:\n";
  for (const CandidateVerdict& v : r.found) dynamics::writeEffectEntry(o, fittedSpec(v), true);
  return o.str();
}

namespace {
std::string esc(const std::string& s) { return htmlEscape(s); }
std::string cost(double v) { return significantText(v, 4); }
std::string pct(double v) { return percentText(v); }

std::string trimText(const dynamics::TrimOutcome& t) {
  return std::string(trimName(t)) + " trim, " + fixedText(degrees(t.settled_alpha_rad), 1) + "&deg;";
}

// Vh samples the diagnosis compares and pds_compare does not (FADS wind flagged unreliable), per flight.
std::string keptWindSamples(const std::vector<DiagnosisFlight>& flights) {
  std::string s;
  for (const DiagnosisFlight& f : flights) {
    std::size_t n = 0;
    for (bool u : f.target.reduction.wind_unreliable) n += u ? 1 : 0;
    s += (s.empty() ? "" : ", ") + esc(f.target.name) + " " + std::to_string(n) + " of " +
         std::to_string(f.target.reduction.wind_unreliable.size());
  }
  return s;
}

// The refit of the table with everything found held, run because it flipped some flight's trim.
void trimRefitHtml(std::ostream& h, const TrimRefit& t, const std::vector<DiagnosisFlight>& as_given) {
  h << "<h3>Table refitted because a found effect flipped a trim</h3><p>With everything found, the simulated drop of ";
  for (std::size_t k = 0; k < t.flipped.size(); ++k)
    h << (k == 0 ? "" : ", ") << esc(as_given[t.flipped[k]].target.name);
  h << " leaves the trim the model as given reached.";
  if (!t.failure.empty()) {
    h << " No refit of the table could run (" << esc(t.failure) << "): the basin change stands as a finding about "
         "the model's trim boundary.</p>";
    return;
  }
  h << " The table was refitted with the effects held (pds_fit's lm, "
    << t.starts_tried << " start" << (t.starts_tried == 1 ? "" : "s") << ", trajectory cost " << cost(t.fit_cost_before)
    << " &rarr; " << cost(t.fit_cost_after) << "). ";
  if (t.keeps_trims)
    h << "With the refitted table every flight settles in its own trim: it is the overlay's table "
         "(<code>fitted_table.yaml</code>) and the last column above.</p>";
  else
    h << "<b>No start keeps every flight in its own trim: a finding about the model's trim boundary</b>, not a worse "
         "model; the overlay holds the effects alone. With the best refitted table:</p>";
  h << "<ul>";
  for (const DiagnosisFlight& f : t.flights)
    h << "<li>" << esc(f.target.name) << ": the flight settles at the " << trimText(f.flight_trim) << ", the model at the "
      << trimText(f.model_trim) << " (cost " << cost(f.cost_before) << ")</li>";
  h << "</ul>";
}

// What the ranking's costs are in `domain`.
std::string rankingCostText(DiagnosisDomain domain, const DiagnosisOptions& o) {
  if (domain == DiagnosisDomain::kEquationError)
    return "the equation-error cost summed over the flights: (C<sub>flight</sub> &minus; C<sub>predicted</sub>) q S' / "
           "(M g) over 0.01, squared and summed over C<sub>L</sub> and C<sub>D</sub> samples (force errors in 1 % of the "
           "weight)";
  if (domain == DiagnosisDomain::kSegmented)
    return "the segmented cost summed over the flights: the trajectory cost's formula with each sample scored against "
           "a run of the model restarted from the record's state (runs of " + shortNumber(o.segment_window_s) +
           " s, one every " + shortNumber(0.5 * o.segment_window_s) + " s), so a drop the model would fly into the other "
           "trim is still judged where the flight is; it is not the trajectory cost of the table above";
  return "the trajectory cost summed over the flights (the table above)";
}

// What every cost on the page counts.
void costDefinitions(std::ostream& h, const DiagnosisRounds& rounds, const DiagnosisOptions& o) {
  h << "<div class=\"costs\"><b>What the costs count.</b><ul><li><b>Trajectory cost</b> of a flight (the table "
       "below, the flights of each round): its free simulation against the record, "
    << esc(trajectoryCostText(o.compare)) << ".";
  if (!o.compare.exclude_unreliable_wind)
    h << " <b>Why it differs from pds_compare's:</b> " << esc(windRuleDifference(o.compare))
      << " Vh samples flagged unreliable, kept here: " << keptWindSamples(rounds.rounds.front().flights) << ".";
  h << "</li><li><b>Cost before / after</b> in a ranking: " << rankingCostText(rounds.last().domain, o)    << ", with the round's base model and with the candidate fitted to all flights together. <b>Reduction</b>: 100 "
       "(before &minus; after) / before. <b>Held-out reduction</b>: the same on data the candidate was not fitted to ("
    << (rounds.rounds.front().flights.size() >= 2 ? "fitted without a flight, scored on it"
                                                   : "fitted on alternate 10 s windows, scored on the others")
    << ")."
    << (rounds.last().combined_with
            ? std::string(" <b>Combined</b>: the mean of the two views' held-out reductions, each clamped to 0-100 % (a "
                          "view's loss does not count against a candidate: the free flight loses wherever a candidate "
                          "moves a flight across the trim boundary); the score and the verdict read it.")
            : std::string())
    << " <b>Score</b>: the " << (rounds.last().combined_with ? "combined" : "held-out") << " reduction less "
    << fixedText(o.parameter_penalty_pct, 1) << " points per fitted parameter. <b>Significant</b>: "
    << (o.calibration ? std::string(rounds.last().combined_with ? "a combined" : "a held-out") +
                            " gain this large appears with no effect present (the null probability, the "
                        "largest of any candidate on a null pair of " + esc(o.calibration->source) + ") at most " +
                            fixedText(100.0 * o.false_alarm_rate, 1) + " % of the time"
                      : "its presence parameter is at least " + shortNumber(o.significance_z) +
                            " standard errors from its null and its held-out reduction at least " +
                            percentText(o.min_held_out_reduction_pct) + " % (uncalibrated)")
    << ".</li><li><b>Noise floor</b>: the cost a perfect model would score against the "
       "flights' sensor noise.</li><li><b>Residual signature</b>: the round's base cost summed by channel, by stage and "
       "by 10&deg; parafoil-alpha bin.</li></ul></div>";
}

// One round: its verdict, flights, ranking (with its chart), leader and the base model's residual signature.
void roundHtml(std::ostream& h, const DiagnosisResult& r, const std::vector<DiagnosisFlight>& flights,
               const std::string& chart) {
  h << "<p class=\"verdict\">Verdict: <b>" << r.verdict << "</b>. " << esc(r.explanation) << "</p>";
  if (r.domain == DiagnosisDomain::kEquationError)
    h << "<p>Domain: <b>equation error</b>. The model is evaluated along each measured flight, not simulated: the "
         "study's C<sub>L</sub> and C<sub>D</sub> from F = Ma against what the model predicts the reduction would report "
         "at the flight's own alpha, stage and speed (costs in force errors of 1 % of the weight). The before/after "
         "plots below are simulated drops.</p>";
  h << "<p>Flights (trajectory cost, noise floor):";
  for (const DiagnosisFlight& f : flights)
    h << " " << esc(f.target.name) << " (" << cost(f.cost_before) << ", " << cost(f.noise_cost) << ")";
  h << ". Ranking cost before (" << r.domain << "): " << cost(r.cost_before) << " (noise floor " << cost(r.noise_cost)
    << "). Candidates fitted "
    << "to all flights together; held-out: "
    << (flights.size() >= 2 ? "fitted without a flight, scored on it" : "fitted on alternate 10 s windows, scored on the others")
    << ". Simulations: " << r.simulations << ".</p>";
  h << "<h3>Ranking</h3>";
  if (!chart.empty())
    h << "<img src=\"" << chart << "\" width=\"760\" alt=\"held-out reduction of each candidate\"><br>";
  const bool calibrated = std::any_of(r.ranking.begin(), r.ranking.end(),
                                      [](const CandidateVerdict& v) { return std::isfinite(v.null_probability_any); });
  const bool both = r.combined_with.has_value();
  h << "<table><tr><th>#</th><th>candidate</th><th>fitted parameters</th><th>cost before</th>"
       "<th>cost after</th><th>reduction %</th><th>held-out reduction %</th>"
    << (both ? std::string("<th>held out, ") + domainName(*r.combined_with) + " view %</th><th>combined %</th>" : std::string())
    << "<th>score</th>" << (calibrated ? "<th>null probability</th>" : "") << "<th>significant</th></tr>";
  for (std::size_t i = 0; i < r.ranking.size(); ++i) {
    const CandidateVerdict& v = r.ranking[i];
    h << "<tr" << (v.significant ? " class=\"sig\"" : "") << "><td>" << i + 1 << "</td><td class=\"l\">" << esc(v.candidate.label)
      << "</td><td class=\"l\">";
    for (const ParameterEstimate& p : v.params)
    {
      h << esc(p.name) << " = " << significantText(p.value, 4) << " &plusmn; " << significantText(p.std_error, 2) << " "
        << esc(p.unit);
      if (std::isfinite(p.model_form_std_error))
        h << " (of which model form &plusmn; " << significantText(p.model_form_std_error, 2) << ", from the calibration)";
      h << "<br>";
    }
    if (v.failed) h << "failed: " << esc(v.failure);
    if (v.inert) h << "not fitted: the cost does not change anywhere in its range";
    if (!v.blind_flights.empty()) {
      h << "cannot act on";
      for (std::size_t k : v.blind_flights) h << " " << esc(r.flight_names.at(k));
      h << " (held out, no other flight can confirm it)";
    }
    h << "</td><td>" << cost(v.cost_before) << "</td><td>" << significantText(v.cost_after, 4, v.cost_before) << "</td><td>"
      << pct(v.cost_reduction_pct) << "</td><td>" << pct(v.held_out_reduction_pct) << "</td><td>";
    if (both) h << pct(v.second_view_held_out_pct) << "</td><td>" << pct(v.combined_held_out_pct) << "</td><td>";
    h << pct(v.score) << "</td>";
    if (calibrated) h << "<td>" << significantText(v.null_probability_any, 2) << "</td>";
    h << "<td>" << (v.significant ? "yes" : "no") << "</td></tr>";
  }
  h << "</table>";
  if (r.verdict == Verdict::kEffectFound) {
    const CandidateVerdict& v = r.ranking.front();
    h << "<h3>Leader: " << esc(v.candidate.label) << "</h3><p>" << esc(v.candidate.description) << "</p><ul>";
    h << "<li>acts from t = " << fixedText(v.acts.t_start_s, 1) << " to " << fixedText(v.acts.t_end_s, 1)
      << " s since vehicle release, in stage(s)";
    for (int s : v.acts.stages) h << " " << s;
    h << ", at parafoil alpha " << fixedText(v.acts.alpha_lo_deg, 1) << " to " << fixedText(v.acts.alpha_hi_deg, 1)
      << " deg</li>";
    h << "<li>channels it changes most:";
    for (std::size_t i = 0; i < v.acts.channels.size() && i < 4; ++i) {
      const std::optional<Channel> c = channelByName(v.acts.channels[i]);
      h << (i ? ", " : " ") << esc(c ? channelInfo(*c).label : v.acts.channels[i]);
    }
    h << "</li><li>confounded with table coefficients:";
    for (const auto& [entry, corr] : v.confounded) h << " " << esc(entry) << " (|corr| " << fixedText(corr, 2) << ")";
    if (v.confounded.empty()) h << " none";
    h << "</li>";
    // The held-out fits' values: flights that disagree say how far the estimate rests on one of them.
    for (const CandidateVerdict::HeldOutEstimate& e : v.held_out_estimates) {
      h << "<li>fitted on";
      for (std::size_t k : e.trained_on) h << " " << esc(r.flight_names.at(k));
      h << (flights.size() >= 2 ? " only:" : " (alternate windows):");
      for (std::size_t i = 0; i < e.values.size() && i < v.params.size(); ++i)
        h << (i ? ", " : " ") << esc(v.params[i].name) << " = " << significantText(e.values[i], 4);
      h << "</li>";
    }
    if (v.restarted_from_held_out) h << "<li>restarted from a held-out fit's values, the joint fit ended lower</li>";
    h << "</ul><p>The overlay <code>overlay.yaml</code> adds it with these parameters.</p>";
  }
  h << "<h3>Residual signature of the round's base model</h3><table><tr><th class=\"l\">where</th><th>cost</th></tr>";
  for (const auto* group : {&r.channel_cost, &r.stage_cost, &r.alpha_bin_cost})
    for (std::size_t i = 0; i < group->size() && i < 6; ++i) {
      const std::optional<Channel> c = channelByName((*group)[i].first);
      h << "<tr><td class=\"l\">" << esc(c ? channelInfo(*c).label : (*group)[i].first) << "</td><td>"
        << cost((*group)[i].second) << "</td></tr>";
    }
  h << "</table>";
}
}  // namespace

std::string candidateChartFile(std::size_t round) { return "plots/candidates_round" + std::to_string(round) + ".png"; }

std::string diagnosisHtml(const DiagnosisRounds& rounds, const DiagnosisOptions& options, const std::string& compare_link,
                          const std::string& found_plots_html, bool candidate_charts) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>pds_diagnose: which physical effect is missing?</title><style>"
       "body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}table{border-collapse:collapse}"
       "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}"
       "td.l,th.l{text-align:left}.sig{background:#dfd}.verdict{font-size:1.3em;padding:.5em;background:#eef}"
       ".worse{background:#fdd}.costs{background:#fbf8ee;border-left:4px solid #b08a2e;padding:0.4em 1em;"
       "font-size:0.92em}img{max-width:100%}</style></head><body><h1>Which physical effect is missing?</h1>";
  h << "<p class=\"verdict\">Found: <b>";
  if (rounds.found.empty()) h << "nothing";
  for (std::size_t k = 0; k < rounds.found.size(); ++k) h << (k ? ", then " : "") << esc(rounds.found[k].candidate.label);
  h << "</b> in " << rounds.rounds.size() << " round(s); the last round's verdict: <b>" << rounds.last().verdict << "</b> ("
    << (rounds.stop == RoundsStop::kRoundLimit ? "stopped at the round limit" : "nothing significant remains") << ").</p>";
  h << "<p>";
  if (!compare_link.empty())
    h << "<a href=\"" << compare_link << "\">Model against flight, before and after adding everything found</a> "
         "(channels, stages, coefficients). ";
  h << "<a href=\"index.html\">Every page of this run</a>; every number is in <code>diagnosis.json</code>.</p>";
  if (rounds.witness) {
    const DiagnosisResult& w = *rounds.witness;
    h << "<p>A second view of round 1 (the " << w.domain << " domain"
      << (rounds.last().combined_with ? "; every round's verdict combines its held-out gains with this one's"
                                      : ", uncalibrated; it decides nothing")
      << ") ranks first:";
    for (std::size_t i = 0; i < w.ranking.size() && i < 3; ++i)
      h << (i ? ", " : " ") << esc(w.ranking[i].candidate.label) << " (held out " << pct(w.ranking[i].held_out_reduction_pct)
        << " %)";
    h << ". It " << (rounds.witnessAgrees() ? "agrees" : "<b>disagrees</b>") << " with round 1's leader.</p>";
  }
  costDefinitions(h, rounds, options);
  // The error round by round: each flight's free-simulation cost and trim.
  h << "<h2>The error, round by round</h2><p>Each flight's trajectory cost (its free simulation against the record) "
       "and where that simulation settles (parafoil alpha over its last " << dynamics::kSettlingWindow_s << " s), with "
       "the model as given, then after adding each round's leader. Red: the error rose; bold: the simulation settles in "
       "the other trim than the flight.</p><table><tr><th class=\"l\">flight</th><th>the flight settles</th>"
       "<th>model as given</th>";
  for (const CandidateVerdict& v : rounds.found) h << "<th>+ " << esc(v.candidate.label) << "</th>";
  if (rounds.trimRefitKept()) h << "<th>table refitted with it</th>";
  h << "</tr>";
  const std::vector<const std::vector<DiagnosisFlight>*> models = rounds.flightsByModel();
  std::vector<double> totals(models.size(), 0.0);
  for (std::size_t i = 0; i < models.front()->size(); ++i) {
    const DiagnosisFlight& flight = (*models.front())[i];
    h << "<tr><td class=\"l\">" << esc(flight.target.name) << "</td><td>" << trimText(flight.flight_trim) << "</td>";
    double prev = flight.cost_before;
    for (std::size_t k = 0; k < models.size(); ++k) {
      const DiagnosisFlight& m = (*models[k])[i];
      const bool other_basin = !m.inOwnTrim();
      h << "<td" << (k > 0 && m.cost_before > prev ? " class=\"worse\"" : "") << ">" << (other_basin ? "<b>" : "")
        << cost(m.cost_before) << "<br><small>" << trimText(m.model_trim) << "</small>" << (other_basin ? "</b>" : "") << "</td>";
      prev = m.cost_before;
      totals[k] += m.cost_before;
    }
    h << "</tr>";
  }
  h << "<tr><td class=\"l\">sum over the flights</td><td></td>";
  for (double t : totals) h << "<td><b>" << cost(t) << "</b></td>";
  h << "</tr></table>";
  if (!rounds.basin_changes.empty()) {
    h << "<h3>Changes of trim basin</h3><ul>";
    for (const BasinChange& c : rounds.basin_changes)
      h << "<li>Round " << c.round << ": adding " << esc(c.leader) << " moves the simulated drop of "
        << esc((*models.front())[c.flight].target.name) << " from the " << trimText(c.before) << " to the "
        << trimText(c.after) << "; the flight itself settles at the " << trimText(c.flight_trim)
        << (c.intoFlightTrim() ? " (the effect brings it to its trim)."
                               : ": <b>the model's trim boundary is in the way</b> (the effect mends other flights and "
                                 "sends this one to the other basin).")
        << "</li>";
    h << "</ul>";
  }
  const std::vector<std::size_t> outside = rounds.outsideOwnTrim();
  if (!outside.empty()) {
    h << "<h3>Still outside their own trim</h3><ul>";
    for (std::size_t i : outside) {
      const DiagnosisFlight &given = (*models.front())[i], &last = (*models.back())[i];
      h << "<li>" << esc(given.target.name) << ": the flight settles at the " << trimText(given.flight_trim)
        << "; its simulated drop with everything found at the " << trimText(last.model_trim)
        << (given.inOwnTrim() ? " (a found effect moved it there: see the changes of trim basin)"
                              : " (the model as given already flew it there, at the " + trimText(given.model_trim) +
                                    ", and nothing found moves it back)")
        << ": <b>a finding about the model's trim boundary</b>.</li>";
    }
    h << "</ul>";
  }
  if (rounds.trim_refit) trimRefitHtml(h, *rounds.trim_refit, *models.front());
  if (!found_plots_html.empty())
    h << "<h3>Before and after adding everything found, in the channels the first leader changes most</h3>\n" << found_plots_html;
  for (std::size_t k = 0; k < rounds.rounds.size(); ++k) {
    h << "<h2>Round " << k + 1 << "</h2>";
    roundHtml(h, rounds.rounds[k].result, rounds.rounds[k].flights, candidate_charts ? candidateChartFile(k + 1) : "");
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace pds::analysis
