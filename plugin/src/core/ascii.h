// ascii.h: case-insensitive matching of the ASCII parts of hostile text (URL schemes, MIME
// types, CSS keywords, file extensions). Bytes beyond ASCII stay as they are (std::tolower on a
// negative char is undefined; these never call it with one).
#pragma once

#include <string>
#include <string_view>

namespace dlls {

inline std::string asciiLower(std::string_view s) {
    std::string out(s);
    for (char &c : out)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return out;
}

}  // namespace dlls
