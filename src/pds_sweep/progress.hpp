// One progress line on the terminal at most every half second:
//   runs 120/441 (27%), 85.3 runs/s, eta 3.8 s
// The rate counts only the runs done by this invocation (a resumed sweep starts at its old count).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace pds::sweep {

class Progress {
 public:
  Progress(long total, long already_done, std::FILE* out, bool enabled);
  void update(long done);  // total runs done so far, including the resumed ones
  void finish(long done);  // a last line, whatever the time since the previous one
  static std::string line(long done, long total, double rate_per_s);

 private:
  void print(long done);
  long total_, start_done_;
  std::FILE* out_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point t0_, last_;
};

}  // namespace pds::sweep
