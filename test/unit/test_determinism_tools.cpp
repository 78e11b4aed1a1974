// The same inputs give bit-identical outputs: pds_sim, pds_compare, pds_fit and pds_diagnose run as
// processes, each twice, and the tools with parallel work (pds_fit's Jacobian columns, pds_diagnose's
// candidates) twice with --threads 1 and twice with --threads 2. Every file they write must be
// byte-identical across the runs. Each run writes to the same --out path (moved aside afterwards),
// so the command line the outputs record is the same too, except for --threads itself.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tool_process_support.hpp"

namespace fs = std::filesystem;
using pds::test::filesUnder;
using pds::test::runTool;

namespace {
const fs::path kSource = PDS_SOURCE_DIR;

class DeterminismTools : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("pds_determinism_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The flight every other tool reads: a short synthetic drop with sensor noise, made by pds_sim.
    const pds::test::ToolRun r = runTool("pds_sim",
                                         {(kSource / "test/determinism/short_drop.yaml").string(), "--out",
                                          (dir_ / "flight").string(), "--noise-seed", "11"},
                                         dir_ / "flight.log");
    ASSERT_EQ(r.status, 0) << r.output;
    // A second flight (other noise) for the joint fit: with two flights, either Jacobian method has
    // parallel work (finite-difference columns, or one sensitivity run per flight).
    const pds::test::ToolRun r2 = runTool("pds_sim",
                                          {(kSource / "test/determinism/short_drop.yaml").string(), "--out",
                                           (dir_ / "flight").string(), "--name", "short_drop_b", "--noise-seed", "12"},
                                          dir_ / "flight_b.log");
    ASSERT_EQ(r2.status, 0) << r2.output;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string flight() { return (dir_ / "flight" / "short_drop").string(); }
  static std::string flightB() { return (dir_ / "flight" / "short_drop_b").string(); }

  // Runs `tool` with `args` + --out DIR/out (+ --threads N when threads > 0), then moves DIR/out to
  // DIR/<tag>; returns that directory's files.
  std::map<std::string, std::string> outputsOf(const std::string& tool, std::vector<std::string> args, int threads,
                                               const std::string& tag) {
    const fs::path out = dir_ / "out", kept = dir_ / tag;
    fs::remove_all(out);
    fs::remove_all(kept);
    args.insert(args.end(), {"--out", out.string()});
    if (threads > 0) args.insert(args.end(), {"--threads", std::to_string(threads)});
    const pds::test::ToolRun r = runTool(tool, args, dir_ / (tag + ".log"));
    EXPECT_EQ(r.status, 0) << tool << " " << tag << ":\n" << r.output;
    fs::rename(out, kept);
    return filesUnder(kept);
  }

  // Runs the tool 2 times (threads empty) or 2 times per thread count; every run's files equal the
  // first run's. `metadata` lists JSON files whose "command_line" key differs by construction.
  void expectIdenticalRuns(const std::string& tool, const std::vector<std::string>& args, const std::vector<int>& threads,
                           const std::vector<std::string>& with_command_line = {}) {
    std::vector<std::pair<std::string, std::map<std::string, std::string>>> runs;
    for (int t : threads.empty() ? std::vector<int>{0} : threads)
      for (int k = 0; k < 2; ++k) {
        const std::string tag = tool + "_t" + std::to_string(t) + "_" + std::to_string(k);
        runs.emplace_back(tag, outputsOf(tool, args, t, tag));
      }
    const auto& [first_tag, first] = runs.front();
    ASSERT_FALSE(first.empty()) << tool << " wrote nothing";
    for (std::size_t i = 1; i < runs.size(); ++i) {
      const auto& [tag, files] = runs[i];
      ASSERT_EQ(files.size(), first.size()) << tag << " against " << first_tag;
      for (const auto& [name, bytes] : first) {
        ASSERT_EQ(files.count(name), 1u) << tag << " lacks " << name;
        std::string a = bytes, b = files.at(name);
        if (std::find(with_command_line.begin(), with_command_line.end(), name) != with_command_line.end()) {
          // The recorded command line holds --threads N, which is what differs between these runs
          // on purpose; every other key must match exactly.
          nlohmann::json ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
          ASSERT_TRUE(ja.contains("command_line")) << name;
          ja.erase("command_line");
          jb.erase("command_line");
          a = ja.dump(1);
          b = jb.dump(1);
        }
        EXPECT_TRUE(a == b) << name << " differs between " << first_tag << " and " << tag << " (" << a.size() << " and "
                            << b.size() << " bytes)";
      }
    }
  }

  static fs::path dir_;
};
fs::path DeterminismTools::dir_;
}  // namespace

