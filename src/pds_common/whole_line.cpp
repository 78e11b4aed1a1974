#include "pds_common/whole_line.hpp"

#include <unistd.h>

#include <cerrno>

namespace pds {

void writeWholeLine(int fd, const std::string& line) {
  const std::string text = line + "\n";
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void errorLine(const std::string& line) { writeWholeLine(STDERR_FILENO, line); }

}  // namespace pds
