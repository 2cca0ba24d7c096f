#include "light/light_params.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace dlls {
namespace {

void requireFinite(const char *name, double value) {
    if (!std::isfinite(value))
        throwInvalid(std::string(name) + " must be a finite number, got " + formatNumber(value));
}

void requirePositive(const char *name, double value) {
    requireFinite(name, value);
    if (!(value > 0)) throwInvalid(std::string(name) + " must be > 0, got " + formatNumber(value));
}

void requireNonNegative(const char *name, double value) {
    requireFinite(name, value);
    if (!(value >= 0))
        throwInvalid(std::string(name) + " must be >= 0, got " + formatNumber(value));
}

void requireAtMost(const char *name, double value, double most) {
    if (!(std::abs(value) <= most))
        throwInvalid(std::string(name) + " must be at most " + formatNumber(most) +
                     " in magnitude, got " + formatNumber(value));
}

void requireLength(const char *name, double value) {
    requirePositive(name, value);
    if (!(value >= kMinLength && value <= kMaxLength))
        throwInvalid(std::string(name) + " must be in [" + formatNumber(kMinLength) + ", " +
                     formatNumber(kMaxLength) + "], got " + formatNumber(value));
}

}  // namespace

void validateLightParams(const LightParams &p) {
    requireFinite("texture_rect.x", p.textureRect.x);
    requireFinite("texture_rect.y", p.textureRect.y);
    requireAtMost("texture_rect.x", p.textureRect.x, kMaxCoordinate);
    requireAtMost("texture_rect.y", p.textureRect.y, kMaxCoordinate);
    requireLength("texture_rect.width", p.textureRect.width);
    requireLength("texture_rect.height", p.textureRect.height);

    requireFinite("alpha_s", p.alphaS);
    if (!(p.alphaS > 0 && p.alphaS <= 1))
        throwInvalid("alpha_s must be in (0, 1], got " + formatNumber(p.alphaS));
    if (p.alphaS < kMinAlphaS)
        throwInvalid("alpha_s below " + formatNumber(kMinAlphaS) +
                     " is not supported (shadows longer than 1e9 x height), got " +
                     formatNumber(p.alphaS));

    requireFinite("shadow_dir.x", p.shadowDir.x);
    requireFinite("shadow_dir.y", p.shadowDir.y);
    if (p.shadowDir.x == 0 && p.shadowDir.y == 0 && p.alphaS < 1)
        throwInvalid("shadow_dir must not be zero when alpha_s < 1 (got 0,0 with alpha_s " +
                     formatNumber(p.alphaS) + ")");

    requireNonNegative("blur_a", p.blurA);
    requireNonNegative("blur_b", p.blurB);
    requireAtMost("blur_a", p.blurA, kMaxLength);
    requireAtMost("blur_b", p.blurB, kMaxLength);
    requireFinite("blur_angle_deg", p.blurAngleDeg);

    requireFinite("alpha_e", p.alphaE);
    if (!(p.alphaE >= 0 && p.alphaE < 1))
        throwInvalid("alpha_e must be in [0, 1), got " + formatNumber(p.alphaE));

    requireNonNegative("gel_height", p.gelHeight);
    if (p.gelHeight != 0) requireLength("gel_height", p.gelHeight);
    requirePositive("intensity", p.intensity);
    requireAtMost("intensity", p.intensity, kMaxIntensity);
    requireFinite("ambient", p.ambient);
    if (!(p.ambient >= 0 && p.ambient <= 1))
        throwInvalid("ambient must be in [0, 1], got " + formatNumber(p.ambient));
    requireFinite("gel_rotation_deg", p.gelRotationDeg);
    requireAtMost("gel_rotation_deg", p.gelRotationDeg, kMaxGelRotationDeg);
    if (p.normalization != Normalization::Exact && p.normalization != Normalization::Paper)
        throwInvalid("normalization must be 0 (exact) or 1 (paper), got " +
                     std::to_string(static_cast<int>(p.normalization)));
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
