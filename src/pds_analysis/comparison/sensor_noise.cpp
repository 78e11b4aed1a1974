#include "pds_analysis/comparison/sensor_noise.hpp"

#include <cmath>

namespace pds::analysis {

namespace {
// SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", 2014).
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniformOpen() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }  // in (0, 1)
  // Box-Muller (Box & Muller 1958), one deviate per call.
  double normal() {
    const double u1 = uniformOpen(), u2 = uniformOpen();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t state_;
};

void perturb(replay::Column& c, double sigma, SplitMix64& rng) {
  if (sigma <= 0.0) return;
  for (double& v : c)
    if (std::isfinite(v)) v += sigma * rng.normal();
}
}  // namespace

SensorNoise SensorNoise::scaled(double k) const {
  SensorNoise n = *this;
  for (double* v : {&n.alt_m, &n.vel_mps, &n.attitude_deg, &n.wind_mps, &n.accel_mps2, &n.rate_dps, &n.rho_kgpm3}) *v *= k;
  return n;
}

void addSensorNoise(replay::DropRecord& r, const SensorNoise& n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  perturb(r.alt_m, n.alt_m, rng);
  for (replay::Column* c : {&r.vel_n_mps, &r.vel_e_mps, &r.vel_d_mps}) perturb(*c, n.vel_mps, rng);
  for (replay::Column* c : {&r.roll_deg, &r.pitch_deg, &r.yaw_deg}) perturb(*c, n.attitude_deg, rng);
  for (replay::Column* c : {&r.wind_n_mps, &r.wind_e_mps}) perturb(*c, n.wind_mps, rng);
  for (replay::Column* c : {&r.ax_mps2, &r.ay_mps2, &r.az_mps2}) perturb(*c, n.accel_mps2, rng);
  for (replay::Column* c : {&r.p_dps, &r.q_dps, &r.r_dps}) perturb(*c, n.rate_dps, rng);
  perturb(r.rho_kgpm3, n.rho_kgpm3, rng);
}

}  // namespace pds::analysis
