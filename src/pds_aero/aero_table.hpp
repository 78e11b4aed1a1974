// The parafoil's aero database: C_L, C_D and C_M (about the quarter chord) against parafoil alpha.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pds_aero/piecewise_linear_table.hpp"

namespace pds::aero {

struct AeroCoefficients {
  double CL = 0.0;
  double CD = 0.0;
  double CM = 0.0;  // about the canopy quarter chord, positive nose up
};

enum class Coefficient { kCL = 0, kCD = 1, kCM = 2 };
const char* coefficientName(Coefficient c);

// One adjustable number of the table: the value of one coefficient at one breakpoint.
struct TableEntry {
  Coefficient coefficient;
  std::size_t index;
  double alpha_rad;
  std::string name;  // e.g. "CL@10deg"
};

class AeroTable {
 public:
  AeroTable() = default;
  AeroTable(std::string name, PiecewiseLinearTable cl, PiecewiseLinearTable cd, PiecewiseLinearTable cm,
            OutOfRangePolicy policy);

  // out_of_range is set when alpha lies outside any of the three tables; with kError it throws.
  AeroCoefficients at(double alpha_rad, bool& out_of_range) const;
  AeroCoefficients at(double alpha_rad) const {
    bool ignored = false;
    return at(alpha_rad, ignored);
  }

  const PiecewiseLinearTable& table(Coefficient c) const { return tables_[static_cast<int>(c)]; }
  PiecewiseLinearTable& table(Coefficient c) { return tables_[static_cast<int>(c)]; }
  OutOfRangePolicy policy() const { return policy_; }
  const std::string& name() const { return name_; }

  // All breakpoint values in a fixed order (CL, then CD, then CM): the 35 coefficients the study's
  // optimizer changed.
  std::vector<TableEntry> entries() const;
  double value(const TableEntry& e) const { return table(e.coefficient).values()[e.index]; }
  void setValue(const TableEntry& e, double v) { table(e.coefficient).mutableValues()[e.index] = v; }

 private:
  std::string name_;
  PiecewiseLinearTable tables_[3];
  OutOfRangePolicy policy_ = OutOfRangePolicy::kHold;
};

// Reads a table file (format pds-aero-table/1). Throws pds::InputError naming the file and key.
AeroTable loadAeroTable(const std::filesystem::path& path);
// Parses a table from an already loaded YAML text; `source` names it in errors.
AeroTable parseAeroTable(const std::string& yaml_text, const std::string& source);
// Writes a table in the same format, atomically.
void saveAeroTable(const AeroTable& table, const std::filesystem::path& path, const std::string& comment = "");
std::string aeroTableToYaml(const AeroTable& table, const std::string& comment = "");

}  // namespace pds::aero
