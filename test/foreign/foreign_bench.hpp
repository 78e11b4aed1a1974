// The mismatch bench manifest (test/foreign/bench.yaml, format pds-foreign-bench/1): cases, each a
// set of foreign-model effects and a LOW/HIGH pair of drops, and the candidate pds should name.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "foreign_model.hpp"
#include "foreign_record.hpp"

namespace pds_foreign {

struct BenchDrop {
  std::string trim;  // "low" or "high": the trim the drop must settle at
  double initial_pitch_deg = 2.5;
  std::string staging;
  std::uint64_t seed = 1;
};

struct BenchCase {
  std::string id;
  std::vector<std::string> expect;  // candidate ids a hit may name; {"none"} for no effect
  std::map<std::string, double> effects;          // Effects field -> value, as the manifest says
  std::map<std::string, double> comparable;       // "candidate.param" -> truth value, where comparable
  std::vector<BenchDrop> drops;
};

struct Bench {
  double duration_s = 120.0, rate_hz = 50.0;
  std::map<std::string, std::vector<Stage>> stagings;
  std::vector<BenchCase> cases;
};

// Trim bands of the settled canopy alpha (deg).
constexpr double kLowTrimMinDeg = 3.0, kLowTrimMaxDeg = 18.0, kHighTrimMinDeg = 38.0, kHighTrimMaxDeg = 60.0;
bool inTrimBand(const std::string& trim, double settled_alpha_deg);

// Reads the manifest; std::runtime_error names the file and key on bad input.
Bench readBench(const std::filesystem::path& path);

// The model of one drop of a case (shifted article, effects, the drop's staging).
Params dropParams(const Bench& bench, const BenchCase& c, const BenchDrop& d);
Initial dropInitial(const BenchDrop& d);
Sensors dropSensors(const BenchDrop& d);

struct GeneratedDrop {
  std::string name;  // record stem in the output folder
  double settled_alpha_deg;          // canopy
  double settled_vehicle_alpha_deg;
};
// Simulates and writes every drop of the case into dir (NAME.csv, NAME.yaml, NAME_truth.yaml).
std::vector<GeneratedDrop> generateCase(const Bench& bench, const BenchCase& c, const std::filesystem::path& dir);

}  // namespace pds_foreign
