#include "light/light_params.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/require.h"
#include "light/light_fields.h"

namespace dlls {

LightParams::LightParams() {
    for (const LightField &field : lightFields()) field.set(*this, field.defaultValue);
}

void validateLightParams(const LightParams &p) {
    for (const LightField &field : lightFields()) validateField(field, field.get(p));
    if (p.shadowDir.x == 0 && p.shadowDir.y == 0 && p.alphaS < 1)
        throwInvalid("shadow_dir must not be zero when alpha_s < 1 (got 0,0 with alpha_s " +
                     formatNumber(p.alphaS) + ")");
}

double tanThetaFromAlphaS(double alphaS) {
    return std::sqrt((1 - alphaS) * (1 + alphaS)) / alphaS;
}

double alphaSFromShadowLength(double shadowLength, double referenceHeight) {
    requireNonNegative("shadow_length", shadowLength);
    requirePositive("reference_height", referenceHeight);
    const double alphaS = referenceHeight / std::hypot(shadowLength, referenceHeight);
    // A handle dragged to the horizon clamps to the longest supported shadow, never to 0.
    return std::max(alphaS, kMinAlphaS);
}

double shadowLengthFromAlphaS(double alphaS, double referenceHeight) {
    requireFinite("alpha_s", alphaS);
    if (!(alphaS >= kMinAlphaS && alphaS <= 1))
        throwInvalid("alpha_s must be in [" + formatNumber(kMinAlphaS) + ", 1], got " +
                     formatNumber(alphaS));
    requirePositive("reference_height", referenceHeight);
    return referenceHeight * tanThetaFromAlphaS(alphaS);
}

}  // namespace dlls
