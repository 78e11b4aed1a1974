// The joint fit from the study model (config/v132_study.yaml) on the shared low/high pair (an
// independent model's flights): as pds_fit runs it (LM, the default bounds), it lowers the cost and
// leaves each flight's simulation in the flight's own basin, P3D5 low and P3D3 high, as the fit's
// basin report (fit_basins.hpp) says; and a basin the fit loses is warned of.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pds_analysis/aero_fit.hpp"
#include "pds_analysis/fit_basins.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"

using namespace pds;

namespace fs = std::filesystem;

TEST(StudyModelFit, JointFitKeepsEachSharedFlightInItsOwnBasin) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132_study.yaml");
  std::vector<analysis::FitFlight> flights;
  for (const char* name : {"p3d5_like", "p3d3_like"})
    flights.push_back(analysis::prepareFitFlight(
        base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / name), analysis::CompareOptions{}));
  const analysis::AeroFitResult r =
      analysis::fitAeroTable(flights, base.aero, analysis::relativeFitBounds(base.aero, 0.3, 0.05), analysis::AeroFitOptions{});
  EXPECT_LT(r.final_cost, r.initial_cost);
  const std::vector<analysis::FlightBasin> basins = analysis::fitBasins(flights, r);
  ASSERT_EQ(basins.size(), 2u);
  const bool flight_high[] = {false, true};
  for (std::size_t k = 0; k < basins.size(); ++k) {
    SCOPED_TRACE(basins[k].flight);
    ASSERT_EQ(basins[k].flight_trim.high_trim, flight_high[k]);  // the records: P3D5 low, P3D3 high
    EXPECT_EQ(basins[k].model_before.high_trim, flight_high[k]) << "before the fit";
    EXPECT_EQ(basins[k].model_after.high_trim, flight_high[k]) << "after the fit";
    EXPECT_TRUE(basins[k].before_in_flight_basin);
    EXPECT_TRUE(basins[k].after_in_flight_basin);
  }
  EXPECT_EQ(analysis::basinWarnings(basins), "");
}

TEST(StudyModelFit, ABasinLostByTheFitIsWarnedOf) {
  analysis::FlightBasin b;
  b.flight = "p3d5_like";
  b.flight_trim.settled_alpha_rad = 8.91 * M_PI / 180.0;
  b.model_before.settled_alpha_rad = 8.99 * M_PI / 180.0;
  b.model_after.settled_alpha_rad = 26.68 * M_PI / 180.0;
  b.after_in_flight_basin = false;
  EXPECT_TRUE(b.lostByTheFit());
  const std::string w = analysis::basinWarnings({b});
  EXPECT_NE(w.find("settles p3d5_like at 26.68 deg, the flight at 8.91 deg"), std::string::npos) << w;
  EXPECT_NE(w.find("moved it out of the flight's basin (the prior table: 8.99 deg)"), std::string::npos) << w;
  b.before_in_flight_basin = false;
  EXPECT_NE(analysis::basinWarnings({b}).find("did not settle it in the flight's basin either"), std::string::npos);
  b.after_in_flight_basin = true;
  EXPECT_EQ(analysis::basinWarnings({b}), "");
}
