// light_params.h: the designer's gestures, in canvas units (docs/design.md, "The light, from canvas
// gestures").
#pragma once

#include "core/geometry.h"

namespace dlls {

enum class Normalization { Exact = 0, Paper = 1 };

// The members' defaults, domains and names are the rows of light_fields.def.
struct LightParams {
    LightParams();  // every member at its default

    Rect textureRect;
    Vector2 shadowDir;                  // any non-zero length; normalized on derivation
    double alphaS;                      // cos of the light's angle from the canvas normal, (0, 1]
    double blurA, blurB, blurAngleDeg;  // blur ellipse on the canvas
    double alphaE;                      // z_g / z_e, [0, 1)
    double gelHeight;                   // z_g; 0 = automatic (resolved by deriveLight)
    double intensity;                   // irradiance at the texture centre, white gel, unshadowed
    double ambient;                     // fraction of the art's colour kept in full shadow
    // The gel's rotation about the rectangle's centre, degrees from +x toward +y (as SVG's
    // rotate()).
    double gelRotationDeg;
    Normalization normalization;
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
