// printable.h: text from hostile documents made safe to hand on. Names, ids and paths come from
// documents and hosts as arbitrary bytes; messages that quote them must still be valid UTF-8
// without control characters (a terminal escape or a forged line in a host's log), and a fixed
// buffer must not end inside a character.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace dlls {

// s with every byte that is not part of a valid, printable UTF-8 character (invalid sequences,
// C0 and C1 controls, DEL) written as \xNN; a backslash before "x" is doubled, so the form
// reads back unambiguously.
std::string printableUtf8(std::string_view s);

// The length of the longest prefix of s of at most maxBytes bytes that does not end inside a
// UTF-8 sequence.
size_t utf8Prefix(std::string_view s, size_t maxBytes);

}  // namespace dlls
