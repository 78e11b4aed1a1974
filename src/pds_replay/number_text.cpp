#include "pds_replay/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace pds::replay::detail {

std::string_view trimBlanks(std::string_view text) {
  constexpr std::string_view kBlanks = " \t";
  const auto first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

std::optional<double> parseFiniteNumber(std::string_view text) {
  text = trimBlanks(text);
  // from_chars refuses a leading '+', which spreadsheets and hand-written files do use.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string formatNumber(double value) {
  // Longest shortest-round-trip double: sign, 17 digits, point, exponent "e-308".
  std::array<char, 32> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) throw std::logic_error("formatNumber: buffer too small");
  return std::string(buffer.data(), ptr);
}

}  // namespace pds::replay::detail
