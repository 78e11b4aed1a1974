#include "pds_common/us1976_atmosphere.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pds {
namespace {
constexpr double kEarthRadius_m = 6356766.0;  // US1976 effective radius for geopotential altitude
constexpr double kG0 = 9.80665;
constexpr double kR = 287.05287;  // specific gas constant of air, J/(kg K)

struct Layer {
  double base_h_m, base_t_k, lapse_kpm, base_p_pa;
};
// US1976 Table 4: base geopotential altitude, temperature, lapse rate, pressure.
constexpr Layer kLayers[] = {
    {0.0, 288.15, -0.0065, 101325.0},
    {11000.0, 216.65, 0.0, 22632.06},
    {20000.0, 216.65, 0.001, 5474.889},
};
}  // namespace

AtmosphereSample us1976(double alt_m) {
  const double h = kEarthRadius_m * alt_m / (kEarthRadius_m + alt_m);  // US1976 eq. 18
  if (!(h >= -5000.0 && h <= 32000.0))
    throw std::out_of_range("US1976 atmosphere is modelled from -5 km to 32 km, got altitude " +
                            std::to_string(alt_m) + " m");
  const Layer* layer = &kLayers[0];
  for (const Layer& l : kLayers)
    if (h >= l.base_h_m) layer = &l;
  const double dh = h - layer->base_h_m;
  const double t = layer->base_t_k + layer->lapse_kpm * dh;
  double p;
  if (layer->lapse_kpm == 0.0)
    p = layer->base_p_pa * std::exp(-kG0 * dh / (kR * layer->base_t_k));  // US1976 eq. 33b
  else
    p = layer->base_p_pa * std::pow(layer->base_t_k / t, kG0 / (kR * layer->lapse_kpm));  // eq. 33a
  return {t, p, p / (kR * t)};
}

}  // namespace pds
