// pixel_pack.h: a view of pixels converted to the packed pixels a file stores.
#pragma once

#include <cstdint>
#include <vector>

#include "image/pixel_view.h"

namespace dlls {

// Float files keep `channels` (3 or 4) linear floats; 8- and 16-bit files sRGB-encoded
// integers (alpha linear). Float views are encoded for integer files, 8-bit views linearized
// for float files (and widened, exactly, for 16-bit ones).
struct PackedPixels {
    std::vector<float> floats;
    std::vector<uint8_t> bytes;
    std::vector<uint16_t> words;
};
PackedPixels packPixels(const PixelView &view, int bits, int channels);

}  // namespace dlls
