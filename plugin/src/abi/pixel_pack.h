// pixel_pack.h: a host image view converted to the packed pixels a file stores.
#pragma once

#include <dlls/dlls.h>

#include <cstdint>
#include <vector>

namespace dlls::abi {

// Float files keep `channels` (3 or 4) linear floats; 8-bit files sRGB bytes. Float views are
// sRGB-encoded for 8-bit files, 8-bit views linearized for float files.
struct PackedPixels {
    std::vector<float> floats;
    std::vector<uint8_t> bytes;
};
PackedPixels packPixels(const dlls_image_view &view, bool floatFile, int channels);

}  // namespace dlls::abi
