// The one judge of candidate effects, for every residual view (residual_view.hpp): a start scan,
// the joint fit, the held-out fits (the error it removes on data it was not fitted to), the
// standard errors and score; then, for the leader, where it acts and how it is confounded with the
// table; and the base model's residual signature. pds_diagnose's domains differ only in the view
// and in what they refit beside the candidate.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/identification/fit_problem.hpp"

namespace pds::analysis {

// With two flights or more each flight is left out in turn; with one, alternate windows of
// `window_s` (fit on one set, score on the other, both ways). Masks: empty, every entry.
struct HeldOutSplit {
  std::vector<std::size_t> train, test;
  std::vector<std::vector<char>> train_masks, test_masks;
  double base_cost = 0.0;  // the base model's on the test part (the nuisance table refitted there alone)
  double train_base_cost = 0.0;  // the base model's on the training part (the nuisance table at its priors)
  // With pds_fit's joint fits (--refit-aero) and whole flights held out: the base's table refitted
  // on the training flights alone, from the prior. Both base costs are taken with it.
  std::optional<aero::AeroTable> train_table;
};

// A candidate's parameters fitted with the table by pds_fit's engine: its result in LmResult's
// terms (x: the effect's parameters only; evaluations: simulations), the table, and each table
// entry's largest |correlation| with the effect's parameters.
struct TableJointFit {
  LmResult fit;
  aero::AeroTable table;
  std::vector<std::pair<std::string, double>> confounded;
};

struct JudgeSetup {
  const ResidualView* view = nullptr;
  double cost_before = 0.0;  // the base model's over every flight
  // Table entries refitted with every candidate, a nuisance of the view (with priors; empty: the
  // table held). The held-out score refits them on the test part alone.
  std::vector<TableParameter> nuisance_table;
  std::vector<HeldOutSplit> splits;  // heldOutSplits()
  // Optional, replacing the joint fits (in sample, and held out on the splits with a train_table):
  // the candidate fitted with the table on some of the view's flights, from `start` and the table
  // `from`.
  std::function<TableJointFit(const EffectCandidate&, const std::vector<double>& start, const std::vector<std::size_t>& flights,
                              const aero::AeroTable& from)>
      joint_fit;
  // Optional: the variance the runs' start state adds to each fitted parameter, at the fit.
  std::function<std::vector<double>(const dynamics::EffectSpec& fitted, const LmResult& fit, long& simulations)>
      start_state_variance;
};

// A split's train_table, from its parts (nullopt: the view's table).
using TrainingTable = std::function<std::optional<aero::AeroTable>(const HeldOutSplit&)>;

// The splits, each with its training table (`training_table`, if given) and its base costs taken
// with it (LM on the nuisance entries where there are any).
std::vector<HeldOutSplit> heldOutSplits(const ResidualView& view, double window_s,
                                        const std::vector<TableParameter>& nuisance_table, const DiagnosisOptions& opt,
                                        const TrainingTable& training_table = {});
// The base model's cost on some flights (and masks): the nuisance entries refitted there, if any;
// the refitted table into `fitted` (if given).
double nuisanceBaseCost(const FitProblem& base, const DiagnosisOptions& opt, aero::AeroTable* fitted = nullptr);

CandidateVerdict judgeCandidate(const JudgeSetup& setup, const EffectCandidate& candidate, const DiagnosisOptions& opt);

// Where the leader changes the residuals: the samples whose change exceeds 5 % of the flight's
// largest, their time, stages and alpha, and the channels it moves most. `table`: the model's (null:
// the view's).
WhereItActs whereItActs(const ResidualView& view, const CandidateVerdict& leader, const aero::AeroTable* table);
// |correlation| of the leader's Jacobian columns with each table entry's (the five largest).
std::vector<std::pair<std::string, double>> tableConfounding(const ResidualView& view, const CandidateVerdict& leader,
                                                             int threads, long& simulations);
// Sorts table-entry confounding largest first and keeps the five largest (what a verdict shows).
void keepLargestConfounding(std::vector<std::pair<std::string, double>>& confounded);
// Each table entry's largest |correlation| with the effect's parameters, the five largest, from a
// fit's covariance whose first rows are the entries `table_names` and the others the effect's
// parameters (empty when it has no such rows: a fit without a covariance).
std::vector<std::pair<std::string, double>> confoundingFromCovariance(const Eigen::MatrixXd& covariance,
                                                                      const std::vector<std::string>& table_names);
// The base model's residual signature into res (channel, stage, alpha bin), `table` as above.
void residualSignature(const ResidualView& view, const aero::AeroTable* table, DiagnosisResult& res);

}  // namespace pds::analysis
