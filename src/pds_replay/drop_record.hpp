// A drop record (doc/drop-record.md, format pds-drop-record/1): the vehicle's own
// measurements plus the facts of the test article and its staging. Aerospace conventions as the
// spec fixes them: NED local level, FRD body, Z-Y-X Euler angles, SI units (angles in degrees
// only where the column name says so).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pds_staging/stage_schedule.hpp"

namespace pds::replay {

struct AtmosphereTable {
  std::vector<double> alt_m;
  std::vector<double> rho_kgpm3;
};

struct DropRecordMeta {
  std::string name;
  std::string description;
  double release_time_s = 0.0;
  double gravity_mps2 = 9.80665;
  // vehicle
  double vehicle_mass_kg = 0.0;
  std::array<double, 3> vehicle_inertia_kgm2{};  // Ixx, Iyy, Izz about the CG, body axes
  double vehicle_drag_area_m2 = 0.0;
  double confluence_to_cg_m = 0.0;
  // parafoil
  double parafoil_mass_kg = 0.0;
  double final_area_m2 = 0.0;
  double span_m = 0.0;
  double chord_m = 0.0;
  double line_length_m = 0.0;
  double rigging_angle_deg = 0.0;
  double hanging_angle_deg = 0.0;
  std::vector<staging::Stage> stages;
  // atmosphere: "us1976" or "table" (then atmosphere_table is filled); empty when the key is absent
  std::string atmosphere_model;
  AtmosphereTable atmosphere_table;
};

// One column of samples; NaN where the field was empty ("not measured at this sample").
using Column = std::vector<double>;

struct DropRecord {
  std::filesystem::path csv_path;
  std::filesystem::path yaml_path;
  DropRecordMeta meta;

  // Required columns (always present after a successful read; individual samples may be NaN
  // except time_s, which is always finite and strictly increasing).
  Column time_s, alt_m, vel_n_mps, vel_e_mps, vel_d_mps, roll_deg, pitch_deg, yaw_deg;
  // Optional columns: empty vector when the column is absent from the file.
  Column wind_n_mps, wind_e_mps, ax_mps2, ay_mps2, az_mps2, p_dps, q_dps, r_dps, rho_kgpm3;

  std::size_t size() const { return time_s.size(); }
  bool has(const Column& c) const { return !c.empty(); }
  // Names of the optional columns that are absent, in spec order.
  std::vector<std::string> missingOptionalColumns() const;
};

// Reads NAME.csv and NAME.yaml. `path` may name either file or the stem without extension.
// Throws pds::InputError naming the file and the line (CSV) or key (YAML) and what was expected.
DropRecord readDropRecord(const std::filesystem::path& path);

// Refuses the same record given twice in `paths` (by any of its names: stem, NAME.csv, NAME.yaml,
// another relative path or a link), which would count one flight twice; `option` names the
// command-line option in the message.
void refuseRepeatedRecords(const std::vector<std::string>& paths, const std::string& option);

// Reads only the metadata YAML. Throws pds::InputError as above.
DropRecordMeta readDropRecordMeta(const std::filesystem::path& yaml_path);

// Writes DIR/STEM.csv and DIR/STEM.yaml, each atomically (temporary file, then rename). Only the
// optional columns that are non-empty are written. NaN samples are written as empty fields.
void writeDropRecord(const DropRecord& record, const std::filesystem::path& dir, const std::string& stem,
                     const std::vector<std::string>& header_comments = {});

}  // namespace pds::replay
