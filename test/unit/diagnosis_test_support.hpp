// Synthetic flights with hidden effects for the diagnosis tests: the two deployment variants
// simulated with the hidden effects, sensor noise on, as drop records in memory.
#pragma once

#include <string>
#include <vector>

#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_analysis/identification/effect_candidates.hpp"
#include "pds_analysis/comparison/sensor_noise.hpp"
#include "pds_analysis/comparison/simulated_record.hpp"

namespace pds::test {

// Seconds of flight kept: the effects under test act within the first 25 s.
inline constexpr double kTestFlight_s = 60.0;

inline dynamics::Scenario configScenario(const std::string& name) {
  dynamics::Scenario s = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/" + name);
  s.duration_s = kTestFlight_s;
  return s;
}

inline replay::DropRecord syntheticFlight(dynamics::Scenario truth, const std::vector<dynamics::EffectSpec>& hidden,
                                          std::uint64_t seed) {
  truth.effects.insert(truth.effects.end(), hidden.begin(), hidden.end());
  const dynamics::SimulationResult r = dynamics::Simulator(truth).run();
  replay::DropRecord rec = analysis::recordFromSimulation(truth, r);
  analysis::addSensorNoise(rec, analysis::SensorNoise{}, seed);
  return rec;
}

// Both trims: the P3D5-like drop (low) and the P3D3-like one (high).
inline const std::vector<std::string> kBothTrims = {"p3d5_like.yaml", "p3d3_like_pitch.yaml"};

// The variants with the same hidden effects, each with its own noise, prepared for the diagnosis
// against `base`.
inline std::vector<analysis::DiagnosisFlight> hiddenEffectFlights(const std::vector<dynamics::EffectSpec>& hidden,
                                                                  const dynamics::Scenario& base,
                                                                  const analysis::CompareOptions& o,
                                                                  const std::vector<std::string>& variants = kBothTrims) {
  std::vector<analysis::DiagnosisFlight> out;
  std::uint64_t seed = 100;
  for (const std::string& v : variants)
    out.push_back(analysis::prepareDiagnosisFlight(base, syntheticFlight(configScenario(v), hidden, seed++), o));
  return out;
}

inline dynamics::EffectSpec effect(const std::string& id, std::vector<std::pair<std::string, double>> params) {
  return {id, std::move(params)};
}

// The one candidate of a five-stage model with this label (e.g. "stage_drag_spike(stage=2)"), as
// DiagnosisOptions::candidates; empty when there is none.
inline std::vector<analysis::EffectCandidate> onlyCandidate(const std::string& effect, const std::string& label) {
  for (const analysis::EffectCandidate& c : analysis::enumerateCandidates(5, {effect}, {}))
    if (c.label == label) return {c};
  return {};
}

inline double estimateOf(const analysis::CandidateVerdict& v, const std::string& name) {
  for (const auto& p : v.params)
    if (p.name == name) return p.value;
  return NAN;
}

inline double stdErrorOf(const analysis::CandidateVerdict& v, const std::string& name) {
  for (const auto& p : v.params)
    if (p.name == name) return p.std_error;
  return NAN;
}

}  // namespace pds::test
