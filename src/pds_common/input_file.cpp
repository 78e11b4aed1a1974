#include "pds_common/input_file.hpp"

#include <system_error>

namespace pds {

std::string whyNotAnInputFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be accessed (" + ec.message() + ")";
  if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
  return "";
}

}  // namespace pds
