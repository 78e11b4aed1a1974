// Which physical effect is the model missing? For each candidate effect (effect_candidates.hpp),
// fit its parameters to all flights together, judge it by the error it removes on data it was not
// fitted to (leave one flight out; with a single flight, alternate 10 s windows), penalise its
// parameters, and give a verdict: an effect found, no missing effect (the residual is at the noise
// level), or unexplained (with the residual's signature).
#pragma once

#include <functional>
#include <iosfwd>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/diagnosis_kinds.hpp"
#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/identification/effect_candidates.hpp"
#include "pds_analysis/numerics/levenberg_marquardt.hpp"
#include "pds_analysis/identification/null_calibration.hpp"
#include "pds_analysis/identification/residual_view.hpp"
#include "pds_analysis/comparison/segmented_track.hpp"

namespace pds::analysis {

// The comparison the diagnosis scores with: the defaults, but Vh kept where the wind estimate is
// unreliable (a wrong wind estimate is one of the candidate effects).
CompareOptions diagnosisCompareOptions();

struct DiagnosisOptions {
  DiagnosisDomain domain = DiagnosisDomain::kTrajectory;
  CompareOptions compare = diagnosisCompareOptions();
  // Refit the aero table jointly: first the table alone (the base every candidate is judged
  // against), then each candidate's parameters with the table (pds_fit's lm, sensitivities for
  // the table's columns). Entries: every visited one (or `refit_coefficients`), prior -+
  // max(refit_relative |prior|, refit_absolute_min).
  bool refit_aero = false;
  std::vector<std::string> refit_coefficients;
  double refit_relative = 0.3, refit_absolute_min = 0.05;
  // The table entries and bounds of the refits instead of the three above (pds_fit's bounds, whose
  // `effects` are ignored here); unset: those.
  std::optional<FitBounds> refit_bounds;
  int threads = 0;                       // 0: all cores
  double parameter_penalty_pct = 2.0;    // subtracted from the held-out reduction per fitted parameter
  // The verdict. With a calibration (of this domain): a candidate is significant when a held-out gain
  // as large appears on a null pair with probability <= false_alarm_rate (null_calibration.hpp).
  // Without one (stated in the explanation): the fixed thresholds below, set on pds_sim's own flights.
  std::optional<NullCalibration> calibration;
  double false_alarm_rate = 0.05;
  double significance_z = 3.0;           // a presence parameter at least this many std errors from its null
  double min_held_out_reduction_pct = 20.0;
  double noise_factor = 2.0;             // cost below noise_factor x the noise floor: nothing to explain
  double window_s = 10.0;                // held-out windows for a single flight
  double segment_window_s = 8.0;         // kSegmented: each restart runs this long
  // A second view. With a calibration that measured it (NullCalibration::second_view) it is part
  // of every verdict (combinesViews): each candidate is judged by the two views' combined held-out
  // gain. Otherwise it sees round 1 only (diagnoseInRounds), uncalibrated: its leader is reported
  // beside the deciding view's, and a disagreement is said; it decides nothing.
  std::optional<DiagnosisDomain> witness;
  // Locate a found leader and measure its confounding with the table (off for a second view, whose
  // leader is not reported).
  bool locate_leader = true;
  std::vector<std::string> only_effects; // empty: every registered effect
  std::vector<EffectCandidate> candidates;  // non-empty: judge these instead (pds_fit --judge: its bounds' effects)
  // diagnoseInRounds: when everything found sends a flight out of the trim the model as given
  // reached, refit the table with it held (trim_refit.hpp); false: report the basin change only.
  bool refit_on_trim_flip = true;
  LmOptions lm;
  std::function<void(const std::string&)> progress;
};

// A flight prepared once: its target, its scenario, and where each entry of its residual vector sits.
struct DiagnosisFlight {
  FlightTarget target;
  dynamics::Scenario scenario;
  std::vector<std::string> notes;
  ResidualLayout layout;
  double cost_before = 0.0;
  double noise_cost = 0.0;  // the cost a perfect model would have against this flight's noise
  // Where each settles: the flight itself (its reduced parafoil alpha) and the free simulation of
  // `scenario` (the model the cost_before is of), both over their last kSettlingWindow_s.
  dynamics::TrimOutcome flight_trim, model_trim;
  // The free simulation settles in the flight's own trim (the same side of trim_split_alpha).
  bool inOwnTrim() const { return model_trim.high_trim == flight_trim.high_trim; }
  std::array<double, kChannelCount> noise_channel_rms{};  // SI, per channel
  // > 0: residuals from the segmented track with windows this long (cost_before is then that view's),
  // restarted with these hidden relative pitches (the model under judgement's, held for its candidates).
  double segment_window_s = 0.0;
  std::vector<double> segment_rel_pitch_rad;
  OutputErrorFlight outputError() const;  // refers to this flight: valid while it lives
};

DiagnosisFlight prepareDiagnosisFlight(const dynamics::Scenario& base, replay::DropRecord record, const CompareOptions& o);
// The same flight against another model (base + what a diagnosis round found): its scenario,
// cost_before and model_trim anew; the reduction, residual layout, noise floor and the flight's
// own trim do not depend on the model.
DiagnosisFlight rebaseDiagnosisFlight(DiagnosisFlight flight, const dynamics::Scenario& base, const CompareOptions& o);
// The flights as pds_fit's (each with its scenario), and the table entries a refit moves: every one,
// prior -+ max(refit_relative |prior|, refit_absolute_min), or only `refit_coefficients`.
std::vector<FitFlight> fitFlightsOf(const std::vector<DiagnosisFlight>& flights);
FitBounds refitBounds(const aero::AeroTable& table, const DiagnosisOptions& opt);
// pds_fit's options for the diagnosis' table refits: its comparison and LM settings, `threads`
// workers, one LM start (set `starts` for more).
AeroFitOptions refitOptions(const DiagnosisOptions& opt, int threads);

struct ParameterEstimate {
  std::string name, unit;
  double value, std_error, null_value;
  bool at_bound;
  double z;  // |value - null| / std_error (presence parameters only; else NaN)
  // The part of std_error from the state the runs start from (start_state_error.hpp); NaN where
  // not measured (the table refitted jointly, or a perturbed start that does not run).
  double start_state_std_error = NAN;
  // The part from model-form error, with a calibration that measured it (modelFormVariance): how far
  // this presence parameter's estimate moves on the null pairs with no effect present. NaN: none.
  double model_form_std_error = NAN;
};

struct WhereItActs {
  double t_start_s = 0.0, t_end_s = 0.0;  // record time (s since vehicle release)
  std::vector<int> stages;                // 1-based
  double alpha_lo_deg = 0.0, alpha_hi_deg = 0.0;
  std::vector<std::string> channels;      // most changed first
};

struct CandidateVerdict {
  EffectCandidate candidate;
  std::vector<ParameterEstimate> params;
  double cost_before = 0.0, cost_after = 0.0;
  double cost_reduction_pct = 0.0;
  double held_out_reduction_pct = 0.0;
  double score = 0.0;
  bool significant = false;
  // With a calibration: the probability of a held-out gain this large with no effect present, for
  // this candidate and for the largest of any candidate on a null pair (what the verdict uses).
  double null_probability = NAN, null_probability_any = NAN;
  // With views combined (combinesViews): the second view's held-out gain for the same candidate
  // and the combined gain (combinedHeldOut) that score, probabilities and verdict then read.
  double second_view_held_out_pct = NAN, combined_held_out_pct = NAN;
  bool failed = false;
  std::string failure;
  bool inert = false;  // the candidate does not change the cost anywhere in its range: not fitted
  // The flights (indices) whose cost it leaves as it is over its whole range, the others' not
  // (two flights or more): held out, they cannot confirm what it does on the others.
  std::vector<std::size_t> blind_flights;
  long simulations = 0;
  long diverged_evaluations = 0;  // parameter sets where the model diverged: counted as infinite cost
  std::vector<double> lm_cost_history;
  // Each held-out fit's estimate (the effect's parameters) and the flights it was fitted on (one
  // flight: each half of its alternate windows); a training part the candidate cannot act on has none.
  struct HeldOutEstimate {
    std::vector<std::size_t> trained_on;
    std::vector<double> values;
  };
  std::vector<HeldOutEstimate> held_out_estimates;
  bool restarted_from_held_out = false;  // restarted from one of them, the joint fit ended lower
  bool aero_refitted = false;  // fitted jointly with the table (--refit-aero): `table` is that table
  aero::AeroTable table;
  WhereItActs acts;                                         // leader only
  std::vector<std::pair<std::string, double>> confounded;   // leader only: table entry, |correlation|
};

// --refit-aero's first step: the table refitted alone, the base the candidates are judged against.
struct AeroRefit {
  bool done = false;
  double cost_prior_table = 0.0, cost_refitted = 0.0;
  std::vector<std::string> coefficients;  // the refitted entries
  aero::AeroTable table;
  long simulations = 0;
};

struct DiagnosisResult {
  DiagnosisDomain domain = DiagnosisDomain::kTrajectory;  // the options'
  Verdict verdict = Verdict::kUnexplained;
  std::string explanation;
  AeroRefit aero_refit;
  double cost_before = 0.0;
  double noise_cost = 0.0;
  // Equation error: what the view leaves on the model's own simulated drops of these flights (its
  // quasi-steady, point-mass approximations); the verdict compares the cost above it with the noise.
  double view_floor_cost = 0.0;
  std::vector<double> flight_cost_before;
  std::vector<std::string> flight_names;  // in the flights' order (what blind_flights indexes)
  std::vector<CandidateVerdict> ranking;  // best first
  // The second view this verdict combined with (combinesViews), and its cost before.
  std::optional<DiagnosisDomain> combined_with;
  double second_view_cost_before = NAN;
  // The residual's signature (always filled): cost per channel, per stage, per alpha bin.
  std::vector<std::pair<std::string, double>> channel_cost, stage_cost, alpha_bin_cost;
  long simulations = 0;
  double wall_s = 0.0;  // run metadata: printed by pds_diagnose, not written into its outputs
};

// With a calibration: throws pds::InputError (naming the calibration file and key) unless it was
// measured in the options' domain (and, segmented, with their window).
void requireCalibrationFits(const DiagnosisOptions& options);

// With views combined (combinesViews): the second view is judged too (on `flights`, its own
// uncalibrated result into *second_view when given) and the verdict is the combined one.
DiagnosisResult diagnose(const std::vector<DiagnosisFlight>& flights, const DiagnosisOptions& options,
                         DiagnosisResult* second_view = nullptr);
// The equation-error diagnosis (diagnose() with domain kEquationError); equation_error_diagnosis.cpp.
DiagnosisResult diagnoseEquationError(const std::vector<DiagnosisFlight>& flights, const DiagnosisOptions& options);

// The candidate's fitted parameter values, and its scenario entry with them (what overlay.yaml adds).
std::vector<double> fittedValues(const CandidateVerdict& v);
dynamics::EffectSpec fittedSpec(const CandidateVerdict& v);

// The candidate judge's last step (candidate_judge.hpp). The jackknife spread of the held-out
// estimates and (with a calibration that measured it) the model-form part added to the standard
// errors, then the score and significance of `v` (its params, held-out estimates and reduction
// filled in).
void scoreCandidate(CandidateVerdict& v, const DiagnosisOptions& options);
void rankCandidates(std::vector<CandidateVerdict>& ranking);  // best first, failed last
// Every candidate judged (in parallel, opt.threads, with a progress line each), then ranked.
// `work` (optional, one per candidate): how long each takes, relatively; the longest are started
// first so no thread waits at the end on a long one (the verdicts do not depend on the order).
std::vector<CandidateVerdict> judgeCandidates(const std::vector<EffectCandidate>& candidates, const DiagnosisOptions& opt,
                                              const std::function<CandidateVerdict(const EffectCandidate&)>& judge_one,
                                              const std::vector<double>& work = {});
// The segmented windows each candidate may act in over the flights (at its starting values): what
// judging it costs there, where the others are taken from the model as given.
std::vector<double> segmentedWork(const std::vector<EffectCandidate>& candidates, const std::vector<DiagnosisFlight>& flights,
                                  const CompareOptions& o);
// The residual's signature: cost summed by channel, stage (0-based, -1 before stage 1) and 10 deg
// alpha bin, into the result's channel_cost, stage_cost and alpha_bin_cost (largest first).
struct SignatureTally {
  std::map<std::string, double> by_channel, by_stage, by_alpha;
  void add(const std::string& channel, int stage, double alpha_rad, double cost);
  void into(DiagnosisResult& result) const;
};
// verdict and explanation from the ranking, costs and noise floor.
void concludeDiagnosis(DiagnosisResult& result, const DiagnosisOptions& options);

// The flights scored in the segmented view (opt.segment_window_s): their hidden restart pitches
// estimated and their cost_before anew, in that view. Throws when the base model diverges in a window.
std::vector<DiagnosisFlight> inSegmentedView(const std::vector<DiagnosisFlight>& given, const DiagnosisOptions& opt);

// The residual vector of one flight with extra effects (false when the simulation diverged), its
// runs started from the record's state plus `offset` (if given).
bool flightResiduals(const DiagnosisFlight& f, const std::vector<dynamics::EffectSpec>& extra, const CompareOptions& o,
                     std::vector<double>& r, const aero::AeroTable* table = nullptr,
                     const StartStateOffset* offset = nullptr);

}  // namespace pds::analysis
