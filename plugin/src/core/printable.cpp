#include "core/printable.h"

#include <cstdint>

namespace dlls {
namespace {

// The length of the valid UTF-8 sequence at s[at] (1-4), or 0 when it is not one.
size_t sequenceAt(std::string_view s, size_t at) {
    const auto byte = [&](size_t k) { return uint8_t(s[k]); };
    const uint8_t b = byte(at);
    if (b < 0x80) return 1;
    const size_t n = b >= 0xc2 && b <= 0xdf   ? 2
                     : b >= 0xe0 && b <= 0xef ? 3
                     : b >= 0xf0 && b <= 0xf4 ? 4
                                              : 0;
    if (n == 0 || at + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k)
        if ((byte(at + k) & 0xc0) != 0x80) return 0;
    // Overlong three- and four-byte forms, surrogates and code points past U+10FFFF.
    const uint8_t c = byte(at + 1);
    if ((b == 0xe0 && c < 0xa0) || (b == 0xed && c >= 0xa0) || (b == 0xf0 && c < 0x90) ||
        (b == 0xf4 && c >= 0x90))
        return 0;
    return n;
}

}  // namespace

std::string printableUtf8(std::string_view s) {
    static const char *hex = "0123456789abcdef";
    std::string out;
    out.reserve(s.size());
    for (size_t at = 0; at < s.size();) {
        const size_t n = sequenceAt(s, at);
        const uint8_t b = uint8_t(s[at]);
        // C1 controls are U+0080..U+009F: 0xc2 followed by 0x80..0x9f.
        const bool control = (n == 1 && (b < 0x20 || b == 0x7f)) ||
                             (n == 2 && b == 0xc2 && uint8_t(s[at + 1]) < 0xa0);
        if (n == 0 || control) {
            for (size_t k = 0; k < (n ? n : 1); ++k) {
                const uint8_t v = uint8_t(s[at + k]);
                out += "\\x";
                out += hex[v >> 4];
                out += hex[v & 15];
            }
            at += n ? n : 1;
            continue;
        }
        if (b == '\\' && at + 1 < s.size() && s[at + 1] == 'x') out += '\\';
        out.append(s.substr(at, n));
        at += n;
    }
    return out;
}

size_t utf8Prefix(std::string_view s, size_t maxBytes) {
    if (s.size() <= maxBytes) return s.size();
    size_t end = maxBytes;
    // Back off the continuation bytes of a sequence the cut would split.
    while (end > 0 && (uint8_t(s[end]) & 0xc0) == 0x80) --end;
    return end;
}

}  // namespace dlls
