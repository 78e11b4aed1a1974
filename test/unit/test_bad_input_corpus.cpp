// The bad-input corpus (test/bad_inputs/cases.yaml): every tool that reads a kind of file is run, as
// a real process, on every malformed case of that kind. Each must refuse it with a normal non-zero
// exit and a message naming the file, the line or key and what was expected; none may crash, hang
// or leave output behind. A bad command line (kind cli) is a usage error: exit status 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "temp_dir_support.hpp"
#include "tool_process_support.hpp"

namespace {
using pds::test::slurp;
using pds::test::TempDir;

namespace fs = std::filesystem;

const fs::path kSource = PDS_SOURCE_DIR;
const fs::path kToolDir = PDS_TOOL_DIR;
const fs::path kCorpus = kSource / "test" / "bad_inputs";
constexpr auto kTimeout = std::chrono::seconds(30);

// Good inputs the tools get beside the bad one.
const std::string kModel = (kSource / "config" / "v132.yaml").string();
const std::string kFlight = (kSource / "data" / "synthetic" / "p3d5_like_flight").string();
const std::string kStudy = (kSource / "test" / "sweep" / "mc_small.yaml").string();

struct Case {
  std::string id, kind, input, names, wrong;
  bool whole_file = false;
  std::vector<std::string> fragments;
  // kind cli: a bad command line, run as `tool args...` with {model}, {flight}, {study} and {out}
  // replaced wherever they occur; `names` is the option the message must name.
  std::string tool;
  std::vector<std::string> args;
};

constexpr const char* kCliKind = "cli";

std::string absolute(const std::string& relative) { return (kCorpus / relative).lexically_normal().string(); }

std::vector<Case> loadCases() {
  const YAML::Node root = YAML::LoadFile((kCorpus / "cases.yaml").string());
  std::vector<Case> out;
  for (const YAML::Node& n : root["cases"]) {
    Case c;
    c.id = n["case"].as<std::string>();
    c.kind = n["kind"].as<std::string>();
    if (c.kind == kCliKind) {
      c.names = n["names"].as<std::string>();
      c.tool = n["tool"].as<std::string>();
      for (const YAML::Node& a : n["args"]) c.args.push_back(a.as<std::string>());
    } else {
      c.input = absolute(n["input"].as<std::string>());
      c.names = n["names"] ? absolute(n["names"].as<std::string>()) : c.input;
    }
    c.wrong = n["wrong"].as<std::string>();
    c.whole_file = n["where"] && n["where"].as<std::string>() == "whole file";
    for (const YAML::Node& f : n["message"]) c.fragments.push_back(f.as<std::string>());
    out.push_back(std::move(c));
  }
  return out;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = loadCases();
  return all;
}

// One way of giving a tool a file of some kind. `input` is the bad file (or the wrapper scenario of
// a bad aero table), `out` the output path the tool is told to write.
struct Reader {
  std::string tool;
  std::vector<std::string> (*args)(const std::string& input, const std::string& out);
};

const std::map<std::string, std::vector<Reader>>& readers() {
  using V = std::vector<std::string>;
  static const std::vector<Reader> record{
      {"pds_compare", [](const std::string& in, const std::string& out) { return V{"--model", kModel, "--flight", in, "--out", out}; }},
      {"pds_fit", [](const std::string& in, const std::string& out) {
         return V{"--model", kModel, "--flight", in, "--out", out, "--no-plots"};
       }},
      {"pds_diagnose", [](const std::string& in, const std::string& out) { return V{"--model", kModel, "--flight", in, "--out", out}; }},
      {"pds_yaw_fit", [](const std::string& in, const std::string& out) {
         return V{"--model", kModel, "--flight", in, "--out", out, "--no-plots"};
       }},
      {"pds_record_to_bag", [](const std::string& in, const std::string& out) { return V{in, out + ".bag"}; }},
  };
  static const std::vector<Reader> scenario{
      {"pds_sim", [](const std::string& in, const std::string& out) { return V{in, "--out", out}; }},
      {"pds_compare", [](const std::string& in, const std::string& out) { return V{"--model", in, "--flight", kFlight, "--out", out}; }},
      {"pds_fit", [](const std::string& in, const std::string& out) {
         return V{"--model", in, "--flight", kFlight, "--out", out, "--no-plots"};
       }},
      {"pds_diagnose", [](const std::string& in, const std::string& out) { return V{"--model", in, "--flight", kFlight, "--out", out}; }},
      {"pds_yaw_fit", [](const std::string& in, const std::string& out) {
         return V{"--model", in, "--flight", kFlight, "--out", out, "--no-plots"};
       }},
      {"pds_sweep", [](const std::string& in, const std::string& out) {
         return V{"--model", in, "--study", kStudy, "--out", out, "--no-plots", "--quiet"};
       }},
  };
  static const std::map<std::string, std::vector<Reader>> all{
      {"record_csv", record},
      {"record_yaml", record},
      // A record the reader takes whose fault shows when a model is built from it (not by pds_record_to_bag).
      {"record_flight", std::vector<Reader>(record.begin(), record.begin() + 3)},
      {kCliKind, {{"", nullptr}}},  // the tool and arguments are the case's own
      {"scenario", scenario},
      {"aero_table", scenario},  // through a scenario whose aero.table is the bad file
      {"overlay",
       {{"pds_sim", [](const std::string& in, const std::string& out) { return V{kModel, "--overlay", in, "--out", out}; }},
        {"pds_compare", [](const std::string& in, const std::string& out) {
           return V{"--model", kModel, "--flight", kFlight, "--overlay", in, "--out", out};
         }},
        {"pds_diagnose", [](const std::string& in, const std::string& out) {
           return V{"--model", kModel, "--flight", kFlight, "--overlay", in, "--out", out};
         }}}},
      {"study",
       {{"pds_sweep", [](const std::string& in, const std::string& out) {
          return V{"--model", kModel, "--study", in, "--out", out, "--no-plots", "--quiet"};
        }}}},
      {"fit_bounds",
       {{"pds_fit", [](const std::string& in, const std::string& out) {
          return V{"--model", kModel, "--flight", kFlight, "--bounds", in, "--out", out, "--no-plots"};
        }}}},
      {"calibration",
       {{"pds_diagnose", [](const std::string& in, const std::string& out) {
          return V{"--model", kModel, "--flight", kFlight, "--calibration", in, "--out", out};
        }}}},
      {"weights",
       {{"pds_compare", [](const std::string& in, const std::string& out) {
          return V{"--model", kModel, "--flight", kFlight, "--weights", in, "--out", out};
        }},
        {"pds_fit", [](const std::string& in, const std::string& out) {
           return V{"--model", kModel, "--flight", kFlight, "--weights", in, "--out", out, "--no-plots"};
         }},
        {"pds_diagnose", [](const std::string& in, const std::string& out) {
           return V{"--model", kModel, "--flight", kFlight, "--weights", in, "--out", out};
         }}}},
  };
  return all;
}


struct Outcome {
  bool exited = false;     // ended by exit(), not by a signal
  bool timed_out = false;  // killed by this test after kTimeout
  int code = -1;           // exit status, or the signal
  std::string out, err;
};

// Runs `exe args...` in its own process group with `cwd` as working directory, stdout and stderr
// into files under `logs`; kills the group when it outlives kTimeout.
Outcome runTool(const fs::path& exe, const std::vector<std::string>& args, const fs::path& cwd, const fs::path& logs) {
  const fs::path out_log = logs / "stdout", err_log = logs / "stderr";
  std::vector<std::string> argv_s{exe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    if (::chdir(cwd.c_str()) != 0 || !std::freopen(out_log.c_str(), "w", stdout) ||
        !std::freopen(err_log.c_str(), "w", stderr))
      ::_exit(127);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Outcome o;
  if (pid < 0) return o;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  o.exited = !o.timed_out && WIFEXITED(status);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? WTERMSIG(status) : -1;
  o.out = slurp(out_log);
  o.err = slurp(err_log);
  return o;
}

// Every tool's --out is a folder that already holds a user's file: a refusal leaves it as it was.
const std::string kUserFile = "notes.txt", kUserText = "a user's notes: no tool may touch them\n";

// What a refused run left in its working directory: anything but `out` with the user's file.
std::vector<std::string> leftovers(const fs::path& work) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(work))
    if (e.path() != work / "out" && e.path() != work / "out" / kUserFile) found.push_back(e.path().string());
  return found;
}


