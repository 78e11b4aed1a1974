// Runs a drop: the model, the stage source and the CVODE adapter, producing one snapshot per
// output period (default 50 Hz, interpolated by CVODE). The batch tool calls run(); the dynamics
// node calls start() and step() so it can publish between steps.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pds_dynamics/cvode_integrator.hpp"
#include "pds_dynamics/pds_model.hpp"
#include "pds_dynamics/stage_source.hpp"

namespace pds::dynamics {

// The drop went bad: when, in which stage, and which state.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double t_s, int stage, std::string bad_state)
      : std::runtime_error(what), t_s_(t_s), stage_(stage), bad_state_(std::move(bad_state)) {}
  double t_s() const { return t_s_; }
  int stage() const { return stage_; }
  const std::string& badState() const { return bad_state_; }

 private:
  double t_s_;
  int stage_;
  std::string bad_state_;
};

struct TrimOutcome {
  double settled_alpha_rad = 0.0;  // mean parafoil alpha over the settling window
  double alpha_spread_rad = 0.0;   // max - min over that window
  bool high_trim = false;
  double window_start_s = 0.0, window_end_s = 0.0;
};

struct SimulationSummary {
  std::vector<staging::StageEvent> stage_events;
  TrimOutcome trim;
  long rhs_evaluations = 0;
  long steps = 0;
  long aero_out_of_range_samples = 0;  // output samples whose alpha left the aero table
  long sensitivity_rhs_evaluations = 0;  // model evaluations spent on forward sensitivities (0: off)
  std::string ended_by;                // "duration" or "ground"
};

struct SimulationResult {
  std::vector<ModelSnapshot> samples;
  SimulationSummary summary;
};

// The window a run's settled trim is taken over (its last seconds).
inline constexpr double kSettlingWindow_s = 10.0;
// The settled trim over the last `window_s` of a run (parafoil alpha mean and spread).
TrimOutcome settledTrim(const std::vector<ModelSnapshot>& samples, double window_s, double split_alpha_rad);
// The same for a measured alpha series (a flight's reduction): non-finite samples are skipped; with
// none in the window the settled alpha is NaN.
TrimOutcome settledTrim(const std::vector<double>& t_s, const std::vector<double>& alpha_rad, double window_s,
                        double split_alpha_rad);

class Simulator {
 public:
  // The scenario's `effects:` are created (with `flight` bound as their flight inputs) and
  // `extra_effects` added after them.
  explicit Simulator(const Scenario& scenario, EffectList extra_effects = {},
                     std::unique_ptr<StageSource> stages = nullptr,
                     std::shared_ptr<const FlightInputs> flight = nullptr);

  // Before start(): also integrate the sensitivities of the state to the value of each entry
  // (CVODES forward sensitivities; value_scales[j] is entry j's typical magnitude). The run then
  // keeps every output sample's state and sensitivities for linearisedSamples().
  void enableTableSensitivities(std::vector<aero::TableEntry> entries, const std::vector<double>& value_scales);
  // The run's output samples as a run with entry j's value moved by h would give them to first
  // order in h: each state moved by h dx/dp_j, the outputs computed with the moved table.
  std::vector<ModelSnapshot> linearisedSamples(std::size_t j, double h) const;
  // The same into `out`, reusing its storage (one column after another of a Jacobian).
  void linearisedSamples(std::size_t j, double h, std::vector<ModelSnapshot>& out) const;

  const ModelSnapshot& start();
  bool done() const { return done_; }
  // Advances one output period; returns the new sample. Throws SimulationError.
  const ModelSnapshot& step();
  // start() then step() to the end; on_sample sees every sample as it is made.
  SimulationResult run(const std::function<void(const ModelSnapshot&)>& on_sample = {});
  // run() without keeping the samples (on_sample still sees each one): for sweeps, which need the
  // summary and their own per-sample statistics only.
  SimulationSummary runSummary(const std::function<void(const ModelSnapshot&)>& on_sample = {});

  const PdsModel& model() const { return model_; }
  const StageSource& stages() const { return *stages_; }
  const std::vector<staging::StageEvent>& stageEvents() const { return events_; }
  double time() const { return t_s_; }
  const StateVector& state() const { return x_; }
  long rhsEvaluations() const { return integrator_.rhsEvaluations(); }
  long steps() const { return integrator_.steps(); }
  long aeroOutOfRangeSamples() const { return out_of_range_samples_; }
  const std::string& endedBy() const { return ended_by_; }

 private:
  ModelSnapshot makeSnapshot();
  SimulationSummary summary(const TrimOutcome& trim) const;
  void fireDueStages(double t_s, double q_pa);
  void checkHealth(const ModelSnapshot& s) const;
  [[noreturn]] void failIntegration(const IntegrationError& e) const;
  void sensitivityRhs(double t, const double* x, const double* xdot, int j, const double* s_j, double* sdot_j);
  void keepSensitivitySample();

  PdsModel model_;
  std::unique_ptr<StageSource> stages_;
  CvodeIntegrator integrator_;
  StateVector x_;
  double t_s_ = 0.0;
  long k_ = 0;
  long n_outputs_ = 0;
  bool done_ = false;
  std::string ended_by_;
  long out_of_range_samples_ = 0;
  ModelSnapshot last_;
  std::vector<staging::StageEvent> events_;
  // Forward sensitivities (empty: off).
  std::vector<aero::TableEntry> sens_entries_;
  std::vector<double> sens_scales_;
  long sens_rhs_evaluations_ = 0;
  std::vector<double> sample_t_s_;
  std::vector<StateVector> sample_states_;
  std::vector<double> sample_sens_;  // sample k's sensitivities at [k * ns * n + j * n + i], n = model_.stateSize()
};

}  // namespace pds::dynamics
