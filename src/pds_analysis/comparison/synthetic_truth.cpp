#include "pds_analysis/comparison/synthetic_truth.hpp"

#include <sstream>

namespace pds::analysis {

std::string truthYaml(const dynamics::Scenario& sc, const std::string& scenario_path,
                      const std::vector<std::string>& overlays, const SensorNoise& n, std::uint64_t seed) {
  std::ostringstream o;
  o.precision(17);
  o << "format: pds-synthetic-truth/1\n";
  o << "scenario: \"" << scenario_path << "\"\n";
  o << "overlays: [";
  for (std::size_t i = 0; i < overlays.size(); ++i) o << (i ? ", " : "") << '"' << overlays[i] << '"';
  o << "]\n";
  o << "effects:\n";
  if (sc.effects.empty()) o << "  []\n";
  for (const auto& e : sc.effects) dynamics::writeEffectEntry(o, e, false);
  o << "sensor_noise:\n  seed: " << seed << "\n  alt_m: " << n.alt_m << "\n  vel_mps: " << n.vel_mps
    << "\n  attitude_deg: " << n.attitude_deg << "\n  wind_mps: " << n.wind_mps << "\n  accel_mps2: " << n.accel_mps2
    << "\n  rate_dps: " << n.rate_dps << "\n  rho_kgpm3: " << n.rho_kgpm3 << "\n";
  return o.str();
}

}  // namespace pds::analysis
