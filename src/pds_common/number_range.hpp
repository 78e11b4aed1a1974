// Telling a number too large or too small for a double ("1e-400", "1e400") from text that is no
// number at all, so that the message can say which.
#pragma once

#include <string>
#include <string_view>

namespace pds {

// True when `text` (surrounding blanks allowed) is a well-formed decimal number whose magnitude a
// double cannot hold: it overflows, or underflows below the smallest denormal.
bool isOutOfDoubleRange(std::string_view text);

// The message for such a number: "out of range: ... found <quoted text>".
std::string outOfDoubleRangeMessage(std::string_view text);

}  // namespace pds
