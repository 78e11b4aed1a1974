// A progress line on stderr for work that turns out slow (a huge record's smoothing): nothing for
// the first seconds, then one line every few seconds, so short runs stay quiet.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace pds {

class SlowProgress {
 public:
  SlowProgress(std::string what, std::size_t total);
  // Cheap to call often: looks at the clock once every 4096 calls.
  void update(std::size_t done) {
    if ((++calls_ & 4095u) == 0) report(done);
  }

 private:
  void report(std::size_t done);
  std::string what_;
  std::size_t total_;
  std::size_t calls_ = 0;
  std::chrono::steady_clock::time_point next_;
};

}  // namespace pds
