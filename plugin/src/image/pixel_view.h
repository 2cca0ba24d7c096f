// pixel_view.h: a window of pixels in memory, as a host lends it (rows rowBytes apart).
#pragma once

#include <cstdint>

namespace dlls {

enum class PixelFormat {
    RgbF32,    // 3 x float32, linear light
    RgbaF32,   // 4 x float32, linear light, alpha 1
    Rgba8Srgb  // 4 x uint8, sRGB-encoded, straight alpha
};

struct PixelView {
    void *pixels = nullptr;
    int64_t rowBytes = 0;
    int width = 0, height = 0;
    PixelFormat format = PixelFormat::RgbF32;
    uint8_t *row(int j) const { return static_cast<uint8_t *>(pixels) + int64_t(j) * rowBytes; }
};

}  // namespace dlls
