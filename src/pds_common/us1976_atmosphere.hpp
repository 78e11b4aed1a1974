// U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), layers 0-32 km geopotential.
#pragma once

namespace pds {

struct AtmosphereSample {
  double temperature_k;
  double pressure_pa;
  double density_kgpm3;
};

// Geometric altitude in, state out. Valid from -5 km to 32 km geopotential; throws
// std::out_of_range outside that band rather than extrapolating.
AtmosphereSample us1976(double alt_m);

}  // namespace pds
