#include "pds_analysis/comparison/comparison_channels.hpp"

#include <cmath>

namespace pds::analysis {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}

const std::array<ChannelInfo, kChannelCount>& channelInfos() {
  static const std::array<ChannelInfo, kChannelCount> infos{{
      {Channel::kTrueParafoilPitch, "true_parafoil_pitch", "true parafoil pitch", "deg", kDeg, kAngleScale_rad, 3.0, true},
      {Channel::kVz, "Vz", "vertical velocity Vz", "m/s", 1.0, kSpeedScale_mps, 3.0, false},
      {Channel::kVh, "Vh", "horizontal velocity Vh (wind corrected)", "m/s", 1.0, kSpeedScale_mps, 3.0, false},
      {Channel::kVhNowind, "Vh_nowind", "horizontal velocity (no wind correction)", "m/s", 1.0, kSpeedScale_mps, 1.0, false},
      {Channel::kAlphaParafoil, "alpha_parafoil", "parafoil alpha", "deg", kDeg, kAngleScale_rad, 1.0, true},
      {Channel::kCL, "CL", "lift coefficient C_L", "-", 1.0, kCoefficientScale, 1.0, false},
      {Channel::kCD, "CD", "parafoil drag coefficient C_D", "-", 1.0, kCoefficientScale, 1.0, false},
      {Channel::kGamma, "gamma", "flight path angle gamma", "deg", kDeg, kAngleScale_rad, 1.0, true},
      {Channel::kVr, "V_r", "resultant velocity V_r", "m/s", 1.0, kSpeedScale_mps, 0.0, false},
      {Channel::kAlphaVehicle, "alpha_vehicle", "vehicle alpha", "deg", kDeg, kAngleScale_rad, 0.0, true},
      {Channel::kRelativeYaw, "relative_yaw", "relative yaw (vehicle to velocity)", "deg", kDeg, kAngleScale_rad, 0.0, true},
      {Channel::kCDSystem, "CD_system", "system drag coefficient", "-", 1.0, kCoefficientScale, 0.0, false},
      {Channel::kDynamicPressure, "q", "dynamic pressure q", "Pa", 1.0, kDynamicPressureScale_pa, 0.0, false},
      {Channel::kVehiclePitch, "vehicle_pitch", "vehicle pitch", "deg", kDeg, kAngleScale_rad, 0.0, true},
      {Channel::kVehicleRoll, "vehicle_roll", "vehicle roll", "deg", kDeg, kAngleScale_rad, 0.0, true},
      {Channel::kAltitude, "alt", "altitude", "m", 1.0, kAltitudeScale_m, 0.0, false},
      {Channel::kAlphaParafoilVehiclePitch, "alpha_parafoil_vehicle_pitch", "parafoil alpha from the vehicle pitch",
       "deg", kDeg, kAngleScale_rad, 0.0, true},
  }};
  return infos;
}

std::optional<Channel> channelByName(const std::string& name) {
  for (const ChannelInfo& c : channelInfos())
    if (name == c.name) return c.id;
  return std::nullopt;
}

std::string axisLabel(const ChannelInfo& c) {
  return std::string(c.unit) == "-" ? c.label : std::string(c.label) + " [" + c.unit + "]";
}

ChannelSeries channelsFromReduction(const replay::DropRecord& rec, const replay::FlightReduction& red) {
  ChannelSeries s;
  channelsFromReduction(rec, red, s);
  return s;
}

void channelsFromReduction(const replay::DropRecord& rec, const replay::FlightReduction& red, ChannelSeries& s) {
  auto set = [&](Channel c, const std::vector<double>& v) { s[index(c)] = v; };
  set(Channel::kTrueParafoilPitch, red.true_parafoil_pitch_rad);
  set(Channel::kVz, red.Vz_mps);
  set(Channel::kVh, red.Vh_mps);
  set(Channel::kVhNowind, red.Vh_nowind_mps);
  set(Channel::kAlphaParafoil, red.alpha_parafoil_rad);
  set(Channel::kCL, red.CL);
  set(Channel::kCD, red.CD);
  set(Channel::kGamma, red.gamma_rad);
  set(Channel::kVr, red.V_r_mps);
  set(Channel::kAlphaVehicle, red.alpha_vehicle_rad);
  set(Channel::kRelativeYaw, red.relative_yaw_rad);
  set(Channel::kCDSystem, red.CD_system);
  set(Channel::kDynamicPressure, red.q_pa);
  set(Channel::kAlphaParafoilVehiclePitch, red.alpha_parafoil_vehicle_pitch_rad);
  auto radians = [&](Channel c, const std::vector<double>& deg) {
    std::vector<double>& r = s[index(c)];
    r.resize(deg.size());
    for (std::size_t i = 0; i < deg.size(); ++i) r[i] = deg[i] / kDeg;
  };
  radians(Channel::kVehiclePitch, rec.pitch_deg);
  radians(Channel::kVehicleRoll, rec.roll_deg);
  set(Channel::kAltitude, rec.alt_m);
}

}  // namespace pds::analysis
