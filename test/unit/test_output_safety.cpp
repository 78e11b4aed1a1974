// Outputs and inputs you can trust (issue 14): the tools as real processes. A --out folder holding
// a user's file, or a --out that is a file, is refused and left byte for byte; a tool's own earlier
// output is replaced; file stems cannot leave --out; a Ctrl-C (or SIGTERM) leaves no staging and
// says what was kept; two sweeps on one --out: the second is refused.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <vector>

#include "pds_common/whole_line.hpp"
#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using pds::test::filesUnder;
using pds::test::leftovers;
using pds::test::runTool;
using pds::test::slurp;
using pds::test::ToolRun;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;
const std::string kShort = (kSource / "test/determinism/short_drop.yaml").string();
const std::string kUserText = "my notes: not written by pds\n";

// The short flight every tool here reads (made once by pds_sim).
class OutputSafety : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    suite_ = new pds::test::TempDir("output_safety");
    const ToolRun r = runTool("pds_sim", {kShort, "--out", (suite_->path() / "flight").string(), "--noise-seed", "3"},
                              suite_->path() / "flight.log");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    delete suite_;
    suite_ = nullptr;
  }
  static std::string flight() { return (suite_->path() / "flight" / "short_drop").string(); }

  const fs::path& dir() const { return tmp_.path(); }
  ToolRun run(const std::string& tool, const std::vector<std::string>& args, const std::string& tag = "run") {
    return runTool(tool, args, dir() / (tag + ".log"));
  }
  // Starts `tool`, waits (bounded) until `ready()` holds, sends `sig` and waits for the end.
  ToolRun interruptWhen(const std::string& tool, const std::vector<std::string>& args,
                        const std::function<bool()>& ready, int sig = SIGINT) {
    const fs::path log = dir() / "interrupted.log";
    const pid_t pid = pds::test::startTool(tool, args, log);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!ready()) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ADD_FAILURE() << tool << " ended before it could be interrupted:\n" << slurp(log);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ADD_FAILURE() << tool << " never got to the point to interrupt:\n" << slurp(log);
        return pds::test::waitTool(pid, log);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(::kill(pid, sig), 0);
    return pds::test::waitTool(pid, log);
  }
  static bool hasEntryLike(const fs::path& d, const std::string& part) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.path().filename().string().find(part) != std::string::npos) return true;
    return false;
  }

  static pds::test::TempDir* suite_;
  pds::test::TempDir tmp_{"output_safety_case"};
};
pds::test::TempDir* OutputSafety::suite_ = nullptr;

// The tools whose --out is a folder they replace, each with a quick run's arguments.
struct FolderTool {
  std::string tool;
  std::vector<std::string> args;
  std::string output_file;  // one file of its output
};

std::vector<FolderTool> folderTools(const std::string& flight) {
  return {
      {"pds_compare", {"--model", kShort, "--flight", flight}, "comparison.json"},
      {"pds_fit",
       {"--model", kShort, "--flight", flight, "--no-plots", "--coefficients", "CL@10deg", "--max-iterations", "1"},
       "fit.json"},
      {"pds_diagnose",
       {"--model", kShort, "--flight", flight, "--no-plots", "--effects", "pitch_damping", "--max-iterations", "1"},
       "diagnosis.json"},
      {"pds_sweep",
       {"--model", (kSource / "config/v132.yaml").string(), "--study", (kSource / "test/sweep/mc_small.yaml").string(),
        "--no-report", "--quiet", "--threads", "1"},
       "results.csv"},
  };
}

std::vector<std::string> with(std::vector<std::string> args, std::initializer_list<std::string> more) {
  args.insert(args.end(), more);
  return args;
}
}  // namespace

