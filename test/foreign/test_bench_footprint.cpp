// The bench's footprint (bench_footprint.hpp): the same drop flown twice is no footprint at all, and
// a larger effect moves its record farther (the fill delay, on the low drop of the inflation_lag case).
// And what the footprint is for: a candidate with the truth's values takes back what the effect
// added (the wind bias, whose candidate is switched by the flight's vehicle alpha).
#include <gtest/gtest.h>

#include <cmath>

#include "../unit/temp_dir_support.hpp"
#include "bench_footprint.hpp"
#include "pds_analysis/comparison/comparison.hpp"
#include "pds_analysis/identification/diagnosis.hpp"
#include "pds_replay/drop_record.hpp"

namespace {
const std::filesystem::path kSource = PDS_SOURCE_DIR;

const pds_foreign::BenchCase& benchCase(const pds_foreign::Bench& b, const std::string& id) {
  for (const auto& c : b.cases)
    if (c.id == id) return c;
  throw std::runtime_error("no case " + id);
}

TEST(BenchFootprint, NoEffectMovesNothingAndTheModelErrorRemains) {
  pds::test::TempDir dir("footprint_null");
  const auto bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
  const auto base = pds::dynamics::loadScenario(kSource / "config/v132.yaml");
  for (const auto& f : pds_foreign::caseFootprint(bench, benchCase(bench, "null_effect"), base, dir.path())) {
    EXPECT_LT(f.footprint, 1e-20 * f.mismatch) << f.trim;
    EXPECT_GT(f.mismatch, 1.0) << f.trim << ": the foreign model differs from ours in form";
    EXPECT_EQ(f.settled_with_deg, f.settled_without_deg);
    EXPECT_TRUE(f.in_band) << f.trim;
  }
}

TEST(BenchFootprint, GrowsWithTheEffectsSize) {
  pds::test::TempDir dir("footprint_lag");
  const auto bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
  const auto base = pds::dynamics::loadScenario(kSource / "config/v132.yaml");
  pds_foreign::BenchCase c = benchCase(bench, "inflation_lag");
  double previous = 0.0;
  for (double delay_s : {0.2, 0.4, 0.8}) {
    c.effects["fill_delay_s"] = delay_s;
    const auto low = pds_foreign::caseFootprint(bench, c, base, dir.path() / std::to_string(delay_s)).front();
    EXPECT_GT(low.footprint, previous) << "fill delay " << delay_s << " s";
    previous = low.footprint;
  }
}

// The foreign model biases its recorded wind while its own vehicle alpha is above 70 deg (a logistic
// edge 3 deg wide); ours models it as a step at 70 deg. Our model's first stage pitches over 0.6 s
// before the foreign one, so switching the bias with the model's alpha misses most of it; switched
// with the flight's reduced alpha (the record's inputs), the truth's bias must take back more than
// half of the cost the effect adds to the low drop, and more than the model's switch does.
TEST(BenchFootprint, WindBiasSwitchedByTheFlightsAlphaTakesBackMostOfIt) {
  namespace an = pds::analysis;
  pds::test::TempDir dir("footprint_wind");
  const auto bench = pds_foreign::readBench(kSource / "test/foreign/bench_larger.yaml");
  const auto base = pds::dynamics::loadScenario(kSource / "config/v132.yaml");
  pds_foreign::BenchCase c = benchCase(bench, "wind_estimate_error_x16");
  c.drops.resize(1);  // the low drop: its first stage holds the vehicle alpha above 70 deg for 2 s
  ASSERT_EQ(c.drops.front().trim, "low");
  const pds_foreign::CaseTwins twins = pds_foreign::generateTwins(bench, c, dir.path());
  const an::CompareOptions o = an::diagnosisCompareOptions();
  const an::DiagnosisFlight flight =
      an::prepareDiagnosisFlight(base, pds::replay::readDropRecord(twins.with_dir / twins.with[0].name), o);
  const an::DiagnosisFlight plain =
      an::prepareDiagnosisFlight(base, pds::replay::readDropRecord(twins.without_dir / twins.without[0].name), o);

  const double az_rad = pds_foreign::dropInitial(c.drops.front()).azimuth_deg * M_PI / 180.0;
  const double bias_mps = c.effects.at("fads_wind_bias_mps");
  pds::dynamics::Scenario with_truth = flight.scenario;  // as the diagnosis adds a candidate
  with_truth.effects.push_back(
      {"wind_estimate_error", {{"bias_n_mps", bias_mps * std::cos(az_rad)}, {"bias_e_mps", bias_mps * std::sin(az_rad)}}});
  an::FlightTarget model_switched = flight.target;  // the same record without the flight's alpha as an input
  auto inputs = std::make_shared<pds::dynamics::FlightInputs>(*flight.target.inputs);
  inputs->vehicle_alpha_rad = {};
  model_switched.inputs = inputs;

  const double cost = an::evaluateModel(flight.scenario, {}, flight.target, o).cost;
  const double added = cost - an::evaluateModel(plain.scenario, {}, plain.target, o).cost;
  const double by_flight = cost - an::evaluateModel(with_truth, {}, flight.target, o).cost;
  const double by_model = cost - an::evaluateModel(with_truth, {}, model_switched, o).cost;
  ASSERT_GT(added, 0.0);
  EXPECT_GT(by_flight, 0.5 * added) << "the effect adds " << added << "; switched by the flight's alpha the truth takes back "
                                    << by_flight << ", by the model's " << by_model;
  EXPECT_GT(by_flight, by_model);
}
}  // namespace
