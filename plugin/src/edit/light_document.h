// light_document.h: a light as a document stores it (its gestures and its gel), as JSON.
//
//   {"format": "dlls.light", "version": 1, "gel": "blinds.svg",
//    "texture_rect": [x, y, w, h], "shadow_dir": [dx, dy], "alpha_s": a,
//    "blur": [ka, kb, degrees], "alpha_e": a, "gel_height": z, "intensity": i,
//    "ambient": a, "normalize": "exact" | "paper"}
//
// Numbers are written in the shortest form that reads back to the same double, so a light
// round-trips exactly. Reading is strict (hostile input is expected: it may come from any
// SVG): the size is bounded, unknown or repeated keys, wrong types and out-of-domain values
// are errors naming the field; absent fields take the defaults.
#pragma once

#include <string>
#include <string_view>

#include "light/light_params.h"

namespace dlls {

struct StoredLight {
    LightParams params;
    std::string gel;  // UTF-8 path as written (relative to the document); empty = white
    bool operator==(const StoredLight &) const;
};

inline constexpr size_t kMaxLightJsonBytes = 65536;
inline constexpr size_t kMaxGelPathBytes = 1023;

// Throws Error(InvalidArgument) for an invalid light.
std::string lightToJson(const StoredLight &light);
// Throws Error(Parse, Unsupported, Limit or InvalidArgument) naming what was wrong.
StoredLight lightFromJson(std::string_view json);

}  // namespace dlls
