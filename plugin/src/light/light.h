// light.h: the derived Dual-Layer Light Source (docs/design.md, "The light, from canvas gestures")
// and the slope form of section 3 that every renderer evaluates.
//
// Rendering never materializes L_e, z_e or the emitter centre: they overflow as k -> 0,
// alpha_e -> 0 or alpha_s -> 0. An emitter sample is identified by kappa, its image in the
// canvas blur kernel; everything a renderer needs is a finite function of the ray slope.
//
//   quantity            unit           meaning
//   textureCenter       canvas units   c_t, centre of the texture rectangle
//   shadowDir           unit vector    s, the direction shadows fall
//   tanTheta            1              tau = sqrt(1 - a_s^2) / a_s
//   kernelAxisA/B       canvas units   semi-axis vectors of the blur ellipse on the canvas
//   gelHeight           canvas units   z_g
//   gelAxisU/V          unit vectors   the gel's axes, rotated by phi about c_t
#pragma once

#include "core/geometry.h"
#include "light/light_params.h"

namespace dlls {

class Light {
  public:
    // Validates `params` and derives the light. autoGelHeight is used when params.gelHeight is
    // 0 (the scene's 1.5 x tallest object top, or kDefaultGelHeight).
    static Light derive(const LightParams &params, double autoGelHeight = kDefaultGelHeight);

    // Light Public Methods (the slope form)

    // sigma(p, kappa) = -s tau + [(c_t - p) alpha_e + kappa (1 - alpha_e)] / z_g
    Vector2 slope(Point2 p, Vector2 kappa) const {
        return centerSlope + ((textureCenter - p) * alphaE + kappa * oneMinusAlphaE) * invGelHeight;
    }
    // u = R(-phi) (p - c_t + kappa) / (w_t, h_t) + 1/2; (0,0) is the top-left corner of the
    // texture, phi the gel's rotation about c_t.
    Point2 gelCoord(Point2 p, Vector2 kappa) const {
        const Vector2 d = gelLocal((p - textureCenter) + kappa);
        return {d.x * invTextureSize.x + 0.5, d.y * invTextureSize.y + 0.5};
    }
    // A canvas offset from the texture centre in the gel's own axes (at phi = 0 the same
    // numbers: x 1 + y 0 adds a zero).
    Vector2 gelLocal(Vector2 d) const {
        return {d.x * gelAxisU.x + d.y * gelAxisU.y, d.x * gelAxisV.x + d.y * gelAxisV.y};
    }
    // Half extents (x, y) on the canvas of the (rotated) texture rectangle.
    Vector2 textureHalfExtent() const {
        return {
            std::abs(gelAxisU.x) * 0.5 * textureSize.x + std::abs(gelAxisV.x) * 0.5 * textureSize.y,
            std::abs(gelAxisU.y) * 0.5 * textureSize.x +
                std::abs(gelAxisV.y) * 0.5 * textureSize.y};
    }
    bool gelRotated() const { return gelAxisU.y != 0; }
    // G / G_c = (cos(theta) / alpha_s)^4 = ((1 + tau^2) / (1 + |sigma|^2))^2.
    double geometryRatio(Vector2 sigma) const {
        const double r = onePlusTan2 / (1 + lengthSquared(sigma));
        return r * r;
    }
    // The same forms for a receiver at height h (the top of a raised object): the canvas
    // moves up to z = h. With D = 1 - alpha_e h / z_g:
    //   sigma_h = sigma(p, kappa) / D
    //   u_h     = R(-phi) [(p - c_t) + s tau h + kappa (1 - h / z_g)] / (w_t, h_t) / D + 1/2
    //   G / G_c = ((1 + tau^2) / (1 + |sigma_h|^2))^2 / D^2
    // One reciprocal serves all three; at h = 0 (D = 1) they equal the plain forms bit for bit.
    struct ReceiverForms {
        Point2 gelCoord;
        Vector2 slope;
        double geometryRatio;
    };
    ReceiverForms receiverFormsAt(Point2 p, double h, Vector2 kappa) const {
        const double invD = 1 / (1 - alphaE * h * invGelHeight);
        const Vector2 d = gelLocal((p - textureCenter) + shadowDir * (tanTheta * h) +
                                   kappa * (1 - h * invGelHeight));
        const Vector2 sigma = slope(p, kappa) * invD;
        return {{d.x * invTextureSize.x * invD + 0.5, d.y * invTextureSize.y * invD + 0.5},
                sigma,
                geometryRatio(sigma) * invD * invD};
    }

    // Maps a point v of the unit disk to kappa on the blur ellipse.
    Vector2 kappaFromDisk(Vector2 v) const { return kernelAxisA * v.x + kernelAxisB * v.y; }

    bool emitterAtInfinity() const { return atInfinity; }
    bool emitterHasArea() const { return params.blurA * params.blurB > 0; }
    bool hasBlur() const { return params.blurA > 0 || params.blurB > 0; }

    // Light Public Members (immutable after derive)
    LightParams params;
    double gelHeight = 0;  // z_g actually used
    // 1 / z_g and 1 / (w_t, h_t): the per-sample forms multiply (divisions dominated them).
    double invGelHeight = 0;
    Vector2 invTextureSize;
    Point2 textureCenter;
    Vector2 textureSize;
    // The gel's axes on the canvas: (cos phi, sin phi) and (-sin phi, cos phi).
    Vector2 gelAxisU{1, 0}, gelAxisV{0, 1};
    Vector2 shadowDir;  // normalized s
    double sinTheta = 0, tanTheta = 0, onePlusTan2 = 1;
    double alphaE = 0, oneMinusAlphaE = 1;
    Vector2 centerSlope;  // -s tau, the slope of the central ray
    Vector2 kernelAxisA, kernelAxisB;
    Vector3 omegaL;
    Point3 gelCenter;
    Vector2 gelSize;
    // The 3-D emitter, for reporting only (never used by renderers).
    bool atInfinity = true;  // alpha_e == 0, or z_e beyond double range
    double zE = 0;
    Point3 emitterCenter;
    Vector2 emitterSemiAxes;
    double lePaper = 0, leExact = 0;   // 0 without emitter area; may be +inf
    double centerIrradiancePaper = 1;  // exact centre irradiance under lePaper, / intensity
    double normalizationFactor = 1;    // N of docs/design.md, "The maths"
};

}  // namespace dlls
