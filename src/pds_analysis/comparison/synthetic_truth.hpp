// The truth behind a synthetic flight, kept beside it: which scenario, which effects with which
// parameters, which sensor noise. The analyses never read it; tests and people do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pds_analysis/comparison/sensor_noise.hpp"
#include "pds_dynamics/scenario.hpp"

namespace pds::analysis {

std::string truthYaml(const dynamics::Scenario& scenario, const std::string& scenario_path,
                      const std::vector<std::string>& overlays, const SensorNoise& noise, std::uint64_t seed);

}  // namespace pds::analysis
