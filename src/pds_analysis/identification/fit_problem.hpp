// One least-squares problem of the identification, in any residual view (residual_view.hpp):
// pds_fit's table fits and the diagnosis' candidate fits alike. Its parameter vector is the fitted
// table entries, then the fitted effects' parameters; it runs over some of the view's flights, each
// with an optional mask of its residual entries (a masked entry counts zero); effects held at given
// values are added as they are; and it counts its flight evaluations (shared with its copies).
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/identification/effect_candidates.hpp"
#include "pds_analysis/identification/fit_effects.hpp"
#include "pds_analysis/identification/residual_view.hpp"
#include "pds_analysis/numerics/levenberg_marquardt.hpp"

namespace pds::analysis {

struct TableParameter {
  aero::TableEntry entry;
  double start = 0.0, lower = 0.0, upper = 0.0;
  double fd_step = 1e-3;
  // > 0: a Gaussian prior (mean `start`), one residual row (x - start) / prior_sigma of the fit.
  double prior_sigma = 0.0;
};

class FitProblem {
 public:
  FitProblem(const ResidualView& view, std::vector<std::size_t> flights, std::vector<const std::vector<char>*> masks = {});

  std::vector<TableParameter> table;             // fitted first
  std::vector<FittedEffect> effects;             // then their fitted parameters
  std::vector<dynamics::EffectSpec> held;        // added at their values
  const aero::AeroTable* base_table = nullptr;   // the table the entries are set in (null: the view's)

  const ResidualView& view() const { return *view_; }
  const std::vector<std::size_t>& flights() const { return flights_; }
  std::size_t tableCount() const { return table.size(); }
  std::size_t size() const;
  std::vector<std::string> names() const;
  std::vector<double> start() const;
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  // Table entries by their own step; effect parameters by the view's fraction of their span.
  std::vector<double> fdSteps() const;

  aero::AeroTable tableAt(const std::vector<double>& x) const;
  std::vector<dynamics::EffectSpec> effectsAt(const std::vector<double>& x) const;  // held, then fitted
  // Each used flight's residuals, unmasked (none where that flight diverges), on up to `threads` threads.
  std::vector<std::optional<std::vector<double>>> flightResiduals(const std::vector<double>& x, int threads = 1) const;
  // The data rows (the used flights' residuals, masked and stacked in order).
  bool residuals(const std::vector<double>& x, std::vector<double>& r, int threads = 1) const;
  double cost(const std::vector<double>& x) const;  // of the data rows; infinite where it diverges
  // For levenbergMarquardt: the data rows, then a row per table prior; finite-difference steps fdSteps().
  LmProblem lm(const std::vector<double>& x0) const;

  long evaluations() const { return *evaluations_; }  // flight evaluations, this problem's and its copies'
  long simulations() const { return evaluations() * view_->simulationsPerEvaluation(); }

 private:
  const ResidualView* view_;
  std::vector<std::size_t> flights_;
  std::vector<const std::vector<char>*> masks_;  // per used flight, or empty
  std::shared_ptr<std::atomic<long>> evaluations_;
};

// Appends a flight's residuals to `out`, an entry its mask (null: none) leaves out as zero; throws
// std::logic_error when the mask's length is not the residuals'.
void appendMasked(const std::vector<double>& r, const std::vector<char>* mask, std::vector<double>& out);

// An effect candidate's fitted parameters as pds_fit's effect (the same names, bounds and start).
FittedEffect fittedEffectOf(const EffectCandidate& c);
// And back: pds_fit's effect (a bounds file's `effects:` entry) as a candidate for the judge, its
// held settings in the label (e.g. "stage_lift_loss(stage=1)"), its bounds and start the file's.
EffectCandidate candidateOf(const FittedEffect& e);

}  // namespace pds::analysis
