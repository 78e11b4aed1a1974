// pds_flight_checker: the rostest test node users add to their own launch files to keep a
// simulated run close to a recorded flight. It hears the launch's run (/pds/state and
// /pds/record_meta until /pds/run_status is final), makes it a drop record as pds_bag_to_record
// does (recordFromStates) and scores it against ~flight with the comparison's cost, exactly as
// `pds_compare --model-record SIM --flight FLIGHT` does (prepareFlight, modelTrackFromRecord and
// weightedResiduals, which compareInDetail calls). It prints the cost; the test fails when the cost
// is above ~max_cost or, with ~min_alpha_deg and ~max_alpha_deg, when the settled parafoil alpha
// (mean over the last ~settle_window_s, dynamics::settledTrim) lies outside the band.
//   parameters ~flight (drop record: NAME.csv, NAME.yaml or the stem), ~max_cost, ~min_alpha_deg and
//              ~max_alpha_deg (both or neither), ~settle_window_s (10), ~timeout_s (60, wall time),
//              ~out (optional: a folder for the run as a drop record and the cost, see writeOutput)
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "drop_listener.hpp"
#include "pds_analysis/comparison/comparison.hpp"
#include "pds_common/staged_output.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/drop_record.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rostest {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// An optional number parameter: nullopt when unset, a failure when set to something else.
std::optional<double> optionalNumber(const std::string& name) {
  ros::NodeHandle pnh("~");
  if (!pnh.hasParam(name)) return std::nullopt;
  double v = 0.0;
  if (!pnh.getParam(name, v) || !std::isfinite(v)) {
    ADD_FAILURE() << "checker parameter ~" << name << ": expected a finite number (roslaunch reads 1e9 as text: "
                  << "write 1.0e9)";
    return std::nullopt;
  }
  return v;
}

std::string fullPrecision(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

// OUT/run.csv + OUT/run.yaml (the run as heard: `pds_compare --model-record OUT/run --flight
// FLIGHT` reports on it) and OUT/cost.txt (the cost in full precision), published whole.
void writeOutput(const std::string& out, const replay::DropRecord& run, const std::string& flight, double cost) {
  StagedOutput staged(out, "~out");
  replay::writeDropRecord(run, staged.dir(), "run", {"the run pds_flight_checker heard on /pds"});
  std::ofstream cost_txt(staged.dir() / "cost.txt");
  cost_txt << "# pds_flight_checker: trajectory cost of run against " << flight << "\n" << fullPrecision(cost) << "\n";
  if (!cost_txt.flush()) throw std::runtime_error("cannot write " + (staged.dir() / "cost.txt").string());
  cost_txt.close();
  staged.publish();
}

TEST(FlightCost, RunStaysWithinTheBoundsAgainstTheFlight) {
  const std::string flight = requiredParam<std::string>("flight");
  const double max_cost = requiredParam<double>("max_cost");
  const std::optional<double> min_alpha_deg = optionalNumber("min_alpha_deg");
  const std::optional<double> max_alpha_deg = optionalNumber("max_alpha_deg");
  const double window_s = optionalNumber("settle_window_s").value_or(dynamics::kSettlingWindow_s);
  const double timeout_s = optionalNumber("timeout_s").value_or(60.0);
  std::string out;
  ros::NodeHandle("~").getParam("out", out);
  ASSERT_FALSE(::testing::Test::HasFailure());
  ASSERT_TRUE(std::isfinite(max_cost) && max_cost >= 0.0) << "checker parameter ~max_cost: expected a number >= 0";
  ASSERT_EQ(min_alpha_deg.has_value(), max_alpha_deg.has_value())
      << "checker parameters ~min_alpha_deg and ~max_alpha_deg: give both (a trim band) or neither";
  ASSERT_GT(window_s, 0.0) << "checker parameter ~settle_window_s: expected a number > 0";

  // The flight and ~out first: one that cannot be used fails now, naming it, not after the run.
  DropListener drop("/pds");
  const analysis::CompareOptions options;
  analysis::FlightTarget target;
  try {
    target = analysis::prepareFlight(replay::readDropRecord(flight), options);
  } catch (const std::exception& e) {
    FAIL() << "checker parameter ~flight: " << e.what();
  }
  try {
    if (!out.empty()) checkOutputFolder(out, "~out");
  } catch (const std::exception& e) {
    FAIL() << "checker parameter ~out: " << e.what();
  }
  ASSERT_TRUE(drop.waitForEndWithMeta(timeout_s));
  ASSERT_EQ(drop.finalStatus().state, "ended") << "the run did not end well: " << drop.finalStatus().ended_by;
  ASSERT_EQ(drop.states().size(), drop.finalStatus().samples_published);

  const replay::DropRecord run = rosio::recordFromStates(drop.states(), rosio::metaFromMsg(drop.meta()));
  const analysis::ModelTrack track = analysis::modelTrackFromRecord(run, target, options, "run " + drop.finalStatus().scenario);
  const double cost = analysis::weightedResiduals(target, track, options).cost;
  std::printf("pds_flight_checker: run '%s' against flight %s: trajectory cost %.9g (bound %.9g)\n",
              drop.finalStatus().scenario.c_str(), flight.c_str(), cost, max_cost);
  std::fflush(stdout);
  ::testing::Test::RecordProperty("cost", fullPrecision(cost));
  if (!out.empty()) {
    try {
      writeOutput(out, run, flight, cost);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "checker parameter ~out: " << e.what();
    }
  }
  EXPECT_LE(cost, max_cost) << "trajectory cost " << cost << " of run '" << drop.finalStatus().scenario
                            << "' against flight " << flight << " is above the bound ~max_cost " << max_cost;

  if (!min_alpha_deg) return;
  std::vector<double> t_s, alpha_rad;
  for (const auto& s : drop.states()) {
    t_s.push_back(s.t_s);
    alpha_rad.push_back(s.alpha_rad);
  }
  // The split between low and high trim is not part of this check (high_trim is not read).
  const dynamics::TrimOutcome trim = dynamics::settledTrim(t_s, alpha_rad, window_s, 0.0);
  const double alpha_deg = trim.settled_alpha_rad * kRadToDeg;
  std::printf("pds_flight_checker: settled parafoil alpha %.4g deg over the last %g s (band [%g, %g] deg)\n",
              alpha_deg, window_s, *min_alpha_deg, *max_alpha_deg);
  std::fflush(stdout);
  ::testing::Test::RecordProperty("settled_alpha_deg", fullPrecision(alpha_deg));
  EXPECT_TRUE(alpha_deg >= *min_alpha_deg && alpha_deg <= *max_alpha_deg)
      << "settled parafoil alpha " << alpha_deg << " deg over the last " << window_s << " s is outside the trim band ["
      << *min_alpha_deg << ", " << *max_alpha_deg << "] deg";
}

}  // namespace
}  // namespace pds::rostest
