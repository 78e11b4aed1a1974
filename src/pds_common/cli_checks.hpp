// The checks every tool's numeric command-line options share (CLI11 validators). CLI11's own
// PositiveNumber and Range let "nan" through and no count has an upper bound; these refuse NaN,
// infinities and values outside the option's sane range, naming the option (CLI11 prefixes it).
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "pds_common/physical_bounds.hpp"
#include "pds_common/quoted_text.hpp"

namespace pds::cli {

// A finite number in [lo, hi] (or (lo, hi] when `above_lo`), with its unit for the message.
inline CLI::Validator finiteIn(double lo, double hi, const std::string& unit = "", bool above_lo = false) {
  const std::string range = (above_lo ? "above " : "from ") + pds::shortNumber(lo) + " to " + pds::shortNumber(hi) +
                            (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0') return "expected a number " + range + ", got " + pds::quoteInput(s);
        if (errno == ERANGE || !std::isfinite(v)) return "expected a finite number " + range + ", got " + pds::quoteInput(s);
        if (v < lo || v > hi || (above_lo && !(v > lo))) return "expected a number " + range + ", got " + pds::quoteInput(s);
        return "";
      },
      (above_lo ? "in (" : "in [") + pds::shortNumber(lo) + ", " + pds::shortNumber(hi) + "]" + (unit.empty() ? "" : " " + unit));
}

// A whole number in [lo, hi].
inline CLI::Validator countIn(long long lo, long long hi) {
  const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
          return "expected a whole number " + range + ", got " + pds::quoteInput(s);
        return "";
      },
      "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

// Worker threads: 0 means all cores.
inline constexpr long long kMaxThreads = 4096;
// An iteration limit, a number of starts or simulations.
inline constexpr long long kMaxIterations = 1000000;

}  // namespace pds::cli
