// The trim refit (issue 15, section 4) on a pair from the foreign model: the bench's stage-1 lift
// loss case, where the effect the diagnosis finds, stage_lift_loss(stage=1) at the bench's factor,
// mends the high flight and flips the low one to the high trim. Refitting the table with the effect
// held must bring both back to their own trims with the error below the model as given on each
// flight; a table that may not move must be reported as the trim boundary, not kept.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../unit/temp_dir_support.hpp"
#include "foreign_bench.hpp"
#include "pds_analysis/identification/fit_basins.hpp"
#include "pds_analysis/identification/trim_refit.hpp"
#include "pds_replay/drop_record.hpp"

namespace fs = std::filesystem;
using namespace pds;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;

class TrimRefitOnTheLiftLossPair : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir("trim_refit");
    const pds_foreign::Bench bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
    const pds_foreign::BenchCase* lift = nullptr;
    for (const auto& c : bench.cases)
      if (c.id == "stage_lift_loss") lift = &c;
    ASSERT_NE(lift, nullptr);
    factor_ = lift->comparable.at("stage_lift_loss.factor");
    const auto drops = pds_foreign::generateCase(bench, *lift, dir_->path());
    base_ = new dynamics::Scenario(dynamics::loadScenario(kSource / "config/v132.yaml"));
    found_ = new dynamics::Scenario(*base_);
    found_->effects.push_back({"stage_lift_loss", {{"stage", 1.0}, {"factor", factor_}}});
    as_given_ = new std::vector<analysis::DiagnosisFlight>;
    with_found_ = new std::vector<analysis::DiagnosisFlight>;
    const analysis::DiagnosisOptions opt;
    for (const auto& d : drops) {
      as_given_->push_back(
          analysis::prepareDiagnosisFlight(*base_, replay::readDropRecord(dir_->path() / d.name), opt.compare));
      with_found_->push_back(analysis::rebaseDiagnosisFlight(as_given_->back(), *found_, opt.compare));
    }
  }
  static void TearDownTestSuite() {
    delete with_found_;
    delete as_given_;
    delete found_;
    delete base_;
    delete dir_;
  }
  static analysis::DiagnosisOptions options() {
    analysis::DiagnosisOptions o;
    o.threads = 2;
    return o;
  }
  static inline test::TempDir* dir_ = nullptr;
  static inline double factor_ = 0.0;
  static inline dynamics::Scenario *base_ = nullptr, *found_ = nullptr;
  static inline std::vector<analysis::DiagnosisFlight>*as_given_ = nullptr, *with_found_ = nullptr;
};
}  // namespace

TEST_F(TrimRefitOnTheLiftLossPair, TheFoundEffectFlipsTheLowFlightAsTheBenchSays) {
  ASSERT_EQ(as_given_->size(), 2u);
  EXPECT_FALSE((*as_given_)[0].flight_trim.high_trim);
  EXPECT_TRUE((*as_given_)[1].flight_trim.high_trim);
  EXPECT_EQ(analysis::flightsFlippedByFound(*as_given_, *with_found_), std::vector<std::size_t>{0});
  // Nothing flipped, nothing to refit.
  EXPECT_FALSE(analysis::refitForFlippedTrims(*as_given_, *as_given_, *base_, options()).has_value());
}

TEST_F(TrimRefitOnTheLiftLossPair, BringsEveryFlightToItsOwnTrimAndTheErrorFallsOnEach) {
  const auto refit = analysis::refitForFlippedTrims(*as_given_, *with_found_, *found_, options());
  ASSERT_TRUE(refit.has_value());
  EXPECT_EQ(refit->flipped, std::vector<std::size_t>{0});
  EXPECT_TRUE(refit->keeps_trims);
  EXPECT_LT(refit->fit_cost_after, refit->fit_cost_before);
  ASSERT_EQ(refit->flights.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const analysis::DiagnosisFlight& f = refit->flights[i];
    EXPECT_TRUE(f.inOwnTrim()) << f.target.name;
    EXPECT_TRUE(analysis::inFlightBasin(f.scenario, f.model_trim, f.flight_trim)) << f.target.name << ": pds_fit's basin rule";
    EXPECT_LT(f.cost_before, (*as_given_)[i].cost_before) << f.target.name << ": the model as given did better";
  }
  // The flipped flight is where the refit gains; the pair as a whole is better than with the effect alone.
  EXPECT_LT(refit->flights[0].cost_before + refit->flights[1].cost_before,
            (*with_found_)[0].cost_before + (*with_found_)[1].cost_before);
  // The effect is held: the refitted flights fly it.
  ASSERT_EQ(refit->flights[0].scenario.effects.size(), 1u);
  EXPECT_EQ(refit->flights[0].scenario.effects[0].id, "stage_lift_loss");
}

TEST_F(TrimRefitOnTheLiftLossPair, ATableThatCannotMoveIsReportedAsTheModelsTrimBoundary) {
  analysis::DiagnosisOptions o = options();
  o.refit_relative = 1e-7;
  o.refit_absolute_min = 1e-8;
  const auto refit = analysis::refitForFlippedTrims(*as_given_, *with_found_, *found_, o);
  ASSERT_TRUE(refit.has_value());
  EXPECT_FALSE(refit->keeps_trims);
  EXPECT_FALSE(refit->flights[0].inOwnTrim());
  EXPECT_GE(refit->starts_tried, 2) << "pds_fit's starts should have tried again before giving up";
}

TEST_F(TrimRefitOnTheLiftLossPair, NoEntryToRefitIsSaidNotThrown) {
  analysis::DiagnosisOptions o = options();
  o.refit_coefficients = {"CL@-20deg"};  // an alpha neither flight flies at
  const auto refit = analysis::refitForFlippedTrims(*as_given_, *with_found_, *found_, o);
  ASSERT_TRUE(refit.has_value());
  EXPECT_FALSE(refit->keeps_trims);
  EXPECT_NE(refit->failure.find("nothing can be identified"), std::string::npos) << refit->failure;
  EXPECT_EQ(refit->flights.size(), 2u);
}
