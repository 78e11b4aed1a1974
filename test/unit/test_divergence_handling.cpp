// Faults: a simulation that diverges stops with the time, stage and state that went bad, and the
// batch tools report it and go on. pds_sim (a process) exits non-zero and writes nothing;
// Levenberg-Marquardt counts a trial it cannot evaluate as an infinite cost, rejects the step,
// raises lambda and still converges; an aero fit whose parameter space partly tumbles skips the
// diverging starts and trials and reports them; a sweep records its diverging runs as diverged,
// with the reason, and completes the others. Tables and scenarios: test/divergence/.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <regex>

#include "diagnosis_test_support.hpp"
#include "pds_analysis/identification/aero_fit.hpp"
#include "pds_analysis/report/aero_fit_output.hpp"
#include "pds_analysis/numerics/levenberg_marquardt.hpp"
#include "table_test_support.hpp"
#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using namespace pds;

namespace {
using pds::test::entryNamed;
const fs::path kSource = PDS_SOURCE_DIR;
const fs::path kFaults = kSource / "test" / "divergence";

class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("pds_divergence_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

TEST(DivergenceHandling, TheTumblingTableDivergesInProcessWithTimeStageAndState) {
  const dynamics::Scenario s = dynamics::loadScenario(kFaults / "tumbling_canopy.yaml");
  try {
    dynamics::Simulator(s).run();
    FAIL() << "the tumbling table flew";
  } catch (const dynamics::SimulationError& e) {
    EXPECT_GT(e.t_s(), s.release_time_s);
    EXPECT_LT(e.t_s(), s.release_time_s + s.duration_s);
    EXPECT_GE(e.stage(), 0);
    EXPECT_FALSE(e.badState().empty());
  }
}

TEST(DivergenceHandling, PdsSimStopsNamingTimeStageAndStateAndWritesNothing) {
  TempDir tmp("sim");
  const fs::path out = tmp.path() / "out";
  const test::ToolRun r =
      test::runTool("pds_sim", {(kFaults / "tumbling_canopy.yaml").string(), "--out", out.string()}, tmp.path() / "log");
  EXPECT_EQ(r.status, 1) << r.output;
  // e.g. "simulation 'tumbling_canopy' diverged at t = 1.12 s in stage 1: state airspeed_mps = 475 exceeds 400 m/s"
  EXPECT_TRUE(std::regex_search(r.output, std::regex("diverged at t = [0-9.]+ s in stage [1-5]: state [a-z_]+[a-z0-9_]* = ")))
      << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a diverged run writes no file, not even its directory";
}

// r(x) = exp(x) - e, minimum at x = 1. From x = -3 the Gauss-Newton step goes to x of about 50,
// where the "model" cannot be evaluated (x > 5): that trial must count as an infinite cost.
TEST(DivergenceHandling, LevenbergMarquardtRejectsATrialItCannotEvaluateAndConverges) {
  analysis::LmProblem p;
  p.names = {"x"};
  p.x0 = {-3.0};
  p.lower = {-10.0};
  p.upper = {100.0};
  p.fd_step = {1e-6};
  int refused = 0;
  p.residuals = [&](const std::vector<double>& x, std::vector<double>& r) {
    if (x[0] > 5.0) {
      ++refused;
      return false;
    }
    r = {std::exp(x[0]) - std::exp(1.0)};
    return true;
  };
  analysis::LmOptions o;
  o.threads = 1;
  o.initial_lambda = 1e-9;  // start as Gauss-Newton: the first step overshoots into the failing region
  o.max_iterations = 100;
  const analysis::LmResult res = analysis::levenbergMarquardt(p, o);
  std::cout << "LM: " << res.failed_evaluations << " trials refused, " << res.rejected_steps << " steps rejected, "
            << res.iterations << " iterations, x = " << res.x[0] << " (" << res.stop_reason << ")\n";
  EXPECT_GE(refused, 1);
  EXPECT_EQ(res.failed_evaluations, refused);
  EXPECT_GE(res.rejected_steps, 1);
  EXPECT_TRUE(res.converged) << res.stop_reason;
  EXPECT_NEAR(res.x[0], 1.0, 1e-3);
  EXPECT_TRUE(std::isfinite(res.cost));
}

// An aero fit of CM@100deg within [-1, 5] on a flight made with CM@100deg = 0.3: above about 3 the
// canopy tumbles (test/divergence/sweep_cm100.yaml). The random starts that land there are skipped,
// trials there count as infinite cost, and the fit still finds the truth and reports the faults.
TEST(DivergenceHandling, AFitWhoseParameterSpacePartlyDivergesConvergesAndReportsIt) {
  dynamics::Scenario base = dynamics::loadScenario(kFaults / "near_tumbling.yaml");
  const aero::TableEntry cm100 = entryNamed(base.aero, "CM@100deg");
  dynamics::Scenario truth = base;
  constexpr double kTruth = 0.3;
  truth.aero.setValue(cm100, kTruth);
  const analysis::FitFlight flight =
      analysis::prepareFitFlight(base, test::syntheticFlight(truth, {}, 21), analysis::CompareOptions{});
  analysis::FitBounds bounds = analysis::relativeFitBounds(base.aero, 0.3, 0.05);
  analysis::restrictFitBounds(bounds, base.aero, {"CM@100deg"});
  const std::vector<aero::TableEntry> entries = base.aero.entries();
  for (std::size_t e = 0; e < entries.size(); ++e)
    if (entries[e].name == "CM@100deg") bounds.lower[e] = -1.0, bounds.upper[e] = 5.0;

  analysis::AeroFitOptions o;
  o.starts = 4;  // the prior, then three random starts in [-1, 5]
  o.seed = 3;
  o.lm.threads = 1;
  o.lm.max_iterations = 15;
  const analysis::AeroFitResult r = analysis::fitAeroTable({flight}, base.aero, bounds, o);
  std::cout << "fit across the tumbling edge: " << r.diverged_starts << " starts skipped, " << r.diverged_trials
            << " trials diverged, " << r.rejected_steps << " steps rejected; CM@100deg " << r.table.value(cm100)
            << ", cost " << r.initial_cost << " -> " << r.final_cost << "\n";
  EXPECT_GE(r.diverged_starts + r.diverged_trials, 1) << "no start or trial reached the tumbling part";
  EXPECT_TRUE(std::isfinite(r.final_cost));
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_NEAR(r.table.value(cm100), kTruth, 0.1);

  analysis::AeroFitRun run;
  run.result = r;
  run.flight_names = {flight.target.name};
  const nlohmann::json j = analysis::aeroFitJson(run);
  EXPECT_EQ(j["faults"]["diverged_starts"].get<int>(), r.diverged_starts);
  EXPECT_EQ(j["faults"]["diverged_trials"].get<long>(), r.diverged_trials);
  EXPECT_EQ(j["faults"]["rejected_steps"].get<int>(), r.rejected_steps);
}

TEST(DivergenceHandling, ASweepRecordsDivergedRunsWithTheReasonAndCompletesTheOthers) {
  TempDir tmp("sweep");
  const fs::path out = tmp.path() / "out";
  const test::ToolRun r = test::runTool("pds_sweep",
                                        {"--model", (kFaults / "near_tumbling.yaml").string(), "--study",
                                         (kFaults / "sweep_cm100.yaml").string(), "--out", out.string(), "--no-report",
                                         "--threads", "2"},
                                        tmp.path() / "log");
  ASSERT_EQ(r.status, 0) << r.output;
  std::istringstream csv(test::slurp(out / "results.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_NE(line.find("status"), std::string::npos);
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NE(rows[i].find(",ok,"), std::string::npos) << rows[i];
    EXPECT_EQ(rows[i].find("nan"), std::string::npos) << rows[i];
  }
  for (std::size_t i = 2; i < 4; ++i) {
    EXPECT_NE(rows[i].find(",diverged,"), std::string::npos) << rows[i];
    EXPECT_TRUE(std::regex_search(rows[i], std::regex("diverged at t = [0-9.]+ s in stage [1-5]: state [a-z_]+")))
        << rows[i];
  }
  const nlohmann::json summary = nlohmann::json::parse(test::slurp(out / "summary.json"));
  EXPECT_EQ(summary["counts"]["base"]["diverged"].get<long>(), 2);
  EXPECT_EQ(summary["counts"]["base"]["total"].get<long>(), 4);
}
