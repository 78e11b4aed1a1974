#include "pds_common/quoted_text.hpp"

#include <cstdio>

namespace pds {

std::string quoteInput(std::string_view text) {
  std::string out = "'";
  const std::string_view shown = text.substr(0, kQuotedPrefix);
  for (const char ch : shown) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    } else {
      out += ch;
    }
  }
  if (shown.size() == text.size()) return out + "'";
  return out + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace pds
