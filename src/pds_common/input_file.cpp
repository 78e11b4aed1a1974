#include "pds_common/input_file.hpp"

#include <system_error>

namespace pds {

std::string whyNotAnInputFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be accessed (" + ec.message() + ")";
  switch (status.type()) {
    case std::filesystem::file_type::regular:
      return "";
    case std::filesystem::file_type::directory:
      return "is a directory, not a file";
    case std::filesystem::file_type::fifo:
      return "is not a regular file (a FIFO)";
    case std::filesystem::file_type::character:
    case std::filesystem::file_type::block:
      return "is not a regular file (a device)";
    case std::filesystem::file_type::socket:
      return "is not a regular file (a socket)";
    default:
      return "is not a regular file";
  }
}

}  // namespace pds
