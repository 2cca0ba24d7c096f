// light_set_rules.h: what every set of lights obeys, however it arrives (a render call's
// dlls_light_set, a stored set read from JSON or written): at most kMaxLights lights, names
// unique and at most kMaxLightNameBytes bytes, colours in [0, kMaxLightColor] and at most
// kMaxLightPower times the intensity, the ambient a fraction per channel. Each check throws Error
// naming the value.
#pragma once

#include <cstddef>
#include <string>

#include "core/error.h"
#include "core/geometry.h"
#include "core/rgb.h"

namespace dlls {

inline constexpr size_t kMaxLights = 16;
inline constexpr size_t kMaxLightNameBytes = 63;
inline constexpr double kMaxLightColor = 1e30;

// Error(Limit) beyond kMaxLights.
void requireLightCount(size_t count);
// "ambient[c] must be in [0, 1], got v".
void requireAmbient(const RgbFactor &ambient);
// The most a light's colour times its intensity may be per channel: with a gel's largest
// transmission (65504) and the geometry's gain the irradiance, summed over the lights, stays
// far inside a float's range.
inline constexpr double kMaxLightPower = 1e30;
// "color[c] must be in [0, 1e+30], got v"; "color[c] x intensity must be at most 1e+30 ...".
void requireLightColor(const RgbFactor &color, double intensity);

// Light k's name against lights 0 .. k-1 (nameAt(j) is light j's): "the name "x" is also
// lights[j]'s (names are unique in a set)". Unnamed lights are all allowed.
template <class NameAt>
void requireUniqueName(size_t k, NameAt &&nameAt) {
    const std::string &name = nameAt(k);
    if (name.empty()) return;
    for (size_t other = 0; other < k; ++other)
        if (nameAt(other) == name)
            throwInvalid("the name \"" + name + "\" is also lights[" + std::to_string(other) +
                         "]'s (names are unique in a set)");
}

}  // namespace dlls
