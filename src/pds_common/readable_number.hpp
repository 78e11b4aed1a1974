// Numbers for people (report pages, summaries): one way everywhere. A value that is rounding noise
// next to its scale reads 0 (not -4.446e-14), costs keep their significant digits, percentages one
// decimal, and no page says "-0.0". Not for files a program reads back (those keep every digit).
#pragma once

#include <string>

namespace pds {

// What a page shows for a number that is not there (NaN, infinite).
inline constexpr const char* kNoNumberText = "\u2013";

// `digits` significant digits (all integer digits kept: 12346, 31.97, 0.004512), scientific below
// 1e-3 and from 1e7 up; "0" when |value| < 1e-9 |reference| (a difference that is rounding noise).
std::string significantText(double value, int digits = 4, double reference = 1.0);

// `decimals` digits after the point ("-0.00" shows as "0.00"); with `plus`, a + before positives.
std::string fixedText(double value, int decimals, bool plus = false);

// A percentage (the value is already in %), one decimal, without the % sign: "-20460.0", "0.0".
std::string percentText(double percent);

}  // namespace pds
