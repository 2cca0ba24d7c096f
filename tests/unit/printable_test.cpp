// Text from documents made safe to hand on (core/printable.h). Yardstick: byte strings written
// out by hand.
#include <gtest/gtest.h>

#include <string>

#include "core/printable.h"

namespace dlls {
namespace {

TEST(Printable, KeepsValidTextAndEscapesTheRest) {
    EXPECT_EQ(printableUtf8("plain ascii, caf\xc3\xa9, \xe2\x82\xac, \xf0\x9f\x92\xa1"),
              "plain ascii, caf\xc3\xa9, \xe2\x82\xac, \xf0\x9f\x92\xa1");
    // Controls (a terminal escape, a forged line), DEL, C1 controls, invalid bytes, overlong
    // forms, surrogates, a truncated sequence.
    EXPECT_EQ(printableUtf8("a\x1b[31mb\nc\x7f"), "a\\x1b[31mb\\x0ac\\x7f");
    EXPECT_EQ(printableUtf8("\xc2\x85"), "\\xc2\\x85");
    EXPECT_EQ(printableUtf8("\xff\xfe"), "\\xff\\xfe");
    EXPECT_EQ(printableUtf8("\xc0\xaf"), "\\xc0\\xaf");
    EXPECT_EQ(printableUtf8("\xed\xa0\x80"), "\\xed\\xa0\\x80");
    EXPECT_EQ(printableUtf8("\xe2\x82"), "\\xe2\\x82");
    // A literal backslash-x stays distinguishable from an escape.
    EXPECT_EQ(printableUtf8("\\x41"), "\\\\x41");
    EXPECT_EQ(printableUtf8("a\\b"), "a\\b");
}

TEST(Printable, PrefixesEndOnACharactersBoundary) {
    const std::string euro = "ab\xe2\x82\xac";  // 5 bytes: a, b, then one 3-byte character
    EXPECT_EQ(utf8Prefix(euro, 10), 5u);
    EXPECT_EQ(utf8Prefix(euro, 5), 5u);
    EXPECT_EQ(utf8Prefix(euro, 4), 2u);
    EXPECT_EQ(utf8Prefix(euro, 3), 2u);
    EXPECT_EQ(utf8Prefix(euro, 2), 2u);
    EXPECT_EQ(utf8Prefix(euro, 0), 0u);
}

}  // namespace
}  // namespace dlls
