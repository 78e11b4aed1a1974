// The CSV columns of format pds-drop-record/1 (doc/drop-record.md), in spec order, with
// the DropRecord member each one fills. Shared by the reader and the writer.
#pragma once

#include <array>
#include <string_view>

#include "pds_replay/drop_record.hpp"

namespace pds::replay::detail {

struct ColumnSpec {
  std::string_view name;
  Column DropRecord::*member;
  bool required;
};

inline constexpr std::string_view kTimeColumn = "time_s";

inline constexpr std::array<ColumnSpec, 17> kColumns{{
    {"time_s", &DropRecord::time_s, true},
    {"alt_m", &DropRecord::alt_m, true},
    {"vel_n_mps", &DropRecord::vel_n_mps, true},
    {"vel_e_mps", &DropRecord::vel_e_mps, true},
    {"vel_d_mps", &DropRecord::vel_d_mps, true},
    {"roll_deg", &DropRecord::roll_deg, true},
    {"pitch_deg", &DropRecord::pitch_deg, true},
    {"yaw_deg", &DropRecord::yaw_deg, true},
    {"wind_n_mps", &DropRecord::wind_n_mps, false},
    {"wind_e_mps", &DropRecord::wind_e_mps, false},
    {"ax_mps2", &DropRecord::ax_mps2, false},
    {"ay_mps2", &DropRecord::ay_mps2, false},
    {"az_mps2", &DropRecord::az_mps2, false},
    {"p_dps", &DropRecord::p_dps, false},
    {"q_dps", &DropRecord::q_dps, false},
    {"r_dps", &DropRecord::r_dps, false},
    {"rho_kgpm3", &DropRecord::rho_kgpm3, false},
}};

inline constexpr std::string_view kFormatTag = "pds-drop-record/1";

}  // namespace pds::replay::detail
