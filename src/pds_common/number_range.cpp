#include "pds_common/number_range.hpp"

#include <charconv>
#include <system_error>

#include "pds_common/quoted_text.hpp"

namespace pds {

bool isOutOfDoubleRange(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return false;
  text = text.substr(first, text.find_last_not_of(" \t") - first + 1);
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  return ec == std::errc::result_out_of_range && ptr == text.data() + text.size();
}

std::string outOfDoubleRangeMessage(std::string_view text) {
  return "number out of range: a double holds magnitudes from about 4.9e-324 to 1.8e308, found " +
         quoteInput(text);
}

}  // namespace pds
