// finite_number.h: a whole string as one finite number (std::from_chars: no locale, no
// leading or trailing characters, no inf or nan).
#pragma once

#include <charconv>
#include <cmath>
#include <string_view>

namespace dlls {

inline bool parseFiniteNumber(std::string_view text, double &out) {
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size() &&
           std::isfinite(out);
}

}  // namespace dlls