TEST_F(DeterminismTools, PdsSimWritesTheSameBytesEveryRun) {
  // Single-threaded (its --help says so): run to run only. The noise is seeded.
  expectIdenticalRuns("pds_sim", {(kSource / "test/determinism/short_drop.yaml").string(), "--noise-seed", "11"}, {});
  const auto files = filesUnder(dir_ / "pds_sim_t0_0");
  for (const char* f : {"short_drop.csv", "short_drop.yaml", "short_drop_parafoil.csv", "short_drop_summary.json",
                        "short_drop_truth.yaml"})
    EXPECT_EQ(files.count(f), 1u) << f;
  // And the flight the suite made first is the same drop.
  EXPECT_EQ(files.at("short_drop.csv"), pds::test::slurp(flight() + ".csv"));
}

TEST_F(DeterminismTools, PdsCompareWritesTheSameBytesEveryRun) {
  // Single-threaded: run to run only; this includes the PNG plots.
  expectIdenticalRuns("pds_compare", {"--model", (kSource / "config/v132.yaml").string(), "--flight", flight()}, {});
  EXPECT_EQ(filesUnder(dir_ / "pds_compare_t0_0").count("comparison.json"), 1u);
}

TEST_F(DeterminismTools, PdsFitWritesTheSameBytesWithOneOrTwoThreads) {
  // Two flights jointly, the default Jacobian (one sensitivity run per flight, flights in parallel).
  expectIdenticalRuns("pds_fit",
                      {"--model", (kSource / "config/v132.yaml").string(), "--flight", flight(), "--flight", flightB(),
                       "--coefficients", "CL@10deg", "CD@10deg", "CM@10deg", "--max-iterations", "2", "--no-plots"},
                      {1, 2}, {"fit.json"});
  const nlohmann::json fit = nlohmann::json::parse(pds::test::slurp(dir_ / "pds_fit_t1_0" / "fit.json"));
  EXPECT_FALSE(fit.contains("wall_s"));
  EXPECT_GE(fit["iterations"].get<int>(), 1);
  EXPECT_EQ(fit["flights"].size(), 2u);
}

TEST_F(DeterminismTools, PdsFitWithFiniteDifferencesWritesTheSameBytesWithOneOrTwoThreads) {
  // Three coefficients: the Jacobian has three finite-difference columns, shared among the threads.
  expectIdenticalRuns("pds_fit",
                      {"--model", (kSource / "config/v132.yaml").string(), "--flight", flight(), "--flight", flightB(),
                       "--coefficients", "CL@10deg", "CD@10deg", "CM@10deg", "--max-iterations", "2", "--no-plots",
                       "--jacobian", "fd"},
                      {1, 2}, {"fit.json"});
}

TEST_F(DeterminismTools, PdsDiagnoseWritesTheSameBytesWithOneOrTwoThreads) {
  // Two candidates, one per thread with --threads 2; the hidden inflation lag makes one the leader,
  // so the leader's parallel confounding step runs too.
  expectIdenticalRuns("pds_diagnose",
                      {"--model", (kSource / "config/v132.yaml").string(), "--flight", flight(), "--effects",
                       "inflation_lag", "pitch_damping", "--max-iterations", "3"},
                      {1, 2});
  const nlohmann::json d = nlohmann::json::parse(pds::test::slurp(dir_ / "pds_diagnose_t1_0" / "diagnosis.json"));
  ASSERT_GE(d["rounds"].size(), 1u);
  EXPECT_EQ(d["rounds"][0]["ranking"].size(), 2u);
  EXPECT_FALSE(d.contains("wall_s"));
}