TEST_F(OutputSafety, EveryFolderToolRefusesAFolderWithAUsersFileAndAFileAndReplacesItsOwnOutput) {
  for (const FolderTool& t : folderTools(flight())) {
    SCOPED_TRACE(t.tool);
    // A folder holding a user's file: refused (exit 2, naming --out and the folder), left as it was.
    const fs::path user_dir = dir() / (t.tool + "_user");
    fs::create_directories(user_dir);
    std::ofstream(user_dir / "notes.txt") << kUserText;
    ToolRun r = run(t.tool, with(t.args, {"--out", user_dir.string()}));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--out " + user_dir.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("did not write"), std::string::npos) << r.output;
    EXPECT_EQ(filesUnder(user_dir), (std::map<std::string, std::string>{{"notes.txt", kUserText}}));

    // A regular file as --out: refused, unchanged.
    const fs::path user_file = dir() / (t.tool + "_file.txt");
    std::ofstream(user_file) << kUserText;
    r = run(t.tool, with(t.args, {"--out", user_file.string()}));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("is a file"), std::string::npos) << r.output;
    ASSERT_TRUE(fs::is_regular_file(user_file));
    EXPECT_EQ(slurp(user_file), kUserText);

    // Its own earlier output (stamped): replaced. A file taken out of it comes back.
    const fs::path own = dir() / (t.tool + "_own");
    r = run(t.tool, with(t.args, {"--out", own.string()}));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(own / ".pds-output"));
    ASSERT_TRUE(fs::remove(own / t.output_file));
    r = run(t.tool, with(t.args, {"--out", own.string()}));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(own / t.output_file));
    EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});
  }
}

