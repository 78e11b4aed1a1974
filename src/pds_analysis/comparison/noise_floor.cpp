#include "pds_analysis/comparison/noise_floor.hpp"

#include <cmath>

#include "pds_replay/smoothing_derivative.hpp"

namespace pds::analysis {

namespace {
constexpr double kNoiseWindow_s = 0.5;

void smoothColumn(const std::vector<double>& t, replay::Column& c, double window_s, bool wrap_deg) {
  if (c.empty()) return;
  if (wrap_deg)  // yaw: unwrap before smoothing across +-180 deg, wrap back after
    for (std::size_t i = 1; i < c.size(); ++i)
      if (std::isfinite(c[i]) && std::isfinite(c[i - 1])) c[i] -= 360.0 * std::round((c[i] - c[i - 1]) / 360.0);
  c = replay::smoothAndDifferentiate(t, c, window_s).value;
  if (wrap_deg)
    for (double& v : c)
      if (std::isfinite(v)) v = std::remainder(v, 360.0);
}
}  // namespace

replay::DropRecord smoothedRecord(const replay::DropRecord& r, double window_s) {
  replay::DropRecord s = r;
  for (replay::Column* c : {&s.alt_m, &s.vel_n_mps, &s.vel_e_mps, &s.vel_d_mps, &s.roll_deg, &s.pitch_deg,
                            &s.wind_n_mps, &s.wind_e_mps, &s.ax_mps2, &s.ay_mps2, &s.az_mps2, &s.p_dps, &s.q_dps,
                            &s.r_dps, &s.rho_kgpm3})
    smoothColumn(s.time_s, *c, window_s, false);
  smoothColumn(s.time_s, s.yaw_deg, window_s, true);
  return s;
}

WeightedResiduals noiseFloor(const FlightTarget& target, const CompareOptions& o) {
  const ModelTrack smooth = modelTrackFromRecord(smoothedRecord(target.record, kNoiseWindow_s), target, o, "smoothed flight");
  return weightedResiduals(target, smooth, o);
}

}  // namespace pds::analysis
