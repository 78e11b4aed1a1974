#include "pds_dynamics/state_layout.hpp"

namespace pds::dynamics {

const char* stateName(int index) {
  static constexpr std::array<const char*, State::kSize> kNames = {
      "pos_n_m",        "pos_e_m",         "pos_d_m",          "vel_n_mps",           "vel_e_mps",
      "vel_d_mps",      "quat_w",          "quat_x",           "quat_y",              "quat_z",
      "omega_p_radps",  "omega_q_radps",   "omega_r_radps",    "rel_yaw_rad",         "rel_pitch_rad",
      "rel_yaw_rate_radps", "rel_pitch_rate_radps", "line_stretch_m",  "line_stretch_rate_mps",
      "rel_roll_rad",   "rel_roll_rate_radps"};
  return index >= 0 && index < State::kSize ? kNames[static_cast<std::size_t>(index)] : "?";
}

}  // namespace pds::dynamics
