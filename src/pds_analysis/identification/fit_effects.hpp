// Effect parameters fitted together with the aero table: pds_fit's bounds file (`effects:`) and
// pds_diagnose --refit-aero (each candidate with the table). An effect here has settings held at
// given values and parameters fitted within bounds, from a start.
#pragma once

#include <string>
#include <utility>
#include <vector>
#include <yaml-cpp/yaml.h>

#include "pds_common/yaml_fields.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::analysis {

struct FittedEffectParameter {
  std::string name;
  double lower = 0.0, upper = 0.0, start = 0.0;
};

struct FittedEffect {
  std::string id;
  std::vector<std::pair<std::string, double>> fixed;  // settings, held
  std::vector<FittedEffectParameter> fitted;
  // The effect with the fixed settings and `values` (one per fitted parameter, in order).
  dynamics::EffectSpec spec(const double* values) const;
};

// `effects:` of a bounds file, a list of
//   - id: stage_lift_loss
//     params: {stage: 1}                                # held at these values (optional)
//     fit: {factor: {lower: 0.3, upper: 1.0, start: 0.8}}   # lower/upper/start optional
// Bounds default to the effect's own, the start to its default value. Throws pds::InputError naming
// the file and key (effects[i].fit.NAME...) for an unknown effect or parameter, a parameter both
// held and fitted, a discrete parameter fitted, lower >= upper, bounds beyond the effect's own, a
// start outside the bounds, or an effect with nothing to fit.
std::vector<FittedEffect> parseFittedEffects(const YamlFields& f, const YAML::Node& list, const std::string& path);

}  // namespace pds::analysis
