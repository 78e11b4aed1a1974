// Shared by the test_compare_*.cpp tests: a temporary directory, and a simulated drop written and
// read back as a drop record (what pds_sim does), so a "flight" goes through the CSV like a real one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "pds_analysis/comparison/simulated_record.hpp"
#include "pds_dynamics/scenario.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"

namespace pds::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() / ("pds_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path configPath(const std::string& name) {
  return std::filesystem::path(PDS_SOURCE_DIR) / "config" / name;
}

// Simulates `scenario`, writes the drop as DIR/STEM.csv + .yaml and reads it back.
inline replay::DropRecord simulatedRecord(const dynamics::Scenario& scenario, const std::filesystem::path& dir,
                                          const std::string& stem) {
  dynamics::Simulator sim(scenario);
  const dynamics::SimulationResult result = sim.run();
  replay::writeDropRecord(analysis::recordFromSimulation(scenario, result), dir, stem);
  return replay::readDropRecord(dir / stem);
}

}  // namespace pds::test
