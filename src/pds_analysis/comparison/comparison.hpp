// Model against measurement, the fast path: a flight reduced ONCE into a FlightTarget, a model run
// put on the flight's sample times (ModelTrack), and the weighted residual vector and cost the
// study's optimizer minimised ("a cost or error function ... based on the magnitude of difference
// between the simulation results and flight data. Certain critical factors were given more weight
// than others such as pitch, V_z, and V_h"). No file I/O here.
//
// Cost (dimensionless):  cost = sum_c w_c * mean_t ((model_c(t) - flight_c(t)) / scale_c)^2
// over the samples t where both sides are finite and the flight sample is usable for channel c
// (Vh: FADS wind reliable; coefficients: S' >= coefficient_min_area_m2). Angles wrap to [-pi, pi].
// The residual vector holds r_i = sqrt(w_c / n_c) (model - flight) / scale_c, so sum r_i^2 = cost.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pds_analysis/comparison/comparison_channels.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace pds::analysis {

struct CompareOptions {
  std::array<double, kChannelCount> weight{};  // >= 0; 0 = reported, not in the cost
  std::array<double, kChannelCount> scale{};   // > 0, SI
  // The reduction, the same for flight and model.
  double smoothing_window_s = replay::kDefaultSmoothingWindow_s;
  int smoothing_order = replay::kDefaultSmoothingOrder;
  replay::ParafoilPitchSource parafoil_pitch = replay::FlightReductionOptions{}.parafoil_pitch;
  replay::WindGapPolicy wind_gaps = replay::FlightReductionOptions{}.wind_gaps;
  // C_L and C_D are force / (q S'): at the start of stage 1, S' is a few m^2 and the ratio is noise.
  double coefficient_min_area_m2 = 20.0;
  // Vh (wind corrected) skips samples where the FADS wind is flagged unreliable. The diagnosis
  // keeps them: a wrong wind estimate at high alpha is one of the effects it looks for.
  bool exclude_unreliable_wind = true;
  // Report only (the slow path).
  double alpha_bin_deg = 10.0;
  double window_s = 2.0;
  int top_windows = 5;
  double early_stage_s = 4.0;  // the coefficient view also reports the first seconds of each stage

  CompareOptions();  // the channel defaults of channelInfos()
};

// Sets one weight by channel name; throws pds::InputError (naming `source`) for an unknown name or a
// negative or non-finite value.
void setWeight(CompareOptions& o, const std::string& name, double value, const std::string& source);
// Reads `weights: {name: value, ...}` (or a bare map of name: value) from a YAML file.
void loadWeights(CompareOptions& o, const std::string& yaml_path);

replay::FlightReductionOptions reductionOptions(const replay::DropRecordMeta& meta, const CompareOptions& o);

// Why a flight sample is not compared on a channel.
struct ExclusionCounts {
  std::size_t flight_missing = 0;   // NaN in the flight's reduction
  std::size_t wind_unreliable = 0;  // Vh only
  std::size_t low_area = 0;         // C_L, C_D, CD_system only
};

// A flight, reduced once and reused for every comparison.
struct FlightTarget {
  std::string name;
  replay::DropRecord record;
  replay::FlightReduction reduction;
  double release_time_s = 0.0;   // deployment start, in record time (s since vehicle release)
  std::vector<double> t_rel_s;   // time since deployment start of each sample (the alignment's axis)
  ChannelSeries values;          // the flight's channels (SI), as reduced
  ChannelSeries compared;        // the same, NaN where the sample is excluded
  std::array<ExclusionCounts, kChannelCount> excluded;
  std::vector<int> stage;        // 0-based stage in progress, -1 before stage 1 (the flight's schedule)
  std::size_t stage_count = 0;
  // The reduced quantities effects may take as inputs (relative yaw), bound to every simulation.
  std::shared_ptr<const dynamics::FlightInputs> inputs;
};

FlightTarget prepareFlight(replay::DropRecord record, const CompareOptions& o);
// Where the flight itself settles: its reduced parafoil alpha over its last kSettlingWindow_s.
dynamics::TrimOutcome flightTrim(const FlightTarget& t, double split_alpha_rad);

// A model drop on the flight's sample times (linear interpolation in time since deployment start).
struct ModelTrack {
  std::string label;
  ChannelSeries values;  // SI, NaN where the model has no sample
  replay::DropRecord record;
  replay::FlightReduction reduction;
  std::optional<dynamics::TrimOutcome> trim;  // where the simulation settles (none for a model record)
};

ModelTrack modelTrackFromRecord(const replay::DropRecord& model_record, const FlightTarget& target,
                                const CompareOptions& o, std::string label = "model");
// Storage reused from one model run to the next by modelResiduals.
struct ResidualWorkspace {
  replay::DropRecord record;
  ModelTrack track;  // its record stays empty
  ChannelSeries own;
  std::vector<double> t_rel_s;
};
ModelTrack modelTrackFromSimulation(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result,
                                    const FlightTarget& target, const CompareOptions& o, std::string label = "model");
// Simulates `scenario` (a scenarioForRecord of the target's record) with `effects`.
ModelTrack simulateTrack(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                         const FlightTarget& target, const CompareOptions& o, std::string label = "model");

struct WeightedResiduals {
  std::vector<double> r;  // fixed layout for a target and options: channels with weight > 0, usable flight samples
  double cost = 0.0;
  std::array<double, kChannelCount> channel_nmse{};  // mean (res/scale)^2, also for weight 0 channels
  std::array<double, kChannelCount> channel_cost{};  // w_c * channel_nmse
  std::array<std::size_t, kChannelCount> n_used{};
  std::array<std::size_t, kChannelCount> n_model_missing{};  // usable flight samples where the model is NaN (r = 0)
};

// Length of weightedResiduals(...).r for this target and options, whatever the model.
std::size_t residualCount(const FlightTarget& target, const CompareOptions& o);
// Residual of one sample (model - flight), wrapped for angle channels; NaN when either is NaN.
double residual(Channel c, double model, double flight);
// Fills `out` (reusing its storage).
void weightedResiduals(const FlightTarget& target, const ModelTrack& model, const CompareOptions& o,
                       WeightedResiduals& out);
WeightedResiduals weightedResiduals(const FlightTarget& target, const ModelTrack& model, const CompareOptions& o);
// weightedResiduals(target, modelTrackFromSimulation(scenario, result, target, o), o, out) with the
// storage of `ws` (the columns of a sensitivity Jacobian, one after another).
void modelResiduals(const dynamics::Scenario& scenario, const dynamics::SimulationResult& result,
                    const FlightTarget& target, const CompareOptions& o, ResidualWorkspace& ws, WeightedResiduals& out);
// Simulate, reduce and score in one call (what a fit evaluates thousands of times).
WeightedResiduals evaluateModel(const dynamics::Scenario& scenario, const dynamics::EffectList& effects,
                                const FlightTarget& target, const CompareOptions& o);

}  // namespace pds::analysis
