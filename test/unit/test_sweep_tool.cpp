// pds_sweep as a program: the same table whatever the number of MPI ranks, resuming after an
// interruption (--stop-after, SIGINT, a cut-off last line), refusing bad studies, writing the report.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <set>
#include <thread>

namespace fs = std::filesystem;

#include "tool_process_support.hpp"

namespace {
#if defined(__SANITIZE_ADDRESS__)
// Sanitized runs: OpenMPI keeps what MPI_Init and its plugins allocate until the ranks exit, and
// LeakSanitizer reports it from frames in plugins already unloaded (no suppression can name them):
// leak checks are off in the MPI ranks, every other ASan and UBSan check stays on.
constexpr const char* kRankSanitizerEnv = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
#else
constexpr const char* kRankSanitizerEnv = "";
#endif
using pds::test::slurp;
const std::string kSource = PDS_SOURCE_DIR;
const std::string kExe = PDS_SWEEP_EXE;
const std::string kMpiexec = PDS_MPIEXEC;


struct Outcome {
  int status;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& args, const fs::path& log) {
  const std::string cmd = args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

class SweepTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pds_sweep_tool_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string sweep(const std::string& study, const std::string& out, const std::string& extra = "") const {
    return kExe + " --model " + kSource + "/config/v132.yaml --study " + kSource + "/test/sweep/" + study + " --out " +
           (dir_ / out).string() + " --no-report " + extra;
  }
  std::string mpirun(int ranks) const {
    return std::string(kRankSanitizerEnv) +
           "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 " + kMpiexec +
           " -np " + std::to_string(ranks) + " ";
  }
  Outcome go(const std::string& cmd, const std::string& name) const { return run(cmd, dir_ / (name + ".log")); }
  std::string table(const std::string& out) const { return slurp(dir_ / out / "results.csv"); }

  fs::path dir_;
};
}  // namespace

TEST_F(SweepTool, OneAndTwoMpiRanksGiveIdenticalTables) {
  if (kMpiexec.empty()) GTEST_SKIP() << "pds was built without MPI (install libopenmpi-dev openmpi-bin)";
  const Outcome one = go(mpirun(1) + sweep("mpi_small.yaml", "np1"), "np1");
  ASSERT_EQ(one.status, 0) << one.output;
  // Rounds of 2 runs: several gathers, and each rank gets runs of every kind.
  const Outcome two = go(mpirun(2) + sweep("mpi_small.yaml", "np2", "--round 2 --threads 1"), "np2");
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_NE(two.output.find("MPI: 2 ranks"), std::string::npos) << two.output;
  const Outcome plain = go(sweep("mpi_small.yaml", "plain"), "plain");
  ASSERT_EQ(plain.status, 0) << plain.output;
  const std::string t1 = table("np1");
  ASSERT_NE(std::count(t1.begin(), t1.end(), '\n'), 0);
  EXPECT_EQ(std::count(t1.begin(), t1.end(), '\n'), 13);  // header + 12 runs
  EXPECT_EQ(table("np2"), t1);
  EXPECT_EQ(table("plain"), t1);
}

TEST_F(SweepTool, ResumeAfterAStopGivesTheUninterruptedTable) {
  const Outcome whole = go(sweep("mc_small.yaml", "whole"), "whole");
  ASSERT_EQ(whole.status, 0) << whole.output;

  const Outcome first = go(sweep("mc_small.yaml", "parts", "--threads 1 --stop-after 5"), "first");
  EXPECT_EQ(first.status, 130) << first.output;
  EXPECT_FALSE(fs::exists(dir_ / "parts")) << "no half-written output";
  const std::string log = slurp(dir_ / "parts.partial" / "runs.jsonl");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 5);  // header and 5 runs

  const Outcome second = go(sweep("mc_small.yaml", "parts", "--threads 2"), "second");
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("resumed 5 finished runs"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("16 runs (11 run now)"), std::string::npos) << second.output;
  EXPECT_EQ(table("parts"), table("whole"));
  EXPECT_FALSE(fs::exists(dir_ / "parts.partial"));
}

TEST_F(SweepTool, ALastLineCutShortIsRunAgain) {
  const Outcome whole = go(sweep("mc_small.yaml", "whole"), "whole");
  ASSERT_EQ(whole.status, 0) << whole.output;
  ASSERT_EQ(go(sweep("mc_small.yaml", "parts", "--threads 1 --stop-after 3"), "first").status, 130);
  std::ofstream(dir_ / "parts.partial" / "runs.jsonl", std::ios::app) << "{\"run\": 9, \"status\": \"o";
  const Outcome second = go(sweep("mc_small.yaml", "parts"), "second");
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("resumed 3 finished runs"), std::string::npos) << second.output;
  EXPECT_EQ(table("parts"), table("whole"));
}

