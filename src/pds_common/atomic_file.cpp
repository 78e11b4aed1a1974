#include "pds_common/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace pds {

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot open '" + tmp.string() + "' for writing");
      out.precision(17);
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("write to '" + tmp.string() + "' failed");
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
