#include "pds_sweep/progress.hpp"

#include <unistd.h>

#include <cmath>

namespace pds::sweep {

namespace {
constexpr double kInterval_s = 0.5;
}

Progress::Progress(long total, long already_done, std::FILE* out, bool enabled)
    : total_(total), start_done_(already_done), out_(out), enabled_(enabled), tty_(::isatty(::fileno(out)) != 0),
      t0_(std::chrono::steady_clock::now()), last_(t0_) {}

std::string Progress::line(long done, long total, double rate) {
  char b[160];
  const double pct = total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  if (rate > 0.0) {
    const double eta = static_cast<double>(total - done) / rate;
    std::snprintf(b, sizeof b, "runs %ld/%ld (%.0f%%), %.1f runs/s, eta %.1f s", done, total, std::floor(pct), rate, eta);
  } else {
    std::snprintf(b, sizeof b, "runs %ld/%ld (%.0f%%)", done, total, std::floor(pct));
  }
  return b;
}

void Progress::print(long done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done - start_done_) / elapsed : 0.0;
  std::fprintf(out_, tty_ ? "\r%s\033[K" : "%s\n", line(done, total_, rate).c_str());
  std::fflush(out_);
}

void Progress::update(long done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < kInterval_s) return;
  last_ = now;
  print(done);
}

void Progress::finish(long done) {
  if (!enabled_) return;
  print(done);
  if (tty_) std::fputc('\n', out_);
}

}  // namespace pds::sweep
