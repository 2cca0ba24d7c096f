// light_document.h: lights as a document stores them (their gestures and gels), as JSON.
//
// One light ("dlls.light", version 1; what dlls.document/1 reads and writes):
//   {"format": "dlls.light", "version": 1, "gel": "blinds.svg",
//    "texture_rect": [x, y, w, h], "shadow_dir": [dx, dy], "alpha_s": a,
//    "blur": [ka, kb, degrees], "alpha_e": a, "gel_height": z, "intensity": i,
//    "ambient": a, "normalize": "exact" | "paper"}
// A set of lights ("dlls.lights", version 1; dlls.document/2):
//   {"format": "dlls.lights", "version": 1, "ambient": [r, g, b],
//    "lights": [{"name": "key", "color": [r, g, b], "gel": ..., "texture_rect": ...,
//                "gel_rotation": degrees, ...}]}
// each light with the one-light keys but format, version and ambient (the set's), plus an
// optional name, colour and gel rotation. A one-light document reads as a set of one (ambient
// grey).
//
// Numbers are written in the shortest form that reads back to the same double, so a light
// round-trips exactly. Reading is strict (hostile input is expected: it may come from any
// SVG): the size is bounded, unknown or repeated keys, wrong types and out-of-domain values
// are errors naming the field; absent fields take the defaults.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/rgb.h"
#include "light/light_params.h"
#include "light/light_set_rules.h"

namespace dlls {

struct StoredLight {
    LightParams params;
    std::string gel;  // UTF-8 path as written (relative to the document); empty = white
    bool operator==(const StoredLight &) const;
};

struct StoredSetLight {
    StoredLight light;  // light.params.ambient is not used (the set's is)
    std::string name;   // unique in the set, or empty
    RgbFactor color{1, 1, 1};
    bool operator==(const StoredSetLight &) const;
};

struct StoredLightSet {
    RgbFactor ambient{0.2, 0.2, 0.2};
    std::vector<StoredSetLight> lights;
    bool operator==(const StoredLightSet &) const = default;
};

inline constexpr size_t kMaxGelPathBytes = 1023;
// What the readers accept, and more than any valid set writes: 16 lights, each a 1023-byte gel
// path and a 63-byte name of characters JSON escapes six bytes long, and about 1 KiB of fields
// (under 128 KiB; the writers check that what they write reads back).
inline constexpr size_t kMaxLightJsonBytes = 256 << 10;

// Throws Error(InvalidArgument) for an invalid light.
std::string lightToJson(const StoredLight &light);
// Throws Error(Parse, Unsupported, Limit or InvalidArgument) naming what was wrong.
StoredLight lightFromJson(std::string_view json);

// Throws Error(InvalidArgument or Limit) for an invalid set (names unique, colours in
// [0, kMaxLightColor], ambient in [0, 1], at most kMaxLights lights: light_set_rules.h).
void validateLightSet(const StoredLightSet &set);
std::string lightSetToJson(const StoredLightSet &set);
// Reads either form (a one-light document is a set of one with its ambient, grey).
StoredLightSet lightSetFromJson(std::string_view json);
// The one light a set is, when dlls.document/1 can say it exactly (one white light, a grey
// ambient); else throws Error(Unsupported).
StoredLight singleLightOf(const StoredLightSet &set);

}  // namespace dlls
