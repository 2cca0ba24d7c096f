#include "light/light_set_rules.h"

#include <cmath>

namespace dlls {

void requireLightCount(size_t count) {
    if (count > kMaxLights)
        throw Error(ErrorCode::Limit, "a light set holds at most " + std::to_string(kMaxLights) +
                                          " lights, got " + std::to_string(count));
}

void requireAmbient(const RgbFactor &ambient) {
    for (size_t c = 0; c < 3; ++c)
        if (!(std::isfinite(ambient[c]) && ambient[c] >= 0 && ambient[c] <= 1))
            throwInvalid("ambient[" + std::to_string(c) + "] must be in [0, 1], got " +
                         formatNumber(ambient[c]));
}

void requireLightColor(const RgbFactor &color, double intensity) {
    for (size_t c = 0; c < 3; ++c) {
        if (!(std::isfinite(color[c]) && color[c] >= 0 && color[c] <= kMaxLightColor))
            throwInvalid("color[" + std::to_string(c) + "] must be in [0, " +
                         formatNumber(kMaxLightColor) + "], got " + formatNumber(color[c]));
        if (!(color[c] * intensity <= kMaxLightPower))
            throwInvalid("color[" + std::to_string(c) + "] x intensity must be at most " +
                         formatNumber(kMaxLightPower) +
                         " (so that the irradiance stays finite), "
                         "got " +
                         formatNumber(color[c]) + " x " + formatNumber(intensity));
    }
}

}  // namespace dlls
