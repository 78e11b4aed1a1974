// One verdict from two views (view_combination.hpp): the calibration's combined null read from
// the two views' per-candidate gains, the combined gain (a view's loss counts 0, a gain one view
// alone shows counts half), the ranking and significance it gives, and when a run combines at all.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "pds_analysis/identification/null_calibration.hpp"
#include "pds_analysis/identification/view_combination.hpp"
#include "pds_common/input_error.hpp"
#include "temp_dir_support.hpp"

namespace pds {
namespace {

using analysis::DiagnosisDomain;

const std::string kHead =
    "format: pds-null-calibration/1\ndomain: segmented\nsegment_window_s: 8\nparafoil_pitch: true_parafoil_pitch\n"
    "largest_held_out_pct: [12, 20, 9]\nheld_out_pct: {a: [12, -40, 9], b: [3, 20, 1]}\n";

TEST(ViewCombination, CombinedGainClampsEachViewAndAverages) {
  EXPECT_DOUBLE_EQ(analysis::combinedHeldOut(40.0, 20.0), 30.0);
  EXPECT_DOUBLE_EQ(analysis::combinedHeldOut(40.0, -300.0), 20.0) << "a view's loss counts 0, not against";
  EXPECT_DOUBLE_EQ(analysis::combinedHeldOut(40.0, NAN), 20.0) << "a view that did not judge it: half the evidence";
  EXPECT_DOUBLE_EQ(analysis::combinedHeldOut(250.0, 250.0), analysis::kHeldOutClip_pct);
}

TEST(ViewCombination, ReaderComputesTheCombinedNullPerPair) {
  const test::TempDir dir("view_combination");
  const std::string path = (dir.path() / "cal.yaml").string();
  std::ofstream(path) << kHead << "second_view: trajectory\nsecond_view_held_out_pct: {a: [8, 30, -500], b: [40, 0, 5], c: [90, 90, 90]}\n";
  const analysis::NullCalibration c = analysis::loadNullCalibration(path);
  ASSERT_TRUE(c.second_view.has_value());
  EXPECT_EQ(*c.second_view, DiagnosisDomain::kTrajectory);
  const std::vector<double> a{10.0, 15.0, 4.5}, b{21.5, 10.0, 3.0};
  EXPECT_EQ(c.combined_held_out_pct.at("a"), a);
  EXPECT_EQ(c.combined_held_out_pct.at("b"), b);
  EXPECT_EQ(c.combined_held_out_pct.count("c"), 0u) << "judged by one view only: not part of the combined null";
  EXPECT_EQ(c.largest_combined_held_out_pct, (std::vector<double>{21.5, 15.0, 4.5}));
  EXPECT_EQ(&analysis::verdictNull(c, true), &c.largest_combined_held_out_pct);
  EXPECT_EQ(&analysis::verdictNull(c, false), &c.largest_held_out_pct);
}

TEST(ViewCombination, ReaderNamesTheKey) {
  const test::TempDir dir("view_combination_errors");
  const std::string path = (dir.path() / "cal.yaml").string();
  const std::pair<std::string, std::string> cases[] = {
      {"second_view: segmented\nsecond_view_held_out_pct: {a: [1, 2, 3]}\n", "second_view"},
      {"second_view: sideways\nsecond_view_held_out_pct: {a: [1, 2, 3]}\n", "second_view"},
      {"second_view: trajectory\nsecond_view_held_out_pct: {a: [1, 2]}\n", "second_view_held_out_pct.a"},
      {"second_view: trajectory\nsecond_view_held_out_pct: {z: [1, 2, 3]}\n", "second_view_held_out_pct"},
      {"second_view: trajectory\n", "second_view_held_out_pct"},
  };
  for (const auto& [text, key] : cases) {
    std::ofstream(path) << kHead << text;
    try {
      analysis::loadNullCalibration(path);
      FAIL() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cal.yaml"), std::string::npos) << e.what();
    }
  }
}

analysis::CandidateVerdict judged(const std::string& label, double held_out_pct, std::size_t parameters = 1) {
  analysis::CandidateVerdict v;
  v.candidate.label = label;
  v.candidate.fitted.resize(parameters);
  v.held_out_reduction_pct = held_out_pct;
  v.score = held_out_pct - 2.0 * static_cast<double>(parameters);
  return v;
}

analysis::DiagnosisOptions combining() {
  analysis::DiagnosisOptions o;
  o.domain = DiagnosisDomain::kSegmented;
  o.witness = DiagnosisDomain::kTrajectory;
  analysis::NullCalibration c;
  c.domain = DiagnosisDomain::kSegmented;
  c.second_view = DiagnosisDomain::kTrajectory;
  c.largest_held_out_pct = {30.0, 34.0, 28.0, 33.0};
  c.largest_combined_held_out_pct = {12.0, 15.0, 10.0, 14.0};
  c.combined_held_out_pct["spike"] = {1.0, 2.0, 1.0, 3.0};
  o.calibration = c;
  return o;
}

TEST(ViewCombination, RanksAndJudgesByTheCombinedGain) {
  const analysis::DiagnosisOptions o = combining();
  ASSERT_TRUE(analysis::combinesViews(o));
  analysis::DiagnosisResult first, second;
  second.domain = DiagnosisDomain::kTrajectory;
  second.cost_before = 4000.0;
  first.ranking = {judged("lift", 40.0), judged("spike", 14.0, 2), judged("lag", 20.0)};
  second.ranking = {judged("spike", 50.0, 2), judged("lift", -400.0)};  // lag not judged there
  analysis::combineViews(first, second, o);
  ASSERT_EQ(first.ranking.size(), 3u);
  EXPECT_EQ(first.ranking[0].candidate.label, "spike") << "both views' evidence beats one view's larger gain";
  EXPECT_DOUBLE_EQ(first.ranking[0].combined_held_out_pct, 32.0);
  EXPECT_DOUBLE_EQ(first.ranking[0].second_view_held_out_pct, 50.0);
  EXPECT_DOUBLE_EQ(first.ranking[0].score, 28.0) << "the combined gain less 2 points per parameter";
  EXPECT_EQ(first.ranking[1].candidate.label, "lift");
  EXPECT_DOUBLE_EQ(first.ranking[1].combined_held_out_pct, 20.0);
  EXPECT_TRUE(std::isnan(first.ranking[2].second_view_held_out_pct));
  EXPECT_DOUBLE_EQ(first.ranking[2].combined_held_out_pct, 10.0);
  const double bound = analysis::predictiveBound(o.calibration->largest_combined_held_out_pct, o.false_alarm_rate);
  for (const analysis::CandidateVerdict& v : first.ranking) {
    EXPECT_NEAR(v.null_probability_any, analysis::predictiveExceedance(o.calibration->largest_combined_held_out_pct, v.combined_held_out_pct), 1e-15);
    EXPECT_EQ(v.significant, v.combined_held_out_pct > bound) << v.candidate.label;
  }
  EXPECT_TRUE(first.ranking[0].significant);
  EXPECT_FALSE(first.ranking[2].significant) << "lag's 20 % in one view is 10 % combined: below the bound " << bound;
  EXPECT_TRUE(std::isfinite(first.ranking[0].null_probability)) << "its own combined null is in the calibration";
  EXPECT_TRUE(std::isnan(first.ranking[1].null_probability));
  ASSERT_TRUE(first.combined_with.has_value());
  EXPECT_EQ(*first.combined_with, DiagnosisDomain::kTrajectory);
  EXPECT_DOUBLE_EQ(first.second_view_cost_before, 4000.0);
}

TEST(ViewCombination, OnlyWithACalibrationOfBothViews) {
  analysis::DiagnosisOptions o = combining();
  o.witness = DiagnosisDomain::kEquationError;
  EXPECT_FALSE(analysis::combinesViews(o)) << "the witness is not the calibration's second view";
  o = combining();
  o.witness.reset();
  EXPECT_FALSE(analysis::combinesViews(o));
  o = combining();
  o.calibration->second_view.reset();
  EXPECT_FALSE(analysis::combinesViews(o)) << "a calibration of one view";
  o = combining();
  o.calibration.reset();
  EXPECT_FALSE(analysis::combinesViews(o));
  analysis::DiagnosisResult a, b;
  EXPECT_THROW(analysis::combineViews(a, b, o), std::invalid_argument);
  const analysis::DiagnosisOptions w = analysis::secondViewOptions(combining());
  EXPECT_EQ(w.domain, DiagnosisDomain::kTrajectory);
  EXPECT_FALSE(w.calibration.has_value());
  EXPECT_FALSE(w.witness.has_value());
  EXPECT_FALSE(w.locate_leader);
}

}  // namespace
}  // namespace pds
