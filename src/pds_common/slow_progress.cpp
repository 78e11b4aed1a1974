#include "pds_common/slow_progress.hpp"

#include <cstdio>

namespace pds {

namespace {
constexpr std::chrono::seconds kQuietFor{3};  // work shorter than this prints nothing
constexpr std::chrono::seconds kEvery{5};
}  // namespace

SlowProgress::SlowProgress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), next_(std::chrono::steady_clock::now() + kQuietFor) {}

void SlowProgress::report(std::size_t done) {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + kEvery;
  std::fprintf(stderr, "%s: %zu of %zu (%.0f%%)\n", what_.c_str(), done, total_,
               total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0);
  std::fflush(stderr);
}

}  // namespace pds
