#include "image/color.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

namespace dlls {

float srgbToLinear(float encoded) {
    const float x = std::clamp(encoded, 0.0f, 1.0f);
    return x <= 0.04045f ? x * (1.0f / 12.92f) : std::pow((x + 0.055f) * (1.0f / 1.055f), 2.4f);
}

float linearToSrgb(float linear) {
    const float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

namespace {

uint8_t encodeByFormula(float linear) {
    return uint8_t(std::lround(linearToSrgb(linear) * 255.0f));
}

// thresholds[k]: the least float whose code is at least k (k = 1..255); start[b]: the code of
// the bucket [b, b + 1) / kBuckets's lower end, from which at most a few thresholds follow.
struct EncodeTable {
    static constexpr int kBuckets = 4096;
    std::array<float, 257> thresholds{};
    std::array<uint8_t, kBuckets + 1> start{};
    EncodeTable() {
        thresholds[0] = 0;
        for (int k = 1; k < 256; ++k) {
            // Bisection over the ordered bit patterns of the floats in [0, 1].
            uint32_t lo = 0, hi = 0x3f800000u;
            while (lo < hi) {
                const uint32_t mid = lo + (hi - lo) / 2;
                if (encodeByFormula(std::bit_cast<float>(mid)) >= k)
                    hi = mid;
                else
                    lo = mid + 1;
            }
            thresholds[size_t(k)] = std::bit_cast<float>(lo);
        }
        thresholds[256] = std::numeric_limits<float>::infinity();
        for (int b = 0; b <= kBuckets; ++b) start[size_t(b)] = encodeByFormula(float(b) / kBuckets);
    }
};

}  // namespace

uint8_t linearToSrgb8(float linear) {
    static const EncodeTable table;
    if (!(linear > 0)) return 0;  // NaN too
    if (linear >= 1) return 255;
    int code = table.start[size_t(linear * EncodeTable::kBuckets)];
    while (linear >= table.thresholds[size_t(code) + 1]) ++code;
    return uint8_t(code);
}

const PremultipliedDecode &premultipliedDecode() {
    static const PremultipliedDecode table = [] {
        PremultipliedDecode t{};
        for (int a = 1; a < 256; ++a) {
            const float alpha = float(a) / 255.0f;
            for (int c = 0; c < 256; ++c) {
                const int straight = std::min(255, int(std::lround(c * 255.0 / a)));
                t[size_t(a)][size_t(c)] = srgbToLinear(float(straight) / 255.0f) * alpha;
            }
        }
        return t;
    }();
    return table;
}

std::vector<float> linearRgbaFromCairo(cairo_surface_t *surface) {
    const PremultipliedDecode &decode = premultipliedDecode();
    cairo_surface_flush(surface);
    const int w = cairo_image_surface_get_width(surface),
              h = cairo_image_surface_get_height(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const unsigned char *data = cairo_image_surface_get_data(surface);
    std::vector<float> out(size_t(w) * h * 4);
    for (int j = 0; j < h; ++j) {
        const auto *row = reinterpret_cast<const uint32_t *>(data + size_t(j) * stride);
        for (int i = 0; i < w; ++i) linearFromArgb(decode, row[i], &out[(size_t(j) * w + i) * 4]);
    }
    return out;
}

}  // namespace dlls
