#include "pds_common/tool_main.hpp"

#include "pds_common/cli_checks.hpp"
#include "pds_common/error_text.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/interruption.hpp"
#include "pds_common/whole_line.hpp"

#ifndef PDS_VERSION
#error "PDS_VERSION (package.xml's version) is set by CMakeLists.txt for this file"
#endif

namespace pds::cli {

const char* packageVersion() { return PDS_VERSION; }

void setUpTool(CLI::App& app, const std::string& tool) {
  app.set_version_flag("--version", tool + " " + packageVersion(), "print the version and exit");
  app.option_defaults()->always_capture_default();
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, bool print) {
  // A repeatable option's default is no value at all: --help shows none rather than "=[]".
  for (CLI::Option* option : app.get_options())
    if (option->get_default_str() == "[]") option->default_str("");
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    // --help and --version end with status 0 (CLI11's Success); every other parse error is a usage error.
    const int cli11_status = print ? app.exit(e) : e.get_exit_code();
    return cli11_status == static_cast<int>(CLI::ExitCodes::Success) ? 0 : kExitUsage;
  }
}

int runGuarded(const char* tool, const std::function<int()>& work, const std::function<int()>& interrupted) {
  try {
    return work();
  } catch (const Interrupted&) {
    return interrupted();
  } catch (const InputError& e) {
    errorLine(std::string(tool) + ": error: " + e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    if (interruptRequested()) return interrupted();
    errorLine(std::string(tool) + ": error: " + errorText(e));
    return kExitFailed;
  }
}

std::function<void(const std::string&)> progressLines(const std::string& prefix, bool quiet) {
  if (quiet) return [](const std::string&) {};
  return [prefix](const std::string& line) { errorLine(prefix + line); };
}

CLI::Option* addThreadsOption(CLI::App& app, int& threads, const std::string& what, const std::string& zero) {
  return app.add_option("--threads", threads, what + " (0: " + zero + ")")->check(countIn(0, kMaxThreads));
}

CLI::Option* addQuietFlag(CLI::App& app, bool& quiet) {
  return app.add_flag("--quiet", quiet, "no progress lines (errors and the result still print)");
}

CLI::Option* addNoPlotsFlag(CLI::App& app, bool& no_plots, const std::string& what) {
  return app.add_flag("--no-plots", no_plots, what.empty() ? "skip the PNG plots" : "skip the PNG plots and " + what);
}

}  // namespace pds::cli
