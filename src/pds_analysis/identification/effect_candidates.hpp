// The candidate effects a diagnosis tries: every registered effect, once per value of its
// discrete parameters (stage numbers, enumerated over the flights' stages), with its continuous
// parameters to fit.
#pragma once

#include <string>
#include <vector>

#include "pds_dynamics/effect_registry.hpp"

namespace pds::analysis {

struct FittedParameter {
  std::string name;
  double start, lower, upper, null_value;
  bool tests_presence;
  std::string unit;
};

struct EffectCandidate {
  std::string effect;
  std::string label;  // e.g. "stage_lift_loss(stage=1)"
  std::string description;
  std::vector<std::pair<std::string, double>> settings;  // discrete and fixed parameters
  std::vector<FittedParameter> fitted;

  // The scenario entry for given fitted values.
  dynamics::EffectSpec spec(const std::vector<double>& values) const;
  std::vector<double> startValues() const;  // each fitted parameter's start, in order
};

// "id(name=value, ...)" of the settings shown (e.g. "stage_lift_loss(stage=1)"); "id" with none.
std::string candidateLabel(const std::string& effect, const std::vector<std::pair<std::string, double>>& shown);

// `only`: restrict to these effect ids (empty = all registered). `exclude`: effects the scenario
// already has (an id with the same settings is not tried again).
std::vector<EffectCandidate> enumerateCandidates(std::size_t stage_count, const std::vector<std::string>& only,
                                                 const std::vector<dynamics::EffectSpec>& exclude);

}  // namespace pds::analysis
