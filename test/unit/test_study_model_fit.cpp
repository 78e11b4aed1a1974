// The joint fit from the study model (config/v132_study.yaml) on the shared low/high pair (an
// independent model's flights): as pds_fit runs it (LM, the default bounds), it lowers the cost and
// leaves each flight's simulation in the flight's own basin, P3D5 low and P3D3 high.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pds_analysis/aero_fit.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"

using namespace pds;

namespace {
namespace fs = std::filesystem;
constexpr double kSettleWindow_s = 10.0;

// Mean parafoil alpha of the flight's last 10 s, as reduced.
double flightSettledAlpha(const analysis::FlightTarget& t) {
  const auto& time = t.reduction.time_s;
  const auto& alpha = t.reduction.alpha_parafoil_rad;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= time.back() - kSettleWindow_s && std::isfinite(alpha[i])) sum += alpha[i], ++n;
  return sum / n;
}

bool settlesHigh(const dynamics::Scenario& sc) {
  return dynamics::Simulator(sc).run().summary.trim.high_trim;
}
}  // namespace

TEST(StudyModelFit, JointFitKeepsEachSharedFlightInItsOwnBasin) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132_study.yaml");
  std::vector<analysis::FitFlight> flights;
  for (const char* name : {"p3d5_like", "p3d3_like"})
    flights.push_back(analysis::prepareFitFlight(
        base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / name), analysis::CompareOptions{}));
  const analysis::AeroFitResult r =
      analysis::fitAeroTable(flights, base.aero, analysis::relativeFitBounds(base.aero, 0.3, 0.05), analysis::AeroFitOptions{});
  EXPECT_LT(r.final_cost, r.initial_cost);
  const bool flight_high[] = {false, true};
  for (std::size_t k = 0; k < flights.size(); ++k) {
    SCOPED_TRACE(flights[k].target.name);
    // The records themselves: P3D5 low, P3D3 high.
    ASSERT_EQ(flightSettledAlpha(flights[k].target) > base.trim_split_alpha_rad, flight_high[k]);
    EXPECT_EQ(settlesHigh(flights[k].scenario), flight_high[k]) << "before the fit";
    dynamics::Scenario after = flights[k].scenario;
    after.aero = r.table;
    after.effects.insert(after.effects.end(), r.effects.begin(), r.effects.end());
    EXPECT_EQ(settlesHigh(after), flight_high[k]) << "after the fit";
  }
}
