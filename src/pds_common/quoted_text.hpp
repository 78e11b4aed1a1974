// Text from an input file, fit to quote in a message: control bytes (NUL, escape, ...) shown as
// \xNN so they neither cut nor garble the message, and a long field cut to a short prefix.
#pragma once

#include <string>
#include <string_view>

namespace pds {

// 'text' in single quotes; beyond kQuotedPrefix characters: 'prefix...' (N bytes).
std::string quoteInput(std::string_view text);

inline constexpr std::size_t kQuotedPrefix = 40;

}  // namespace pds
