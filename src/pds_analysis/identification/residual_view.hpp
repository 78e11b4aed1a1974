// How the identification sees flights: per flight, the model's weighted residual vector against it,
// and where each entry sits (time, stage, channel, alpha). Two views implement it: output error
// (TrajectoryView: the free simulation, or restarts from the record in segments) and equation error
// (EquationErrorView: the model evaluated along the measured flight). Fits (fit_problem.hpp) and
// the candidate judge (candidate_judge.hpp) run on either.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/comparison/equation_error.hpp"
#include "pds_analysis/comparison/segmented_track.hpp"

namespace pds::analysis {

struct ResidualLayout {
  std::vector<std::string> channel_names;  // what `channel` indexes
  // Per residual entry:
  std::vector<double> t_rel_s;        // since deployment start (the held-out windows)
  std::vector<double> time_s;         // record time
  std::vector<int> stage;             // 0-based, -1 before stage 1
  std::vector<int> channel;
  std::vector<double> alpha_rad;      // the flight's parafoil alpha there (NaN where unknown)
  std::vector<std::size_t> sample;    // the record sample
  std::size_t size() const { return t_rel_s.size(); }
};

// The entries weightedResiduals() writes for this flight and comparison, in its order.
ResidualLayout outputErrorLayout(const FlightTarget& target, const CompareOptions& o);

class ResidualView {
 public:
  virtual ~ResidualView() = default;
  virtual std::size_t flightCount() const = 0;
  virtual const ResidualLayout& layout(std::size_t k) const = 0;
  // The model's table (every flight's).
  virtual const aero::AeroTable& table() const = 0;
  // Flight k's residuals with `extra` effects added to the model and `table` in place of its own
  // (null: its own); false where the model cannot be evaluated (it diverged).
  virtual bool residuals(std::size_t k, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                         std::vector<double>& r) const = 0;
  // Simulations one evaluation of one flight runs (0: the model is evaluated along the record).
  virtual long simulationsPerEvaluation() const = 0;
  // An effect parameter's finite-difference step, as a fraction of its bounds' span.
  virtual double effectStepOfSpan() const = 0;
};

// One flight as output error sees it: its target, the model's scenario for it, the layout of its
// residuals, and (segment_window_s > 0) the segmented track's windows and hidden relative pitches.
struct OutputErrorFlight {
  const FlightTarget* target = nullptr;
  const dynamics::Scenario* scenario = nullptr;
  const ResidualLayout* layout = nullptr;
  double segment_window_s = 0.0;
  const std::vector<double>* segment_rel_pitch_rad = nullptr;
};

// The windows of a segmented flight (with its hidden restart pitches).
SegmentWindows segmentWindowsOf(const OutputErrorFlight& f);

// The flight's residuals with `extra` effects, `table` (null: the scenario's) and every run started
// from the record's state plus `offset` (null: none); false when a simulation diverged.
// `segmented_base` (segmented flights): the flight's segmented track of the model as given. With
// no table and no offset, the windows `extra` cannot act in are taken from it (SegmentReuse);
// `windows_needed` (index: segmentStarts): the windows marked 0 are taken from it as well, although
// they are not their run, for a caller that reads none of their entries.
bool outputErrorResiduals(const OutputErrorFlight& f, const std::vector<dynamics::EffectSpec>& extra, const CompareOptions& o,
                          std::vector<double>& r, const aero::AeroTable* table = nullptr,
                          const StartStateOffset* offset = nullptr, const ModelTrack* segmented_base = nullptr,
                          const std::vector<char>* windows_needed = nullptr);

class TrajectoryView : public ResidualView {
 public:
  TrajectoryView(std::vector<OutputErrorFlight> flights, const CompareOptions& o);
  std::size_t flightCount() const override { return flights_.size(); }
  const ResidualLayout& layout(std::size_t k) const override { return *flights_[k].layout; }
  const aero::AeroTable& table() const override { return flights_.front().scenario->aero; }
  bool residuals(std::size_t k, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                 std::vector<double>& r) const override;
  long simulationsPerEvaluation() const override { return 1; }
  double effectStepOfSpan() const override { return 1e-3; }
  // Flight k's segmented track of the model as given (null: a free flight, or it diverged).
  const ModelTrack* segmentedBase(std::size_t k) const { return segmented_base_[k].get(); }

 private:
  std::vector<OutputErrorFlight> flights_;
  CompareOptions o_;
  // Segmented flights: the track of the model as given, whose windows an effect cannot act in are
  // reused by every evaluation with that effect (null: free flights, or the base diverged).
  std::vector<std::shared_ptr<const ModelTrack>> segmented_base_;
};

// The equation-error view (equation_error.hpp) of flights whose base effects are the scenario's.
class EquationErrorView : public ResidualView {
 public:
  EquationErrorView(const std::vector<EquationErrorFlight>& flights, const aero::AeroTable& table);
  std::size_t flightCount() const override { return flights_->size(); }
  const ResidualLayout& layout(std::size_t k) const override { return layouts_[k]; }
  const aero::AeroTable& table() const override { return table_; }
  bool residuals(std::size_t k, const std::vector<dynamics::EffectSpec>& extra, const aero::AeroTable* table,
                 std::vector<double>& r) const override;
  long simulationsPerEvaluation() const override { return 0; }
  // A window edge must cross samples to change anything.
  double effectStepOfSpan() const override { return 1e-2; }

 private:
  const std::vector<EquationErrorFlight>* flights_;
  aero::AeroTable table_;
  std::vector<dynamics::EffectList> base_effects_;
  std::vector<ResidualLayout> layouts_;
};

}  // namespace pds::analysis
