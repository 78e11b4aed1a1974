#include "pds_ros/launch_end_ros.hpp"

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

namespace pds::rosio {

namespace {
std::vector<std::string> commandLine(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string arg;
  while (std::getline(in, arg, '\0')) args.push_back(arg);
  return args;
}

// Field 4 of /proc/PID/stat; the command name before it (in parentheses) may hold spaces.
std::optional<pid_t> parentOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(stat.substr(close + 1));
  std::string state;
  pid_t ppid = 0;
  if (!(rest >> state >> ppid)) return std::nullopt;
  return ppid;
}

bool isRoslaunch(const std::vector<std::string>& args) {
  // "python3 /usr/bin/roslaunch ..." or "roslaunch ..." when started by its shebang line.
  for (std::size_t i = 0; i < args.size() && i < 2; ++i)
    if (std::filesystem::path(args[i]).filename() == "roslaunch") return true;
  return false;
}
}  // namespace

std::optional<pid_t> roslaunchAncestor() {
  std::optional<pid_t> pid = getppid();
  while (pid && *pid > 1) {
    if (isRoslaunch(commandLine(*pid))) return pid;
    pid = parentOf(*pid);
  }
  return std::nullopt;
}

bool endLaunch(std::string& why) {
  const auto pid = roslaunchAncestor();
  if (!pid) {
    why = "no roslaunch among this process's ancestors";
    return false;
  }
  if (::kill(*pid, SIGINT) != 0) {
    why = "cannot signal roslaunch (pid " + std::to_string(*pid) + "): " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace pds::rosio
