// Writes a foreign-model run as a drop record (doc/drop-record.md, pds-drop-record/1),
// with its own small CSV/YAML writer (an independent writer also tests pds's reader), and the
// truth beside it in NAME_truth.yaml (never in the record).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "foreign_model.hpp"

namespace pds_foreign {

struct Sensors {
  std::uint64_t seed = 1;
  double skew_s = 0.012;  // recorded values lead their time stamps by this much
  // 1-sigma white noise
  double alt_m = 0.8, vel_mps = 0.08, angle_deg = 0.12, wind_mps = 0.12, accel_mps2 = 0.05, rate_dps = 0.08;
  // biases
  double alt_bias_m = 2.0, pitch_bias_deg = 0.25, roll_bias_deg = -0.1, az_bias_mps2 = 0.04, q_bias_dps = 0.05;
};

// The metadata the record states: the nominal article (config/v132.yaml's figures), not the
// shifted masses the model flies.
struct Nominal {
  double vehicle_mass_kg = 7250.0, ixx = 9500.0, iyy = 42000.0, izz = 45000.0, drag_area_m2 = 14.0,
         confluence_to_cg_m = 3.2, parafoil_mass_kg = 300.0, final_area_m2 = 508.0, span_m = 43.05,
         chord_m = 11.8, line_length_m = 28.0, rigging_deg = 9.6, hanging_deg = 5.0;
};

// Writes DIR/NAME.csv, DIR/NAME.yaml and DIR/NAME_truth.yaml. `truth_extra` is YAML text appended
// to the truth (the case's effects as the manifest gave them).
void writeForeignRecord(const std::filesystem::path& dir, const std::string& name, const std::string& description,
                        const Params& p, const Initial& init, const Run& run, const Sensors& sensors,
                        const Nominal& nominal, const std::string& truth_extra);

}  // namespace pds_foreign
