#include "pds_common/readable_number.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pds {

namespace {
constexpr double kRoundingNoise = 1e-9;
constexpr double kPlainBelow = 1e7, kPlainFrom = 1e-3;

// "-0.00" -> "0.00", "-0" -> "0".
std::string withoutNegativeZero(std::string s) {
  if (s.empty() || s[0] != '-') return s;
  if (s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);
  return s;
}
}  // namespace

std::string significantText(double value, int digits, double reference) {
  if (!std::isfinite(value)) return kNoNumberText;
  digits = std::max(digits, 1);
  const double a = std::fabs(value);
  if (a == 0.0 || a < kRoundingNoise * std::fabs(reference)) return "0";
  if (a < kPlainFrom || a >= kPlainBelow) return fmt::format("{:.{}e}", value, digits - 1);
  const double rounded = std::fabs(std::stod(fmt::format("{:.{}e}", value, digits - 1)));  // 9.99996 -> 10
  const int integer_digits = static_cast<int>(std::floor(std::log10(rounded))) + 1;
  return withoutNegativeZero(fmt::format("{:.{}f}", value, std::max(0, digits - integer_digits)));
}

std::string fixedText(double value, int decimals, bool plus) {
  if (!std::isfinite(value)) return kNoNumberText;
  const std::string s = withoutNegativeZero(fmt::format("{:.{}f}", value, std::max(decimals, 0)));
  return plus && s[0] != '-' && s.find_first_not_of("0.") != std::string::npos ? "+" + s : s;
}

std::string percentText(double percent) { return fixedText(percent, 1); }

}  // namespace pds
