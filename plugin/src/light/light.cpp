#include "light/light.h"

#include <cmath>

#include "core/error.h"
#include "light/normalization.h"

namespace dlls {
namespace {

bool isFinite(Point3 p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace

Light Light::derive(const LightParams &params, double autoGelHeight) {
    validateLightParams(params);
    Light light;
    light.params = params;
    light.gelHeight = params.gelHeight > 0 ? params.gelHeight : autoGelHeight;
    if (!(light.gelHeight >= kMinLength && light.gelHeight <= kMaxLength))
        throwInvalid("the automatic gel height must be in [1e-12, 1e12], got " +
                     formatNumber(light.gelHeight));
    const double zG = light.gelHeight;

    light.textureCenter = params.textureRect.center();
    light.textureSize = params.textureRect.size();
    light.gelAxisU = unitFromDegreesExact(params.gelRotationDeg);
    light.gelAxisV = {-light.gelAxisU.y, light.gelAxisU.x};
    light.invGelHeight = 1 / light.gelHeight;
    light.invTextureSize = {1 / light.textureSize.x, 1 / light.textureSize.y};
    // Subnormal sizes have no finite reciprocal: no renderer could use them.
    if (!std::isfinite(light.invGelHeight))
        throwInvalid("gel_height is too small, got " + formatNumber(light.gelHeight));
    if (!std::isfinite(light.invTextureSize.x) || !std::isfinite(light.invTextureSize.y))
        throwInvalid("texture_rect is too small, got " + formatNumber(light.textureSize.x) + " x " +
                     formatNumber(light.textureSize.y));

    // Shadow direction and length. With alpha_s = 1 the direction is irrelevant (may be zero).
    const double dirLength = length(params.shadowDir);
    light.shadowDir = dirLength > 0 ? params.shadowDir / dirLength : Vector2{1, 0};
    const double alphaS = params.alphaS;
    light.sinTheta = std::sqrt((1 - alphaS) * (1 + alphaS));
    light.tanTheta = light.sinTheta / alphaS;
    light.onePlusTan2 = 1 + light.tanTheta * light.tanTheta;
    light.centerSlope = -light.shadowDir * light.tanTheta;
    light.omegaL = {-light.shadowDir.x * light.sinTheta, -light.shadowDir.y * light.sinTheta,
                    alphaS};

    light.alphaE = params.alphaE;
    light.oneMinusAlphaE = 1 - params.alphaE;

    // The blur kernel on the canvas: the k_a axis at blurAngleDeg, k_b perpendicular to it.
    const Vector2 axisDirA = unitFromDegrees(params.blurAngleDeg);
    const Vector2 axisDirB{-axisDirA.y, axisDirA.x};
    light.kernelAxisA = axisDirA * params.blurA;
    light.kernelAxisB = axisDirB * params.blurB;

    // The gel: (z_g / alpha_s) omega_l from the texture centre, scaled by (1 - alpha_e) so that
    // seen from the emitter centre it lands exactly on the texture rectangle.
    const Point2 gelXY = light.textureCenter + light.centerSlope * zG;
    light.gelCenter = {gelXY.x, gelXY.y, zG};
    light.gelSize = light.textureSize * light.oneMinusAlphaE;

    // The emitter (reported only): z_e = z_g / alpha_e; semi-axes (1/alpha_e - 1) k.
    light.atInfinity = true;
    if (params.alphaE > 0) {
        const double zE = zG / params.alphaE;
        const Point2 emitterXY = light.textureCenter + light.centerSlope * zE;
        const Point3 center{emitterXY.x, emitterXY.y, zE};
        if (std::isfinite(zE) && isFinite(center)) {
            light.atInfinity = false;
            light.zE = zE;
            light.emitterCenter = center;
            const double scale = light.oneMinusAlphaE / params.alphaE;
            light.emitterSemiAxes = {scale * params.blurA, scale * params.blurB};
        }
    }

    // Normalization. Under the paper's L_e, the centre irradiance relative to I_c is the mean
    // of the geometry ratio over the kernel, seen through slopes: kappa (1 - alpha_e) / z_g.
    const double slopeScale = light.oneMinusAlphaE / zG;
    light.centerIrradiancePaper =
        light.hasBlur()
            ? meanGeometryRatioOverEllipse(light.centerSlope, light.kernelAxisA * slopeScale,
                                           light.kernelAxisB * slopeScale, light.onePlusTan2)
            : 1.0;
    if (!(std::isfinite(light.centerIrradiancePaper) && light.centerIrradiancePaper > 0))
        throw Error(ErrorCode::Internal, "exact normalization failed to converge");
    light.normalizationFactor =
        params.normalization == Normalization::Exact ? 1.0 / light.centerIrradiancePaper : 1.0;

    if (light.emitterHasArea()) {
        const double a2 = alphaS * alphaS;
        light.lePaper = params.intensity * zG * zG /
                        (M_PI * light.oneMinusAlphaE * light.oneMinusAlphaE * a2 * a2 *
                         params.blurA * params.blurB);
        light.leExact = light.lePaper / light.centerIrradiancePaper;
    }

    if (!isFinite(light.gelCenter) || !std::isfinite(light.gelSize.x) ||
        !std::isfinite(light.gelSize.y))
        throwInvalid("the light's geometry overflows double precision (gel centre " +
                     formatNumber(light.gelCenter.x) + ", " + formatNumber(light.gelCenter.y) +
                     "); reduce the shadow length or the gel height");
    return light;
}

}  // namespace dlls
