#include "image/color.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dlls {

float srgbToLinear(float encoded) {
    const float x = std::clamp(encoded, 0.0f, 1.0f);
    return x <= 0.04045f ? x * (1.0f / 12.92f) : std::pow((x + 0.055f) * (1.0f / 1.055f), 2.4f);
}

float linearToSrgb(float linear) {
    const float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

uint8_t linearToSrgb8(float linear) {
    return uint8_t(std::lround(linearToSrgb(linear) * 255.0f));
}

std::vector<float> linearRgbaFromCairo(cairo_surface_t *surface) {
    static const std::array<float, 256> decode = [] {
        std::array<float, 256> table{};
        for (int i = 0; i < 256; ++i) table[i] = srgbToLinear(float(i) / 255.0f);
        return table;
    }();
    cairo_surface_flush(surface);
    const int w = cairo_image_surface_get_width(surface),
              h = cairo_image_surface_get_height(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    const unsigned char *data = cairo_image_surface_get_data(surface);
    std::vector<float> out(size_t(w) * h * 4);
    for (int j = 0; j < h; ++j) {
        const auto *row = reinterpret_cast<const uint32_t *>(data + size_t(j) * stride);
        for (int i = 0; i < w; ++i) {
            const uint32_t argb = row[i];
            const int a = int(argb >> 24);
            float *px = &out[(size_t(j) * w + i) * 4];
            if (a == 0) {
                px[0] = px[1] = px[2] = px[3] = 0;
                continue;
            }
            const float alpha = float(a) / 255.0f;
            const int channels[3] = {int((argb >> 16) & 255), int((argb >> 8) & 255),
                                     int(argb & 255)};
            for (int c = 0; c < 3; ++c) {
                // Unpremultiply to the nearest 8-bit code, decode, premultiply in linear light.
                const int straight = std::min(255, int(std::lround(channels[c] * 255.0 / a)));
                px[c] = decode[straight] * alpha;
            }
            px[3] = alpha;
        }
    }
    return out;
}

}  // namespace dlls
