// The CSV columns of format pds-drop-record/1 (doc/drop-record.md), in spec order, with
// the DropRecord member each one fills. Shared by the reader and the writer.
#pragma once

#include <array>
#include <string_view>

#include "pds_common/physical_bounds.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds::replay::detail {

struct ColumnSpec {
  std::string_view name;
  Column DropRecord::*member;
  bool required;
  const PhysicalRange* range;  // a value outside it is refused (physical_bounds.hpp)
};

inline constexpr std::string_view kTimeColumn = "time_s";

inline constexpr std::array<ColumnSpec, 17> kColumns{{
    {"time_s", &DropRecord::time_s, true, &bounds::kTime_s},
    {"alt_m", &DropRecord::alt_m, true, &bounds::kAltitude_m},
    {"vel_n_mps", &DropRecord::vel_n_mps, true, &bounds::kSpeed_mps},
    {"vel_e_mps", &DropRecord::vel_e_mps, true, &bounds::kSpeed_mps},
    {"vel_d_mps", &DropRecord::vel_d_mps, true, &bounds::kSpeed_mps},
    {"roll_deg", &DropRecord::roll_deg, true, &bounds::kRecordedAngle_deg},
    {"pitch_deg", &DropRecord::pitch_deg, true, &bounds::kRecordedAngle_deg},
    {"yaw_deg", &DropRecord::yaw_deg, true, &bounds::kRecordedAngle_deg},
    {"wind_n_mps", &DropRecord::wind_n_mps, false, &bounds::kSpeed_mps},
    {"wind_e_mps", &DropRecord::wind_e_mps, false, &bounds::kSpeed_mps},
    {"ax_mps2", &DropRecord::ax_mps2, false, &bounds::kAcceleration_mps2},
    {"ay_mps2", &DropRecord::ay_mps2, false, &bounds::kAcceleration_mps2},
    {"az_mps2", &DropRecord::az_mps2, false, &bounds::kAcceleration_mps2},
    {"p_dps", &DropRecord::p_dps, false, &bounds::kBodyRate_dps},
    {"q_dps", &DropRecord::q_dps, false, &bounds::kBodyRate_dps},
    {"r_dps", &DropRecord::r_dps, false, &bounds::kBodyRate_dps},
    {"rho_kgpm3", &DropRecord::rho_kgpm3, false, &bounds::kDensity_kgpm3},
}};

inline constexpr std::string_view kFormatTag = "pds-drop-record/1";

}  // namespace pds::replay::detail
