// pds_yaw_fit's output folder: the fitted weathercock as a scenario overlay (vehicle_yaw.yaml),
// one overlay per flight with its twist at release too (f1_NAME_vehicle_yaw.yaml, for
// pds_compare --overlay on that flight), vehicle_yaw.json, the relative yaw of flight and model
// before and after (vehicle_yaw.csv) and its plot.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "pds_analysis/identification/vehicle_yaw_fit.hpp"

namespace pds::analysis {

struct VehicleYawRun {
  VehicleYawFit fit;
  VehicleYawFitOptions options;
  std::vector<std::string> model_sources;  // one per flight
  std::string command_line;
};

// File name stems of the flights' outputs: f1_NAME, f2_NAME, ...
std::vector<std::string> vehicleYawFlightIds(const VehicleYawFit& fit);

// Writes the folder atomically (StagedOutput); plots when `python` is not empty.
void writeVehicleYawOutputs(const VehicleYawRun& run, const std::filesystem::path& out_dir,
                            const std::filesystem::path& plot_script, const std::string& python,
                            const std::function<void(const std::string&)>& progress);

}  // namespace pds::analysis
