// The channels a model is compared on, as the study's reduction derives them from a drop record
// (Wright 2000, "Analyzing Flight Data"): the same reduction applied to flight and model, so that
// both sides carry the same reduction errors (apples to apples).
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "pds_replay/drop_record.hpp"
#include "pds_replay/flight_reduction.hpp"

namespace pds::analysis {

enum class Channel : int {
  kTrueParafoilPitch = 0,
  kVz,
  kVh,         // wind corrected
  kVhNowind,   // ground speed
  kAlphaParafoil,
  kCL,
  kCD,         // the parafoil's (vehicle CD*S removed)
  kGamma,
  kVr,
  kAlphaVehicle,
  kRelativeYaw,
  kCDSystem,
  kDynamicPressure,
  kVehiclePitch,
  kVehicleRoll,
  kAltitude,
  kAlphaParafoilVehiclePitch,  // the study's alpha formula with the raw vehicle pitch, beside kAlphaParafoil
  kCount
};
inline constexpr std::size_t kChannelCount = static_cast<std::size_t>(Channel::kCount);
inline constexpr std::size_t index(Channel c) { return static_cast<std::size_t>(c); }

// Normalising scales of the cost (SI): residuals are divided by these so the cost is dimensionless.
inline constexpr double kAngleScale_rad = M_PI / 180.0;  // 1 deg
inline constexpr double kSpeedScale_mps = 1.0;
inline constexpr double kCoefficientScale = 0.05;
inline constexpr double kDynamicPressureScale_pa = 50.0;
inline constexpr double kAltitudeScale_m = 10.0;

struct ChannelInfo {
  Channel id;
  const char* name;       // key in weights files, JSON and CSV
  const char* label;      // for people
  const char* unit;       // display unit
  double display_per_si;  // display value = SI value * display_per_si
  double default_scale;   // SI
  double default_weight;  // the study weighted pitch, Vz and Vh above the rest; 0 = reported, not in the cost
  bool angle;             // residuals wrapped to [-pi, pi]
};

const std::array<ChannelInfo, kChannelCount>& channelInfos();
inline const ChannelInfo& channelInfo(Channel c) { return channelInfos()[index(c)]; }
std::optional<Channel> channelByName(const std::string& name);
// The axis label of a plot of the channel: "true parafoil pitch [deg]" ("lift coefficient C_L" when
// it has no unit). The plot scripts get it from the JSON: labels are made here only.
std::string axisLabel(const ChannelInfo& c);

// One vector per channel (SI), each as long as the record.
using ChannelSeries = std::array<std::vector<double>, kChannelCount>;

// The channels of a reduced record (NaN where the reduction or the record has none).
ChannelSeries channelsFromReduction(const replay::DropRecord& record, const replay::FlightReduction& reduction);
// The same into `out`, reusing its storage.
void channelsFromReduction(const replay::DropRecord& record, const replay::FlightReduction& reduction, ChannelSeries& out);

}  // namespace pds::analysis