TEST_F(OutputSafety, PdsSimAddsToAFolderButReplacesOnlyItsOwnFiles) {
  const fs::path out = dir() / "sim";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << kUserText;
  std::ofstream(out / "mine.csv") << kUserText;
  // A user's file where an output would go: refused, nothing changed.
  ToolRun r = run("pds_sim", {kShort, "--out", out.string(), "--name", "mine"});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mine.csv"), std::string::npos) << r.output;
  EXPECT_EQ(filesUnder(out).size(), 2u);
  EXPECT_EQ(slurp(out / "mine.csv"), kUserText);
  // The input scenario in --out under an output's name is not overwritten either.
  fs::copy_file(kShort, out / "short_drop.yaml");
  std::ofstream(out / "sd.yaml") << "format: pds-scenario/1\nbase: " << kShort << "\nname: short_drop\n";
  r = run("pds_sim", {(out / "sd.yaml").string(), "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(slurp(out / "short_drop.yaml"), slurp(kShort));
  fs::remove(out / "short_drop.yaml");

  // Beside other files: added, the others left alone; a noisy run's truth goes when rerun noiseless.
  r = run("pds_sim", {kShort, "--out", out.string(), "--name", "drop", "--noise-seed", "1"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "drop_truth.yaml"));
  r = run("pds_sim", {kShort, "--out", out.string(), "--name", "drop"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "drop_truth.yaml")) << "an old truth beside a noiseless record";
  for (const char* f : {"drop.csv", "drop.yaml", "drop_parafoil.csv", "drop_summary.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(slurp(out / "notes.txt"), kUserText);
  EXPECT_EQ(slurp(out / "mine.csv"), kUserText);
  EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});

  // --out that is a file: refused, unchanged.
  r = run("pds_sim", {kShort, "--out", (out / "notes.txt").string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(slurp(out / "notes.txt"), kUserText);
}

TEST_F(OutputSafety, FileStemsCannotLeaveTheOutputFolder) {
  const fs::path out = dir() / "a" / "b" / "out";
  for (const std::string bad : {"../../x", "sub/x", "", ".hidden", ".."}) {
    SCOPED_TRACE("--name '" + bad + "'");
    const ToolRun r = run("pds_sim", {kShort, "--out", out.string(), "--name", bad});
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--name"), std::string::npos) << r.output;
  }
  // The scenario's name, when it is the stem.
  std::ofstream(dir() / "named.yaml") << "format: pds-scenario/1\nbase: " << kShort << "\nname: \"../../x\"\n";
  const ToolRun r = run("pds_sim", {(dir() / "named.yaml").string(), "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("key name"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((dir() / "named.yaml").string()), std::string::npos) << r.output;
  // Nothing anywhere: not the folder, not a stray file above it.
  std::vector<std::string> made;
  for (const auto& e : fs::recursive_directory_iterator(dir()))
    if (e.path().extension() != ".log" && e.path().filename() != "named.yaml") made.push_back(e.path().string());
  EXPECT_EQ(made, std::vector<std::string>{});
}

TEST_F(OutputSafety, BagConversionsRefuseUsersFilesAndNamesOutsideOut) {
  // pds_record_to_bag: the bag path is a user's file (or the record itself): refused, unchanged.
  const fs::path user = dir() / "notes.bag";
  std::ofstream(user) << kUserText;
  ToolRun r = run("pds_record_to_bag", {flight(), user.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(slurp(user), kUserText);
  r = run("pds_record_to_bag", {flight(), flight() + ".csv"});
  EXPECT_EQ(r.status, 2) << r.output;

  // A record whose name would climb out of --out, through a bag.
  const fs::path rec = dir() / "climb";
  fs::copy_file(flight() + ".csv", rec.string() + ".csv");
  const std::string yaml = std::regex_replace(slurp(flight() + ".yaml"), std::regex("\nname: [^\n]*"), "\nname: \"../../x\"");
  ASSERT_NE(yaml.find("../../x"), std::string::npos);
  std::ofstream(rec.string() + ".yaml") << yaml;
  const fs::path bag = dir() / "climb.bag";
  r = run("pds_record_to_bag", {rec.string(), bag.string()});
  ASSERT_EQ(r.status, 0) << r.output;
  const fs::path out = dir() / "x1" / "x2" / "out";
  r = run("pds_bag_to_record", {bag.string(), "--out", out.string()});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("record_meta"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir() / "x1"));
  EXPECT_FALSE(fs::exists(dir() / "x.csv"));

  // pds_bag_to_record into a folder with a user's file under the output's name: refused; an
  // unrelated user file stays beside the output.
  fs::create_directories(out);
  std::ofstream(out / "drop.yaml") << kUserText;
  std::ofstream(out / "notes.txt") << kUserText;
  r = run("pds_bag_to_record", {bag.string(), "--out", out.string(), "--name", "drop"});
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(slurp(out / "drop.yaml"), kUserText);
  r = run("pds_bag_to_record", {bag.string(), "--out", out.string(), "--name", "flight"});
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "flight.csv"));
  EXPECT_EQ(slurp(out / "notes.txt"), kUserText);
  EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});
}

TEST_F(OutputSafety, CtrlCWhilePlottingLeavesNoStagingAndNoTraceback) {
  const FolderTool t = folderTools(flight()).front();  // pds_compare
  const fs::path out = dir() / "compare";
  ASSERT_EQ(run(t.tool, with(t.args, {"--out", out.string()})).status, 0);
  const auto before = filesUnder(out);
  const ToolRun r = interruptWhen(t.tool, with(t.args, {"--out", out.string()}),
                                  [&] { return slurp(dir() / "interrupted.log").find("plotting") != std::string::npos; });
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted: kept previous output in " + out.string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("KeyboardInterrupt"), std::string::npos) << r.output;
  EXPECT_TRUE(filesUnder(out) == before) << "the previous output changed";
  EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});
}

TEST_F(OutputSafety, CtrlCWhilePdsSimWritesKeepsThePreviousFilesWhole) {
  const fs::path out = dir() / "sim", scenario = dir() / "long.yaml";
  // A ten-minute drop: its files are tens of MB, so the staging is there long enough to be seen.
  std::ofstream(scenario) << "format: pds-scenario/1\nbase: " << (kSource / "config/v132.yaml").string()
                          << "\nduration_s: 600\n";
  const std::vector<std::string> args{scenario.string(), "--out", out.string(), "--name", "drop"};
  ASSERT_EQ(run("pds_sim", args).status, 0);
  std::ofstream(out / "notes.txt") << kUserText;
  const auto before = filesUnder(out);
  // Interrupted while its staging is being written.
  const ToolRun r = interruptWhen("pds_sim", with(args, {"--noise-seed", "5"}), [&] { return hasEntryLike(out, ".tmp-"); });
  EXPECT_EQ(r.status, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted: kept previous output in " + (out / "drop").string()), std::string::npos)
      << r.output;
  EXPECT_TRUE(filesUnder(out) == before) << "the previous files changed (or a new one was added)";
  EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});
}

