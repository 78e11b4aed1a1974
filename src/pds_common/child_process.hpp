// Running a helper program (the Python plot scripts) and making the staging directory a report
// is written into before it is published.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pds {

// Runs args[0] (a path) with the arguments; returns its exit status (128 + signal when killed).
// Throws std::runtime_error when it cannot be started.
int runProgram(const std::vector<std::string>& args);

// A fresh, uniquely named directory OUT.tmp-XXXXXX beside `out_dir`.
std::filesystem::path makeStagingDirectory(const std::filesystem::path& out_dir);

}  // namespace pds
