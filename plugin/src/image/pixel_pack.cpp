#include "image/pixel_pack.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "image/color.h"

namespace dlls {
namespace {

float unit(float v) {
    return v > 0 ? (v < 1 ? v : 1.0f) : 0.0f;
}  // NaN -> 0
uint16_t word(float v) {
    return uint16_t(std::lround(unit(v) * 65535.0f));
}

}  // namespace

PackedPixels packPixels(const PixelView &view, int bits, int channels) {
    PackedPixels out;
    const bool floatFile = bits == 32;  // else 8 or 16
    const int w = view.width, h = view.height;
    const bool inputFloat = view.format != PixelFormat::Rgba8Srgb;
    const int inChannels = view.format == PixelFormat::RgbF32 ? 3 : 4;
    (floatFile ? out.floats.reserve(size_t(w) * h * channels)
               : out.bytes.reserve(size_t(w) * h * channels));
    for (int j = 0; j < h; ++j) {
        const uint8_t *row = view.row(j);
        for (int i = 0; i < w; ++i) {
            float px[4] = {0, 0, 0, 1};
            uint8_t bx[4] = {0, 0, 0, 255};
            if (inputFloat) {
                std::memcpy(px, row + size_t(i) * inChannels * 4, size_t(inChannels) * 4);
            } else {
                std::memcpy(bx, row + size_t(i) * 4, 4);
                for (int c = 0; c < 3; ++c) px[c] = srgbToLinear(bx[c] / 255.0f);
                px[3] = bx[3] / 255.0f;
            }
            for (int c = 0; c < channels; ++c) {
                if (floatFile)
                    out.floats.push_back(px[c]);
                else if (bits == 16)
                    out.words.push_back(
                        !inputFloat ? uint16_t(bx[c] * 257)
                                    : word(c < 3 ? linearToSrgb(unit(px[c])) : unit(px[3])));
                else if (inputFloat)
                    out.bytes.push_back(
                        c < 3 ? linearToSrgb8(px[c])
                              : uint8_t(std::lround(std::clamp(px[3], 0.0f, 1.0f) * 255)));
                else
                    out.bytes.push_back(bx[c]);
            }
        }
    }
    return out;
}

}  // namespace dlls