TEST_F(OutputSafety, SigtermWhilePdsRecordToBagWritesRemovesThePartialBag) {
  const fs::path bag = dir() / "flight.bag";
  const ToolRun r = interruptWhen("pds_record_to_bag", {(kSource / "data/synthetic/p3d5_like_flight").string(), bag.string()},
                                  [&] { return fs::exists(bag.string() + ".partial"); }, SIGTERM);
  EXPECT_EQ(r.status, 128 + SIGTERM) << r.output;
  EXPECT_NE(r.output.find("interrupted: no output written"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(bag));
  EXPECT_EQ(leftovers(dir()), std::vector<std::string>{});
}

TEST_F(OutputSafety, ASecondSweepOnTheSameOutIsRefusedWhileTheFirstRuns) {
  const fs::path out = dir() / "sweep";
  const std::vector<std::string> args{"--model", (kSource / "config/v132.yaml").string(), "--study",
                                      (kSource / "test/sweep/long.yaml").string(), "--out", out.string(),
                                      "--no-report", "--quiet", "--threads", "1"};
  const fs::path first_log = dir() / "first.log";
  const pid_t first = pds::test::startTool("pds_sweep", args, first_log);
  const fs::path runs = out.string() + ".partial/runs.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (slurp(runs).find("\"run\"") == std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_NE(slurp(runs).find("\"run\""), std::string::npos) << slurp(first_log);
  const ToolRun second = run("pds_sweep", args, "second");
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("another pds_sweep is running on --out " + out.string()), std::string::npos)
      << second.output;
  // --fresh must not pull the log from under the first either.
  const ToolRun fresh = run("pds_sweep", with(args, {"--fresh"}), "fresh");
  EXPECT_EQ(fresh.status, 2) << fresh.output;
  EXPECT_NE(slurp(runs).find("\"run\""), std::string::npos);
  ::kill(first, SIGINT);
  const ToolRun done = pds::test::waitTool(first, first_log);
  EXPECT_EQ(done.status, 130) << done.output;
  EXPECT_FALSE(fs::exists(out));
}

// Under roslaunch the nodes share one stderr: a message line from one process must reach it whole,
// whatever the others write at the same time (CI once saw a node's error split by roslaunch's).
TEST(MessageLines, StayWholeWhenProcessesShareOneStderr) {
  pds::test::TempDir tmp("lines");
  const fs::path log = tmp.path() / "shared_stderr.log";
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  constexpr int kWriters = 4;
  constexpr int kLines = 300;
  std::vector<pid_t> children;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      // A long line of pieces, as an error message with a file name and a reason is built.
      for (int i = 0; i < kLines; ++i)
        pds::writeWholeLine(fd, "writer" + std::to_string(w) + ": error: " + std::string(500 + 37 * w, 'a' + w) +
                                    " line " + std::to_string(i));
      ::_exit(0);
    }
    children.push_back(pid);
  }
  for (const pid_t pid : children) {
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  ::close(fd);
  std::ifstream in(log);
  std::vector<int> seen(kWriters, 0);
  const std::regex whole("writer([0-9]): error: [a-z]+ line ([0-9]+)");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, whole)) << "line " << lines + 1 << " is not whole: " << line.substr(0, 120);
    const int w = std::stoi(m[1]);
    EXPECT_EQ(line.size(), ("writer0: error: " + std::string(500 + 37 * w, 'x') + " line " + m[2].str()).size());
    EXPECT_EQ(std::stoi(m[2]), seen[w]++) << "writer " << w << "'s lines out of order";
    ++lines;
  }
  EXPECT_EQ(lines, kWriters * kLines);
}