// ---- The corpus itself ----

TEST(BadInputCorpus, CoversEveryKindWithEnoughCases) {
  ASSERT_GE(cases().size(), 30u);
  std::map<std::string, int> per_kind;
  std::set<std::string> ids;
  for (const Case& c : cases()) {
    EXPECT_TRUE(ids.insert(c.id).second) << "duplicate case " << c.id;
    ASSERT_TRUE(readers().count(c.kind)) << c.id << ": unknown kind " << c.kind;
    ++per_kind[c.kind];
    EXPECT_FALSE(c.wrong.empty()) << c.id;
    EXPECT_FALSE(c.fragments.empty()) << c.id;
    bool names_place = false;
    for (const auto& f : c.fragments) names_place |= f.rfind("line ", 0) == 0 || f.rfind("key ", 0) == 0;
    if (c.kind == kCliKind) {
      EXPECT_EQ(c.names.rfind("--", 0), 0u) << c.id << ": a command-line case names its option";
      EXPECT_TRUE(fs::exists(kToolDir / c.tool)) << c.id << ": " << c.tool;
      continue;
    }
    EXPECT_TRUE(names_place || c.whole_file) << c.id << ": no 'line N' or 'key K' fragment";
    // The file the message names exists, unless the case is exactly that it is missing.
    if (c.fragments != std::vector<std::string>{"file not found"}) {
      EXPECT_TRUE(fs::is_regular_file(c.names)) << c.id << ": " << c.names;
    }
  }
  for (const auto& [kind, unused] : readers()) EXPECT_GE(per_kind[kind], 4) << kind;
}

