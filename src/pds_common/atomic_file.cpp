#include "pds_common/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace pds {

namespace {
// The failed call's errno text (the streams keep errno from the write(2) that failed).
std::string why() { return errno ? std::strerror(errno) : "an I/O error"; }
}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  try {
    {
      errno = 0;
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot write " + path.string() + " (cannot open '" + tmp.string() + "': " + why() + ")");
      out.precision(17);
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("cannot write " + path.string() + " (writing '" + tmp.string() + "': " + why() + ")");
      out.close();
      if (!out) throw std::runtime_error("cannot write " + path.string() + " (closing '" + tmp.string() + "': " + why() + ")");
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void publishDirectoryAtomically(const std::filesystem::path& staging, const std::filesystem::path& target) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path old = target.string() + ".old." + std::to_string(::getpid());
  const bool had_target = fs::exists(target);
  if (had_target) fs::rename(target, old);
  try {
    fs::rename(staging, target);
  } catch (...) {
    if (had_target) fs::rename(old, target, ec);
    throw;
  }
  if (had_target) fs::remove_all(old, ec);
}

}  // namespace pds
