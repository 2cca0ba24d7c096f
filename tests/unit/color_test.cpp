// The sRGB curves: the table-driven 8-bit encoder and the premultiplied decode table against the
// formulas they stand for.
#include "image/color.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace dlls {
namespace {

uint8_t byFormula(float linear) {
    return uint8_t(std::lround(linearToSrgb(linear) * 255.0f));
}

TEST(Color, TheEightBitEncoderIsTheFormulaForEveryFloatInRange) {
    // Every float in [0, 1] (1.07 billion would take a while: every 7th bit pattern, which
    // lands on both sides of every threshold many times over), then the thresholds' neighbours.
    int mismatches = 0;
    for (uint32_t bits = 0; bits <= 0x3f800000u; bits += 7) {
        const float x = std::bit_cast<float>(bits);
        if (linearToSrgb8(x) != byFormula(x) && ++mismatches < 5)
            ADD_FAILURE() << "x = " << x << ": " << int(linearToSrgb8(x)) << " vs "
                          << int(byFormula(x));
    }
    EXPECT_EQ(mismatches, 0);
    for (int code = 1; code < 256; ++code) {
        // The formula's own threshold for the code, and the floats around it.
        const float s = (float(code) - 0.5f) / 255.0f;
        const float t = s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
        float x = t;
        for (int k = 0; k < 64; ++k) x = std::nextafter(x, 0.0f);
        for (int k = 0; k < 128; ++k, x = std::nextafter(x, 2.0f))
            ASSERT_EQ(linearToSrgb8(x), byFormula(x)) << "x = " << x;
    }
    EXPECT_EQ(linearToSrgb8(-1), 0);
    EXPECT_EQ(linearToSrgb8(2), 255);
    EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::infinity()), 255);
    EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(Color, ThePremultipliedDecodeTableUnpremultipliesToTheNearestCode) {
    const PremultipliedDecode &decode = premultipliedDecode();
    for (int a = 0; a < 256; ++a)
        for (int c = 0; c <= a; ++c) {
            const float expected =
                a == 0 ? 0.0f
                       : srgbToLinear(float(std::min(255L, std::lround(c * 255.0 / a))) / 255.0f) *
                             (float(a) / 255.0f);
            ASSERT_EQ(decode[size_t(a)][size_t(c)], expected) << a << " " << c;
        }
    float px[4];
    linearFromArgb(decode, 0x80402010u, px);  // a 128, r 64, g 32, b 16
    EXPECT_EQ(px[0], decode[128][64]);
    EXPECT_EQ(px[2], decode[128][16]);
    EXPECT_EQ(px[3], 128 / 255.0f);
}

}  // namespace
}  // namespace dlls