TEST(BadInputCorpus, ReadmeListsEveryCase) {
  const std::string readme = slurp(kCorpus / "README.md");
  for (const Case& c : cases()) {
    const auto at = readme.find("| `" + c.id + "` | " + c.kind + " |");
    ASSERT_NE(at, std::string::npos) << c.id << " is not in test/bad_inputs/README.md";
    const std::string row = readme.substr(at, readme.find('\n', at) - at);
    for (const auto& f : c.fragments) EXPECT_NE(row.find(f), std::string::npos) << c.id << ": " << f;
  }
}

TEST(BadInputCorpus, EveryFileInTheCorpusIsACase) {
  std::set<std::string> used;
  for (const Case& c : cases()) {
    used.insert(c.names);
    for (const char* ext : {".csv", ".yaml"}) used.insert(c.input + ext);
    used.insert(c.input);
  }
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (!e.is_regular_file() || e.path().parent_path() == kCorpus) continue;
    EXPECT_TRUE(used.count(e.path().lexically_normal().string())) << e.path() << " belongs to no case";
  }
}

// ---- Every reader on every case ----

struct Run {
  std::size_t case_index;
  std::size_t reader_index;
};

std::vector<Run> allRuns() {
  std::vector<Run> runs;
  try {
    cases();
  } catch (const std::exception&) {
    return runs;  // CoversEveryKindWithEnoughCases reports the broken manifest
  }
  for (std::size_t i = 0; i < cases().size(); ++i) {
    const auto it = readers().find(cases()[i].kind);
    if (it == readers().end()) continue;  // CoversEveryKindWithEnoughCases reports it
    for (std::size_t r = 0; r < it->second.size(); ++r) runs.push_back({i, r});
  }
  return runs;
}

class ToolOnBadInput : public ::testing::TestWithParam<Run> {};

TEST_P(ToolOnBadInput, IsRefusedWithAClearMessageAndNoOutput) {
  const Case& c = cases()[GetParam().case_index];
  const Reader& reader = readers().at(c.kind)[GetParam().reader_index];
  const std::string tool = c.kind == kCliKind ? c.tool : reader.tool;
  const fs::path exe = kToolDir / tool;
  ASSERT_TRUE(fs::exists(exe)) << exe;
  TempDir tmp(c.id);
  const fs::path work = tmp.path() / "work", logs = tmp.path() / "logs", inputs = tmp.path() / "inputs";
  for (const auto& d : {work, logs, inputs, work / "out"}) fs::create_directories(d);
  std::ofstream(work / "out" / kUserFile) << kUserText;
  std::string input = c.input;
  if (c.kind == "aero_table") {
    input = (inputs / "scenario.yaml").string();
    std::ofstream(input) << "base: " << kModel << "\naero:\n  table: " << c.input << "\n";
  }
  const std::string out = (work / "out").string();
  std::vector<std::string> args;
  if (c.kind == kCliKind) {
    const std::map<std::string, std::string> fill{{"{model}", kModel}, {"{flight}", kFlight}, {"{study}", kStudy}, {"{out}", out}};
    for (std::string a : c.args) {
      for (const auto& [from, to] : fill)
        for (auto at = a.find(from); at != std::string::npos; at = a.find(from, at + to.size())) a.replace(at, from.size(), to);
      args.push_back(a);
    }
  } else {
    args = reader.args(input, out);
  }
  const Outcome o = runTool(exe, args, work, logs);
  const std::string what = c.id + " (" + c.wrong + ") through " + tool;
  SCOPED_TRACE(what + "\nstdout:\n" + o.out + "\nstderr:\n" + o.err);
  EXPECT_FALSE(o.timed_out) << "still running after " << kTimeout.count() << " s";
  ASSERT_TRUE(o.exited) << "ended by signal " << o.code;
  EXPECT_NE(o.code, 0);
  EXPECT_NE(o.code, 127) << "could not be started";
  if (c.kind == kCliKind) {
    EXPECT_EQ(o.code, 2) << "a usage error exits 2, in every tool";
  }
  EXPECT_NE(o.err.find(c.names), std::string::npos) << "the message does not name " << c.names;
  for (const auto& f : c.fragments) EXPECT_NE(o.err.find(f), std::string::npos) << "missing '" << f << "'";
  for (const char* crash : {"terminate called", "Aborted", "Segmentation fault", "core dumped", "what():",
                            "AddressSanitizer", "runtime error:", "LeakSanitizer"}) {
    EXPECT_EQ(o.err.find(crash), std::string::npos) << crash;
    EXPECT_EQ(o.out.find(crash), std::string::npos) << crash;
  }
  EXPECT_EQ(leftovers(work), std::vector<std::string>{}) << "output left behind";
  EXPECT_EQ(slurp(work / "out" / kUserFile), kUserText) << "the user's file in --out changed";
}

std::string runName(const ::testing::TestParamInfo<Run>& info) {
  const Case& c = cases()[info.param.case_index];
  std::string name = c.id + "_" + (c.kind == kCliKind ? c.tool : readers().at(c.kind)[info.param.reader_index].tool);
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, ToolOnBadInput, ::testing::ValuesIn(allRuns()), runName);

}  // namespace
