#include "pds_common/child_process.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "pds_common/interruption.hpp"

namespace pds {

int runProgram(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot fork to run " + args[0] + ": " + std::strerror(errno));
  if (pid == 0) {
    ::signal(SIGINT, SIG_IGN);  // Python then installs no KeyboardInterrupt handler
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    std::_Exit(127);
  }
  int status = 0;
  bool stopped = false;
  for (;;) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error("waitpid failed for " + args[0] + ": " + std::strerror(errno));
    if (interruptRequested() && !stopped) {
      ::kill(pid, SIGTERM);
      stopped = true;
    }
    const timespec pause{0, 20 * 1000 * 1000};
    ::nanosleep(&pause, nullptr);
  }
  throwIfInterrupted();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void runPlotScript(const std::string& python, const std::string& script, const std::string& dir) {
  const int rc = runProgram({python, script, dir});
  if (rc != 0)
    throw std::runtime_error("the plot script " + script + " failed (exit status " + std::to_string(rc) + "); it needs " +
                             python + " with matplotlib (Debian: apt-get install python3-matplotlib)");
}

}  // namespace pds
