// What every batch tool shares at its edges: --version, the defaults in --help, the options with one
// meaning in every tool (--threads, --quiet, --no-plots), and one mapping from how a run ends to its
// exit status and message: 0 done, 1 the work failed, 2 a usage error or a bad input file, 128 + N
// stopped by signal N (Ctrl-C).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

namespace pds::cli {

inline constexpr int kExitFailed = 1;  // the work failed: a simulation diverged, a plot script failed
inline constexpr int kExitUsage = 2;   // a bad command line or a bad input file (pds::InputError)

// The package's version, from package.xml (e.g. "0.1.0").
const char* packageVersion();

// Makes `app` a pds tool: --version prints "TOOL VERSION" and exits 0, and --help shows the default
// of every option added afterwards.
void setUpTool(CLI::App& app, const std::string& tool);

// Parses the command line. Returns the exit status when the tool ends here: 0 after --help or
// --version, kExitUsage after a usage error (unknown flag, missing option, bad value; CLI11's
// message on stderr). `print` false (an MPI rank other than 0) ends the same way silently.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, bool print = true);

// Runs the tool's work and maps how it ends: the work's own status; pds::Interrupted, or any other
// exception while a Ctrl-C is pending (the plot child got it too), -> `interrupted()`; InputError
// -> "TOOL: error: ..." and kExitUsage; any other std::exception -> "TOOL: error: ..." (out of
// memory said in words) and kExitFailed.
int runGuarded(const char* tool, const std::function<int()>& work, const std::function<int()>& interrupted);

// Where a tool's progress lines go: stderr, each after `prefix` ("pds_fit: "); nowhere when `quiet`.
std::function<void(const std::string&)> progressLines(const std::string& prefix, bool quiet);

// --threads N: worker threads, 0 (the default) all cores. `what` says what runs in parallel,
// `zero` what 0 gives where "all cores" needs a word more.
CLI::Option* addThreadsOption(CLI::App& app, int& threads, const std::string& what,
                              const std::string& zero = "all cores");
// --quiet: no progress lines on stderr (errors and the result still print).
CLI::Option* addQuietFlag(CLI::App& app, bool& quiet);
// --no-plots: no PNG plots (no python run). `what` says what else is skipped, if anything.
CLI::Option* addNoPlotsFlag(CLI::App& app, bool& no_plots, const std::string& what = "");

}  // namespace pds::cli
