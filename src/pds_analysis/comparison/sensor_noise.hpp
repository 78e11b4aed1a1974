// Sensor noise for synthetic drop records: white Gaussian noise on each measured column, with
// standard deviations of the order of an INS/GPS, an IMU and a flush air data system.
#pragma once

#include <cstdint>

#include "pds_replay/drop_record.hpp"

namespace pds::analysis {

struct SensorNoise {
  double alt_m = 1.5;
  double vel_mps = 0.10;
  double attitude_deg = 0.20;
  double wind_mps = 0.15;
  double accel_mps2 = 0.08;
  double rate_dps = 0.15;
  double rho_kgpm3 = 0.0;
  SensorNoise scaled(double k) const;
};

// Adds noise in place. The same (record length, seed) always gives the same noise, on every
// platform: the normal deviates come from a 64-bit SplitMix generator and Box-Muller, not from
// the standard library's distributions.
void addSensorNoise(replay::DropRecord& record, const SensorNoise& noise, std::uint64_t seed);

}  // namespace pds::analysis
