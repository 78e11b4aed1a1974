// The two shared records (an independent model holding a stage-1 lift loss and a stage-2 drag
// rise, ../shared/data/README.md) give, in two rounds, those two effects.
#include <gtest/gtest.h>

#include <filesystem>

#include "pds_analysis/diagnosis.hpp"

using namespace pds;

TEST(Diagnosis, SharedRecordsGiveTheirTwoEffectsInTwoRounds) {
  const std::string data = std::string(PDS_SHARED_DIR) + "/data";
  if (!std::filesystem::exists(data + "/p3d5_like.csv")) GTEST_SKIP() << "no ../shared/data here";
  dynamics::Scenario base = dynamics::loadScenario(std::string(PDS_SOURCE_DIR) + "/config/v132.yaml");
  analysis::DiagnosisOptions opt;
  std::vector<std::string> found;
  for (int round = 0; round < 2; ++round) {
    std::vector<analysis::DiagnosisFlight> flights;
    for (const char* n : {"p3d5_like", "p3d3_like"})
      flights.push_back(analysis::prepareDiagnosisFlight(base, replay::readDropRecord(data + "/" + n), opt.compare));
    const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
    ASSERT_EQ(r.verdict, "effect_found") << "round " << round + 1 << ": " << r.explanation;
    const analysis::CandidateVerdict& lead = r.ranking.front();
    found.push_back(lead.candidate.label);
    std::vector<double> x;
    for (const auto& p : lead.params) x.push_back(p.value);
    base.effects.push_back(lead.candidate.spec(x));
  }
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::string>{"stage_drag_spike(stage=2)", "stage_lift_loss(stage=1)"}));
}
