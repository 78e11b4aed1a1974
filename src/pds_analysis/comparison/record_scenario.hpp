// The scenario of a recorded drop: the record's metadata over a base scenario (masses, inertias,
// geometry, measured stage schedule, release time, gravity, atmosphere), the vehicle's state at
// release_time_s as the initial conditions, and a steady wind estimated from the record.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pds_dynamics/scenario.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace pds::analysis {

// The vehicle's state at t_s, linearly interpolated between the nearest samples with every needed
// column finite (yaw unwrapped across +-180 deg); body rates zero when the record has no rate
// columns. Throws pds::InputError (naming the record) when t_s lies outside the record's time range
// or no finite sample brackets it.
dynamics::InitialConditions initialConditionsAt(const replay::DropRecord& rec, double t_s);

// Median of the record's wind samples where the reduction does not flag the FADS wind as
// unreliable (vehicle alpha high), or of all its wind samples when `reliable_only` is false; false
// when there is no such sample (outputs untouched).
bool steadyWindFromRecord(const replay::DropRecord& rec, const replay::FlightReduction& reduction, bool reliable_only,
                          double& wind_n_mps, double& wind_e_mps, std::size_t& samples_used);

// The steady wind scenarioForRecord flies: the median of the reliable samples, else of all of them
// (`reliable_only` says which); nothing when the record has no wind sample.
struct SteadyWind {
  double n_mps = 0.0, e_mps = 0.0;
  std::size_t samples = 0;
  bool reliable_only = true;
};
std::optional<SteadyWind> steadyWindForScenario(const replay::DropRecord& rec, const replay::FlightReduction& reduction);

// `base` with the record's metadata and initial state; duration = last record time - release time;
// name = record name; stages are time-triggered at the measured starts. Density: the record's
// rho_kgpm3 column as a table in altitude when present, else the metadata's atmosphere, else the
// base's. Wind: the base's wind replaced by the steady median wind where the FADS is reliable (where
// it never is, e.g. a drop that stays at the high trim, the median of all wind samples, with a note).
// `notes` (optional) receives one line per choice made that a reader should know about.
// Throws pds::InputError when release_time_s is outside the record or the result is not a valid
// scenario.
dynamics::Scenario scenarioForRecord(const dynamics::Scenario& base, const replay::DropRecord& rec,
                                     const replay::FlightReduction& reduction, std::vector<std::string>* notes = nullptr);
// As above, reducing the record with the default options (total mass = vehicle + parafoil).
dynamics::Scenario scenarioForRecord(const dynamics::Scenario& base, const replay::DropRecord& rec,
                                     std::vector<std::string>* notes = nullptr);

}  // namespace pds::analysis
