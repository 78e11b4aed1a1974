// The joint fit from the study model (config/v132_study.yaml) on the shared low/high pair (an
// independent model's flights): as pds_fit runs it (LM, the default bounds), it lowers the cost and
// leaves each flight's simulation in the flight's own basin, P3D5 low and P3D3 high, as the fit's
// basin report (fit_basins.hpp) says; and a basin the fit loses is warned of.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/identification/fit_basins.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"

using namespace pds;

namespace fs = std::filesystem;

namespace {
// The shared low/high pair (P3D5 low, P3D3 high), prepared for a fit of `base`.
std::vector<analysis::FitFlight> sharedPair(const dynamics::Scenario& base) {
  std::vector<analysis::FitFlight> flights;
  for (const char* name : {"p3d5_like", "p3d3_like"})
    flights.push_back(analysis::prepareFitFlight(
        base, replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / name), analysis::CompareOptions{}));
  return flights;
}
}  // namespace

TEST(StudyModelFit, JointFitKeepsEachSharedFlightInItsOwnBasin) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132_study.yaml");
  const std::vector<analysis::FitFlight> flights = sharedPair(base);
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

// From v132 (not the study model) the LM start at the prior loses both basins on the shared pair
// (its low trim moves to 27 deg, where both flights settle); the default fit goes on to a second
// start, random within the bounds, which keeps each flight in its own basin, and ends there.
TEST(StudyModelFit, TheDefaultFitFromV132KeepsTheBasinsTheFirstStartLoses) {
  const dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  const std::vector<analysis::FitFlight> flights = sharedPair(base);
  analysis::AeroFitOptions o;  // the default: starts until one keeps every basin
  o.lm.threads = 2;
  const analysis::AeroFitResult r =
      analysis::fitAeroTable(flights, base.aero, analysis::relativeFitBounds(base.aero, 0.3, 0.05), o);
  ASSERT_EQ(r.starts.size(), 2u);
  EXPECT_FALSE(r.starts[0].keeps_basins) << "start 1 (the prior) was expected to lose a basin";
  ASSERT_FALSE(r.starts[1].diverged);
  EXPECT_TRUE(r.starts[1].keeps_basins);
  EXPECT_TRUE(r.starts[1].chosen);
  // final_cost is the fitted table flown again (the Jacobian's sensitivity runs step otherwise).
  EXPECT_NEAR(r.final_cost, r.starts[1].cost, 1e-6 * r.starts[1].cost);
  EXPECT_LT(r.starts[1].cost, r.starts[0].cost);
  // The basin report (its own runs of the fitted table) agrees with the start's check.
  const std::vector<analysis::FlightBasin> basins = analysis::fitBasins(flights, r);
  for (const analysis::FlightBasin& b : basins) EXPECT_TRUE(b.after_in_flight_basin) << b.flight;
  EXPECT_EQ(analysis::basinWarnings(basins), "");
}

TEST(StudyModelFit, TheChosenStartIsTheCheapestThatKeepsTheBasins) {
  using analysis::FitStart;
  auto start = [](int n, double cost, bool kept, bool diverged = false) {
    FitStart s;
    s.start = n, s.cost = cost, s.keeps_basins = kept, s.diverged = diverged;
    return s;
  };
  const std::vector<FitStart> starts{start(1, 100.0, false), start(2, 300.0, true), start(3, 200.0, true),
                                     start(4, 50.0, false, true)};
  EXPECT_EQ(analysis::chooseStart(starts, true), 2);   // start 3: cheapest of those that keep the basins
  EXPECT_EQ(analysis::chooseStart(starts, false), 0);  // start 1: cheapest; a diverged start never
  const std::vector<FitStart> none_kept{start(1, 100.0, false), start(2, 80.0, false)};
  EXPECT_EQ(analysis::chooseStart(none_kept, true), 1);  // none keeps them: the cheapest
  EXPECT_EQ(analysis::chooseStart({start(1, 1.0, true, true)}, true), -1);
}
