// Strict number text for the drop record files: what the reader accepts and what the writer emits.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace pds::replay::detail {

// `text` without leading and trailing spaces and tabs.
std::string_view trimBlanks(std::string_view text);

// The whole of `text` (surrounding blanks allowed) as a finite decimal number ("12", "-1.5e3",
// "+0.25"); nullopt for anything else, including "nan", "inf" and trailing garbage.
std::optional<double> parseFiniteNumber(std::string_view text);

// The shortest text that parses back to exactly `value` (std::to_chars round-trip form).
std::string formatNumber(double value);

}  // namespace pds::replay::detail
