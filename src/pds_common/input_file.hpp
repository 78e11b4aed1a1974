// Whether a file named as input can be read, without throwing: std::filesystem's queries throw
// for a name the system refuses (e.g. longer than NAME_MAX), which is bad input like any other.
#pragma once

#include <filesystem>
#include <string>

namespace pds {

// "" when `path` is a regular file; else why not: "does not exist", "is a directory, not a file",
// "is not a regular file (a FIFO)" (or a device, a socket) or
// "cannot be accessed (<system message>)", to follow the file's name in an InputError.
std::string whyNotAnInputFile(const std::filesystem::path& path);

}  // namespace pds
