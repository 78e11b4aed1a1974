// The vehicle's weathercock in yaw (vehicle.yaw_moment_m3_per_rad, vehicle.yaw_damping_m4) and
// each flight's line twist at release, fitted to the flights' relative yaw and trajectory: an
// output-error fit on the full model, flight and model reduced alike (the study's relative yaw,
// vehicle yaw less the heading of its velocity). Lines twisted at release swing the vehicle about
// them; its weathercock keeps the swing going as the recorded drops show, and with the fitted
// swing an effect that reads the relative yaw (yaw_vehicle_drag) acts in free flight too.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/numerics/levenberg_marquardt.hpp"

namespace pds::analysis {

struct VehicleYawFlight {
  const FlightTarget* target = nullptr;
  dynamics::Scenario scenario;  // scenarioForRecord of the target's record
};

struct VehicleYawFitOptions {
  // The swing's window, in time since deployment start: the relative-yaw RMS and the periods are
  // reported over it (the fit itself takes the whole flight). The relative yaw needs a horizontal
  // air velocity, which the first second of a drop (falling near vertically) does not have.
  double window_start_s = 1.0;
  double window_end_s = 16.0;
  // Starts of the weathercock (C_n_beta S l, m^3/rad): it sets the swing's period, where a local fit
  // stalls, so each start is fitted and the cheapest end kept.
  std::vector<double> start_yaw_moment_m3_per_rad{10.0, 30.0, 100.0};
  // Each start's twist and rate at release, per flight: the best of this grid (the swing's phase).
  std::vector<double> grid_twist_deg{-150.0, -90.0, -30.0, 30.0, 90.0, 150.0};
  std::vector<double> grid_twist_rate_dps{-60.0, 0.0, 60.0};
  // The fit minimises the trajectory cost (CompareOptions' weights) with the relative yaw weighed in
  // at this weight (its scale 1 deg), so that a swing is not bought with a worse trajectory.
  double relative_yaw_weight = 1.0;
  LmOptions lm;
  std::function<void(const std::string&)> progress;
};

struct VehicleYawFlightFit {
  std::string name;
  double twist_deg = 0.0, twist_se_deg = 0.0;
  double twist_rate_dps = 0.0, twist_rate_se_dps = 0.0;
  std::size_t samples = 0;
  double rms_before_deg = 0.0, rms_after_deg = 0.0;  // relative yaw, model - flight over the window
  double cost_before = 0.0, cost_after = 0.0;  // the fit's cost on this flight (trajectory and relative yaw)
  double trajectory_cost_before = 0.0, trajectory_cost_after = 0.0;  // the same without the relative yaw
  double flight_period_s = 0.0, model_period_s = 0.0;  // oscillationPeriod_s over the window
  // On the flight's samples (deg): flight, model as given, model fitted; NaN outside the window.
  std::vector<double> t_rel_s, flight_deg, before_deg, after_deg;
};

struct VehicleYawFit {
  double yaw_moment_m3_per_rad = 0.0, yaw_moment_se = 0.0;
  double yaw_damping_m4 = 0.0, yaw_damping_se = 0.0;
  double yaw_moment_before = 0.0, yaw_damping_before = 0.0;  // the scenario's
  std::vector<VehicleYawFlightFit> flights;
  double cost_before = 0.0, cost_after = 0.0;  // the fit's cost, mean over the flights
  std::vector<double> start_costs, start_yaw_moments;  // where each start ended (cost, weathercock)
  long simulations = 0;
  std::string stop_reason;
};

// Throws pds::InputError when a flight has fewer than 20 finite relative-yaw samples in the window.
VehicleYawFit fitVehicleYaw(const std::vector<VehicleYawFlight>& flights, const VehicleYawFitOptions& options,
                            const CompareOptions& compare = {});

// Twice the mean spacing of the zero crossings of (v - mean v) over the finite samples, a crossing
// counted once the signal has gone past a fifth of its largest deviation on the other side (noise
// about the mean after a swing has died out does not count); NaN with fewer than three.
double oscillationPeriod_s(const std::vector<double>& t_s, const std::vector<double>& v);

// A scenario overlay (pds-scenario/1 keys) with the fitted vehicle yaw, and `flight`'s twist at
// release when `flight` is not null.
std::string vehicleYawOverlayYaml(const VehicleYawFit& fit, const VehicleYawFlightFit* flight);

}  // namespace pds::analysis
