// The candidate judge's in-sample fit on a pair from the foreign model: the bench's stage-2 drag
// spike case, judged in the segmented view with the one candidate that models it. The joint fit
// starts from the scan's best start; there, on this pair, it stopped in a local minimum (duration
// 4.10 s against a truth of 2 s, its 95 % interval +-1.03 s) that each held-out fit, started from its
// own flight's best start, had gone past (1.66 s and 1.97 s, both lower on the two flights
// together). The in-sample estimate must be the lowest cost the judge found: restarted from the
// held-out estimates, its 95 % intervals must hold the truth the bench manifest states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../unit/diagnosis_test_support.hpp"
#include "../unit/temp_dir_support.hpp"
#include "foreign_bench.hpp"
#include "pds_analysis/report/diagnosis_output.hpp"
#include "pds_replay/drop_record.hpp"

namespace fs = std::filesystem;
using namespace pds;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;
constexpr double kZ95 = 1.959964;  // two-sided 95 % normal quantile
}  // namespace

TEST(ForeignJointFit, TheDragSpikesIntervalsHoldTheBenchTruth) {
  const test::TempDir dir("joint_fit");
  const pds_foreign::Bench bench = pds_foreign::readBench(kSource / "test/foreign/bench.yaml");
  const pds_foreign::BenchCase* spike = nullptr;
  for (const auto& c : bench.cases)
    if (c.id == "stage_drag_spike") spike = &c;
  ASSERT_NE(spike, nullptr);
  const auto drops = pds_foreign::generateCase(bench, *spike, dir.path());
  const dynamics::Scenario base = dynamics::loadScenario(kSource / "config/v132.yaml");
  analysis::DiagnosisOptions opt;
  opt.domain = analysis::DiagnosisDomain::kSegmented;
  opt.threads = 2;
  std::vector<analysis::DiagnosisFlight> flights;
  for (const auto& d : drops)
    flights.push_back(analysis::prepareDiagnosisFlight(base, replay::readDropRecord(dir.path() / d.name), opt.compare));
  opt.candidates = test::onlyCandidate("stage_drag_spike", "stage_drag_spike(stage=2)");
  ASSERT_EQ(opt.candidates.size(), 1u);

  const analysis::DiagnosisResult r = analysis::diagnose(flights, opt);
  ASSERT_EQ(r.ranking.size(), 1u);
  const analysis::CandidateVerdict& v = r.ranking.front();
  ASSERT_FALSE(v.failed) << v.failure;
  EXPECT_EQ(v.held_out_estimates.size(), 2u) << "each flight sees the spike: two held-out fits";
  for (const analysis::ParameterEstimate& p : v.params) {
    const double truth = spike->comparable.at("stage_drag_spike." + p.name);
    ASSERT_TRUE(std::isfinite(p.std_error)) << p.name;
    EXPECT_LE(std::abs(p.value - truth), kZ95 * p.std_error)
        << p.name << " = " << p.value << " +- " << kZ95 * p.std_error << " (95 %), truth " << truth;
    std::printf("%s = %.4g +- %.3g (95 %%), truth %.4g\n", p.name.c_str(), p.value, kZ95 * p.std_error, truth);
  }
  // diagnosis.json names each held-out fit's training flight and its values.
  const nlohmann::json j = analysis::candidateJson(v, r.flight_names);
  ASSERT_EQ(j.at("held_out_estimates").size(), v.held_out_estimates.size());
  for (std::size_t i = 0; i < v.held_out_estimates.size(); ++i) {
    const nlohmann::json& e = j["held_out_estimates"][i];
    EXPECT_EQ(e.at("trained_on").at(0), r.flight_names.at(v.held_out_estimates[i].trained_on.at(0)));
    for (std::size_t k = 0; k < v.params.size(); ++k)
      EXPECT_DOUBLE_EQ(e.at("params").at(v.params[k].name).get<double>(), v.held_out_estimates[i].values.at(k));
  }
  std::printf("in sample %.1f %%, held out %.1f %%, restarted from a held-out estimate: %s\n", v.cost_reduction_pct,
              v.held_out_reduction_pct, v.restarted_from_held_out ? "yes" : "no");
}
