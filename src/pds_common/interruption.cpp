#include "pds_common/interruption.hpp"

#include "pds_common/staged_output.hpp"
#include "pds_common/whole_line.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>

namespace pds {

namespace {
volatile std::sig_atomic_t g_signal = 0;
const char* g_tool = "pds";

extern "C" void onInterrupt(int sig) {
  g_signal = sig;
  // Only async-signal-safe calls here: write(2) and resetting the disposition.
  const char* tail = ": interrupt received: stopping after the current simulation (again to abort at once)\n";
  ssize_t ignored = ::write(STDERR_FILENO, g_tool, std::strlen(g_tool));
  ignored = ::write(STDERR_FILENO, tail, std::strlen(tail));
  (void)ignored;
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
}
}  // namespace

void installInterruptHandler(const char* tool) {
  g_tool = tool;
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file writes and waitpid carry on; the work polls the flag
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool interruptRequested() { return g_signal != 0; }

int interruptSignal() { return g_signal; }

void throwIfInterrupted() {
  if (g_signal != 0) throw Interrupted{static_cast<int>(g_signal)};
}

int reportInterrupted(const char* tool, const std::string& out_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool kept = fs::is_regular_file(fs::path(out_dir) / kOutputStamp, ec) || fs::is_regular_file(out_dir, ec);
  return reportInterrupted(tool, kept, out_dir);
}

int reportInterrupted(const char* tool, bool kept, const std::string& where) {
  errorLine(std::string(tool) + ": interrupted: " +
            (kept ? "kept previous output in " + where : std::string("no output written")) +
            " (the unfinished one was removed)");
  return 128 + (interruptSignal() ? interruptSignal() : SIGINT);
}

}  // namespace pds
