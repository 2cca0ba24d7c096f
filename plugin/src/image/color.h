// color.h: sRGB <-> linear light, and Cairo's premultiplied 8-bit pixels as linear floats.
#pragma once

#include <cairo.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/cairo_image.h"

namespace dlls {

// The IEC 61966-2-1 transfer functions.
float srgbToLinear(float encoded);
float linearToSrgb(float linear);
// round(255 linearToSrgb(linear)), by a table of the 255 thresholds between codes (bit for bit
// the same as the formula; NaN encodes as 0).
uint8_t linearToSrgb8(float linear);

// Cairo's premultiplied sRGB bytes as linear premultiplied floats: entry [a][c] is colour byte c
// under alpha byte a, unpremultiplied to the nearest code, decoded, times a / 255.
using PremultipliedDecode = std::array<std::array<float, 256>, 256>;
const PremultipliedDecode &premultipliedDecode();

// One Cairo ARGB32 pixel as linear premultiplied RGBA.
inline void linearFromArgb(const PremultipliedDecode &decode, uint32_t argb, float *px) {
    const uint32_t a = argb >> 24;
    const auto &row = decode[a];
    px[0] = row[(argb >> 16) & 255];
    px[1] = row[(argb >> 8) & 255];
    px[2] = row[argb & 255];
    px[3] = float(a) / 255.0f;
}

// A Cairo ARGB32 surface (premultiplied, sRGB-encoded) as linear premultiplied RGBA floats.
std::vector<float> linearRgbaFromCairo(cairo_surface_t *surface);

// Rasterizes with draw(cairo_t *) into a w x h ARGB32 surface; returns linear premultiplied
// RGBA. Throws Error(OutOfMemory) when Cairo cannot allocate the surface.
template <class Draw>
std::vector<float> rasterizeLinearRgba(int w, int h, Draw &&draw) {
    CairoImage image(CAIRO_FORMAT_ARGB32, w, h);
    image.draw(draw);
    return linearRgbaFromCairo(image.surface());
}

// The coverage in [0, 1] of a w x h A8 image, row-major and tight.
inline std::vector<float> coverageOf(const CairoImage &image, int w, int h) {
    std::vector<float> coverage(size_t(w) * h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            coverage[size_t(j) * w + i] = image.data()[size_t(j) * image.stride() + i] / 255.0f;
    return coverage;
}

// Rasterizes with draw(cairo_t *) into a w x h A8 surface; returns its coverage in [0, 1].
template <class Draw>
std::vector<float> rasterizeCoverage(int w, int h, Draw &&draw) {
    CairoImage image(CAIRO_FORMAT_A8, w, h);
    image.draw(draw);
    return coverageOf(image, w, h);
}

}  // namespace dlls