TEST_F(SweepTool, ResumingWithMoreRanksGivesTheSameTable) {
  if (kMpiexec.empty()) GTEST_SKIP() << "pds was built without MPI";
  const Outcome whole = go(sweep("mpi_small.yaml", "whole"), "whole");
  ASSERT_EQ(whole.status, 0) << whole.output;
  ASSERT_EQ(go(sweep("mpi_small.yaml", "parts", "--threads 1 --stop-after 4"), "first").status, 130);
  const Outcome second = go(mpirun(2) + sweep("mpi_small.yaml", "parts", "--round 3 --threads 1"), "second");
  ASSERT_EQ(second.status, 0) << second.output;
  EXPECT_NE(second.output.find("resumed 4 finished runs"), std::string::npos) << second.output;
  EXPECT_EQ(table("parts"), table("whole"));
}

TEST_F(SweepTool, AnotherStudyDoesNotResumeAForeignLog) {
  ASSERT_EQ(go(sweep("mc_small.yaml", "out", "--threads 1 --stop-after 2"), "first").status, 130);
  const Outcome other = go(sweep("mpi_small.yaml", "out"), "other");
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("belongs to another study"), std::string::npos) << other.output;
  const Outcome fresh = go(sweep("mpi_small.yaml", "out", "--fresh"), "fresh");
  EXPECT_EQ(fresh.status, 0) << fresh.output;
}

TEST_F(SweepTool, SigintFinishesTheRunsInProgressAndLeavesAConsistentLog) {
  const fs::path log = dir_ / "out.partial" / "runs.jsonl";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "exec " + sweep("long.yaml", "out", "--threads 2 --quiet") + " > " +
                            (dir_ / "child.log").string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // Wait (bounded) until some runs are logged, then interrupt.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    const std::string text = slurp(log);
    if (std::count(text.begin(), text.end(), '\n') >= 4) break;
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0) << "the sweep ended before it could be interrupted";
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "no run was logged";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(dir_ / "child.log");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // Every line is whole: the header, then distinct runs.
  std::istringstream lines(slurp(log));
  std::string line;
  std::set<long> runs;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(nlohmann::json::parse(line)["format"], "pds-sweep-log/1");
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_TRUE(runs.insert(j["run"].get<long>()).second);
    EXPECT_EQ(j["status"], "ok");
  }
  EXPECT_GE(runs.size(), 3u);
  EXPECT_LT(runs.size(), 2001u);
}

TEST_F(SweepTool, ABadStudyIsRefusedWithTheFileAndKey) {
  const fs::path bad = dir_ / "bad.yaml";
  std::ofstream(bad) << "format: pds-study/1\ngrid:\n  initial.pitch_deg: {values: [0]}\nmonte_carlo: {samples: 1}\n";
  std::ofstream(dir_ / "bad_dist.yaml") << "format: pds-study/1\nmonte_carlo:\n  samples: 4\n  seed: 1\n  parameters:\n"
                                           "    initial.roll_deg: {distribution: triangular, low: 0, high: 1}\n";
  for (const auto& [file, key] : {std::pair<std::string, std::string>{"bad.yaml", "key monte_carlo"},
                                  {"bad_dist.yaml", "key monte_carlo.parameters.initial.roll_deg.distribution"}}) {
    const Outcome o = go(kExe + " --model " + kSource + "/config/v132.yaml --study " + (dir_ / file).string() +
                             " --out " + (dir_ / "never").string(),
                         "bad");
    EXPECT_EQ(o.status, 2) << o.output;
    EXPECT_NE(o.output.find((dir_ / file).string()), std::string::npos) << o.output;
    EXPECT_NE(o.output.find(key), std::string::npos) << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "never"));
    EXPECT_FALSE(fs::exists(dir_ / "never.partial"));
  }
}

TEST_F(SweepTool, TheReportHasTheTrimMapRangesLoadsAndCombinedComparison) {
  const Outcome o = go(kExe + " --model " + kSource + "/config/v132.yaml --study " + kSource +
                           "/test/sweep/report.yaml --out " + (dir_ / "rep").string(),
                       "report");
  ASSERT_EQ(o.status, 0) << o.output;
  for (const char* f : {"report.html", "results.csv", "summary.json", "study.yaml", "plots/trim_map_base.png",
                        "plots/trim_map_combined.png", "plots/range_0.png", "plots/range_1.png", "plots/loads_0.png",
                        "plots/loads_1.png", "plots/combined.png"})
    EXPECT_TRUE(fs::exists(dir_ / "rep" / f)) << f;
  const std::string html = slurp(dir_ / "rep" / "report.html");
  EXPECT_NE(html.find("plots/trim_map_base.png"), std::string::npos);
  EXPECT_NE(html.find("Combined stages"), std::string::npos);
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir_ / "rep" / "summary.json"));
  EXPECT_EQ(summary["runs"], 12);
  EXPECT_TRUE(summary.contains("combined_comparison"));
#if PDS_SWEEP_HDF5
  const std::string h5 = slurp(dir_ / "rep" / "results.h5");
  EXPECT_EQ(h5.substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));
#endif
}
