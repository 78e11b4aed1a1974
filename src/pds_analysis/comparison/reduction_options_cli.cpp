#include "pds_analysis/comparison/reduction_options_cli.hpp"

#include <map>
#include <string>
#include <vector>

namespace pds::analysis {

namespace {
// An option that takes one of the names of `choices` and stores its value in `target`.
template <typename Enum>
void addChoice(CLI::App& app, const std::string& flag, Enum& target, const std::map<std::string, Enum>& choices,
               const std::string& help) {
  std::vector<std::string> names;
  for (const auto& [n, value] : choices) names.push_back(n);
  app.add_option_function<std::string>(flag, [&target, choices](const std::string& v) { target = choices.at(v); }, help)
      ->check(CLI::IsMember(names))
      ->default_str(name(target));
}
}  // namespace

void addReductionOptions(CLI::App& app, CompareOptions& o) {
  using replay::ParafoilPitchSource;
  using replay::WindGapPolicy;
  std::map<std::string, ParafoilPitchSource> pitch_sources;
  for (const ParafoilPitchSource p : replay::kParafoilPitchSources) pitch_sources[name(p)] = p;
  addChoice(app, "--parafoil-pitch", o.parafoil_pitch, pitch_sources,
            "the pitch in the parafoil alpha, flight and model alike: vehicle_pitch (the study's alpha formula as "
            "written), true_parafoil_pitch (the vehicle's body z axis in the plane of the air velocity, the study's "
            "correction for relative yaw) or line_axis_pitch (the suspension-line axis, the hanging angle turned with "
            "the relative yaw)");
  addChoice(app, "--wind-gaps", o.wind_gaps,
            {{name(WindGapPolicy::kInterpolate), WindGapPolicy::kInterpolate},
             {name(WindGapPolicy::kGroundVelocity), WindGapPolicy::kGroundVelocity}},
            "a gap in the wind columns: interpolate (linear between the complete samples either side, the ends held; "
            "listed in the report) or ground_velocity (those samples use the ground velocity)");
}

}  // namespace pds::analysis
