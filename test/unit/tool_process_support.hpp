// Shared by the tests that run the batch tools as processes (determinism, divergence, Ctrl-C): where
// the tools are, running one to completion or in the background, and a directory's files as bytes.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace pds::test {

// The tools are built next to the test binaries (devel/lib/pds), as test_compare_tool finds them.
inline std::filesystem::path toolPath(const std::string& name) {
  return std::filesystem::canonical("/proc/self/exe").parent_path() / name;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ToolRun {
  int status = -1;     // exit status; -1 when killed by a signal
  std::string output;  // stdout and stderr
};

// Runs `tool args...` without a shell, stdout and stderr into `log`.
inline pid_t startTool(const std::string& tool, const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> all{toolPath(tool).string()};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) std::_Exit(126);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

inline ToolRun waitTool(pid_t pid, const std::filesystem::path& log) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return {};
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(log)};
}

inline ToolRun runTool(const std::string& tool, const std::vector<std::string>& args, const std::filesystem::path& log) {
  return waitTool(startTool(tool, args, log), log);
}

// Every regular file under `dir` (relative path -> bytes).
inline std::map<std::string, std::string> filesUnder(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[std::filesystem::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

// Names under `dir` (recursively) that look like a temporary or staging leftover.
inline std::vector<std::string> leftovers(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp") != std::string::npos || n.find(".old.") != std::string::npos ||
        n.find(".partial") != std::string::npos)
      out.push_back(std::filesystem::relative(e.path(), dir).string());
  }
  return out;
}

}  // namespace pds::test
