// Ctrl-C on the long jobs: pds_fit and pds_diagnose, run as processes on a bundled flight, get
// SIGINT once their work is under way (their first progress line after reading the flight). They
// must exit with 130 (not a crash), leave a previous output in the same --out byte-identical, or no
// output at all in a fresh one, and no temporary or staging file. (pds_sweep's Ctrl-C and resume:
// test_sweep_tool.cpp.)
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using pds::test::filesUnder;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;
constexpr int kExitInterrupted = 130;

class InterruptLongJobs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pds_interrupt_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string flight() { return (kSource / "data/synthetic/p3d5_like_flight").string(); }

  // Starts `tool`, waits (bounded) until its log shows `marker`, sends SIGINT, and waits for it.
  pds::test::ToolRun interruptAfter(const std::string& tool, const std::vector<std::string>& args,
                                    const std::string& marker, const std::string& tag) {
    const fs::path log = dir_ / (tag + ".log");
    const pid_t pid = pds::test::startTool(tool, args, log);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (pds::test::slurp(log).find(marker) == std::string::npos) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << tool << " ended before it could be interrupted:\n" << pds::test::slurp(log);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, pds::test::slurp(log)};
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ADD_FAILURE() << tool << " never printed '" << marker << "':\n" << pds::test::slurp(log);
        return pds::test::waitTool(pid, log);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(::kill(pid, SIGINT), 0);
    return pds::test::waitTool(pid, log);
  }

  // A complete quick run into `out`, then a long run into the same `out` interrupted; then a long
  // run into a fresh directory interrupted.
  void check(const std::string& tool, const std::vector<std::string>& quick, const std::vector<std::string>& slow,
             const std::string& marker) {
    const fs::path out = dir_ / "out";
    std::vector<std::string> args = quick;
    args.insert(args.end(), {"--out", out.string()});
    const pds::test::ToolRun first = pds::test::runTool(tool, args, dir_ / "quick.log");
    ASSERT_EQ(first.status, 0) << first.output;
    const auto before = filesUnder(out);
    ASSERT_FALSE(before.empty());

    args = slow;
    args.insert(args.end(), {"--out", out.string()});
    const pds::test::ToolRun again = interruptAfter(tool, args, marker, "again");
    EXPECT_EQ(again.status, kExitInterrupted) << again.output;
    EXPECT_NE(again.output.find("interrupted: kept previous output"), std::string::npos) << again.output;
    const auto after = filesUnder(out);
    EXPECT_EQ(after.size(), before.size());
    EXPECT_TRUE(after == before) << "the previous output changed";

    const fs::path fresh = dir_ / "fresh" / "out";
    args = slow;
    args.insert(args.end(), {"--out", fresh.string()});
    const pds::test::ToolRun interrupted = interruptAfter(tool, args, marker, "fresh");
    EXPECT_EQ(interrupted.status, kExitInterrupted) << interrupted.output;
    EXPECT_NE(interrupted.output.find("interrupted: no output written"), std::string::npos) << interrupted.output;
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_FALSE(fs::exists(fresh.parent_path())) << "not even its parent directory is made before the end";
    EXPECT_EQ(pds::test::leftovers(dir_), std::vector<std::string>{});
  }

  fs::path dir_;
};
}  // namespace

TEST_F(InterruptLongJobs, PdsFitKeepsThePreviousOutputOrWritesNothing) {
  const std::vector<std::string> common{"--model", (kSource / "config/v132.yaml").string(), "--flight", flight(),
                                        "--no-plots", "--threads", "2"};
  std::vector<std::string> quick = common, slow = common;
  quick.insert(quick.end(), {"--coefficients", "CL@10deg", "--max-iterations", "1"});
  // Every visited entry (a Jacobian of a dozen columns per iteration): far longer than the wait.
  slow.insert(slow.end(), {"--max-iterations", "25"});
  check("pds_fit", quick, slow, "prior cost");
}

TEST_F(InterruptLongJobs, PdsDiagnoseKeepsThePreviousOutputOrWritesNothing) {
  const std::vector<std::string> common{"--model", (kSource / "config/v132.yaml").string(), "--flight", flight(),
                                        "--threads", "2"};
  std::vector<std::string> quick = common, slow = common;
  quick.insert(quick.end(), {"--effects", "pitch_damping", "--max-iterations", "1"});
  slow.insert(slow.end(), {"--effects", "stage_lift_loss", "pitch_damping", "inflation_lag"});  // 7 candidates
  check("pds_diagnose", quick, slow, "trying");
}
