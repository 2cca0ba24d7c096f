// light_params.h: the designer's gestures, in canvas units (DESIGN.md section 2).
#pragma once

#include "core/geometry.h"

namespace dlls {

enum class Normalization { Exact = 0, Paper = 1 };

struct LightParams {
    Rect textureRect{0, 0, 100, 100};
    Vector2 shadowDir{1, 1};  // any non-zero length; normalized on derivation
    double alphaS = 0.8;      // cos of the light's angle from the canvas normal, (0, 1]
    double blurA = 0, blurB = 0, blurAngleDeg = 0;  // blur ellipse on the canvas
    double alphaE = 0;                              // z_g / z_e, [0, 1)
    double gelHeight = 0;                           // z_g; 0 = automatic (resolved by deriveLight)
    double intensity = 1;  // irradiance at the texture centre, white gel, unshadowed
    double ambient = 0.2;  // fraction of the art's colour kept in full shadow
    // The gel's rotation about the rectangle's centre, degrees from +x toward +y (as SVG's
    // rotate()); |value| <= kMaxGelRotationDeg.
    double gelRotationDeg = 0;
    Normalization normalization = Normalization::Exact;
    bool operator==(const LightParams &) const = default;
};

// The smallest alpha_s accepted: tan(theta) stays below 1e9, so slopes and their squares stay
// far from overflow.
inline constexpr double kMinAlphaS = 1e-9;
// The length domain (dlls_light.h DLLS_MIN_LENGTH ...): every derived quantity stays finite.
inline constexpr double kMinLength = 1e-12, kMaxLength = 1e12, kMaxCoordinate = 1e15;
inline constexpr double kMaxIntensity = 1e30;
inline constexpr double kDefaultGelHeight = 100.0;
inline constexpr double kMaxGelRotationDeg = 1e6;

// Throws Error(InvalidArgument) with a message naming the first value out of its domain.
void validateLightParams(const LightParams &params);

// The shadow handle: an object of height referenceHeight casts a shadow of length shadowLength.
double alphaSFromShadowLength(double shadowLength, double referenceHeight);
double shadowLengthFromAlphaS(double alphaS, double referenceHeight);

// tan(theta) = sqrt(1 - a^2) / a, with 1 - a^2 formed as (1 - a)(1 + a) to keep it exact near 1.
double tanThetaFromAlphaS(double alphaS);

}  // namespace dlls
