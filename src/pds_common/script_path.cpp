#include "pds_common/script_path.hpp"

#include <cstdlib>
#include <system_error>

namespace pds {

std::filesystem::path helperScript(const std::string& name) {
  if (const char* dir = std::getenv("PDS_SCRIPTS_DIR"); dir && *dir) return std::filesystem::path(dir) / name;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return name;  // no /proc: the working directory
  return exe.parent_path() / name;
}

}  // namespace pds
