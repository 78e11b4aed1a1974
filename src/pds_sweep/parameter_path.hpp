// A study's parameter named by path ("initial.pitch_deg", "staging.stages[1].start_s",
// "aero.CL@10deg", "effects.stage_lift_loss.factor", ...): parsed once against the scenario, then
// applied to copies of it, one value per run. Units are those of the scenario YAML (degrees where
// the name says _deg); 0-based stage indices like the YAML list.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "pds_dynamics/scenario.hpp"

namespace pds::sweep {

class ParameterPath {
 public:
  // Throws std::invalid_argument saying what is wrong and what is known.
  static ParameterPath parse(const std::string& text, const dynamics::Scenario& scenario);

  const std::string& text() const { return text_; }
  // staging.combine: a choice of stage (1-based; 0 = none), applied after every other parameter.
  bool isCombine() const { return kind_ == Kind::kCombine; }
  // Values that can be refused without running (a negative mass, an effect parameter out of its
  // bounds, a combine of a stage that has no successor). Throws std::invalid_argument.
  void checkValue(double value) const;
  // Applies `value` to `s`. Throws std::invalid_argument when it cannot be applied. Not for combine.
  void apply(dynamics::Scenario& s, double value) const;
  // The value `s` has for this path, in the same units (what apply would have to set to change
  // nothing). None for staging.combine and for an effect parameter the scenario does not set.
  std::optional<double> valueIn(const dynamics::Scenario& s) const;

  // One line per family of paths, for messages.
  static std::string knownPaths();

 private:
  enum class Kind { kScalar, kHorizontalSpeed, kStageStart, kStageInflate, kStageArea, kCombine, kAero, kEffect };
  Kind kind_ = Kind::kScalar;
  std::string text_;
  std::size_t index_ = 0;      // scalar field, stage, or aero entry index
  std::size_t stage_count_ = 0;
  std::string effect_id_, effect_param_;
  double lower_ = -1e300, upper_ = 1e300;
  bool positive_ = false, whole_ = false;
};

// Merges each listed stage (1-based) with the one after it, applying the highest first so the
// numbers keep the meaning they have in the uncombined schedule (as the scenario YAML's
// staging.combine). Throws std::invalid_argument for a number out of range or listed twice.
void combineStagesNumbered(staging::StageSchedule& schedule, std::vector<int> stage_numbers);

// The path for people, as the report's axes show it: "initial.pitch_deg" -> "initial pitch [deg]",
// "staging.stages[1].start_s" -> "stage 2 start [s]" (the YAML's 0-based index as the stage's number).
std::string parameterLabel(const std::string& path);

}  // namespace pds::sweep
