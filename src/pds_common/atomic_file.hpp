// Write a file completely or not at all: write to a temporary beside the target, then rename.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace pds {

// Calls write(stream) on a temporary file next to `path`, flushes, checks the stream and renames it
// over `path`. On any failure the temporary is removed and std::runtime_error names the path.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// Publishes a finished directory: `staging` (filled by the caller) replaces `target` by rename.
// An existing `target` is moved aside first and removed only after the rename succeeded.
void publishDirectoryAtomically(const std::filesystem::path& staging, const std::filesystem::path& target);

}  // namespace pds
