#include "pds_common/interruption.hpp"

#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>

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
  std::cerr << tool << ": interrupted: "
            << (std::filesystem::exists(out_dir) ? "kept previous output in " + out_dir : std::string("no output written"))
            << "\n";
  return 128 + interruptSignal();
}

}  // namespace pds
