// light_api.cpp: "dlls.light/1": gestures -> derived light, shadow handle, slope form.
#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_convert.h"

namespace dlls::abi {
namespace {

Light deriveFromC(const dlls_light_params *params) {
    return Light::derive(lightParamsFromC(readVersionedInput(params, "params")));
}

dlls_result DLLS_ABI paramsDefault(dlls_instance inst, dlls_light_params *params) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(params, "params");
        writeVersionedOutput(params, lightParamsToC(LightParams{}));
    });
}

dlls_result DLLS_ABI validate(dlls_instance inst, const dlls_light_params *params) {
    return guarded(inst, [&](dlls_instance_t &) {
        validateLightParams(lightParamsFromC(readVersionedInput(params, "params")));
    });
}

dlls_result DLLS_ABI derive(dlls_instance inst, const dlls_light_params *params,
                            dlls_light_derived *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        writeVersionedOutput(out, lightDerivedToC(deriveFromC(params)));
    });
}

dlls_result DLLS_ABI alphaSFromLength(dlls_instance inst, double shadowLength,
                                      double referenceHeight, double *alphaS) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(alphaS, "alpha_s");
        *alphaS = alphaSFromShadowLength(shadowLength, referenceHeight);
    });
}

dlls_result DLLS_ABI lengthFromAlphaS(dlls_instance inst, double alphaS, double referenceHeight,
                                      double *shadowLength) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(shadowLength, "shadow_length");
        *shadowLength = shadowLengthFromAlphaS(alphaS, referenceHeight);
    });
}

dlls_result DLLS_ABI evaluateRay(dlls_instance inst, const dlls_light_params *params,
                                 const double p[2], const double kappa[2], dlls_ray_eval *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(p, "p");
        requirePointer(kappa, "kappa");
        checkVersionedOutput(out, "out");
        for (int i = 0; i < 2; ++i) {
            if (!std::isfinite(p[i])) throwInvalid("p must be finite, got " + formatNumber(p[i]));
            if (!std::isfinite(kappa[i]))
                throwInvalid("kappa must be finite, got " + formatNumber(kappa[i]));
        }
        const Light light = deriveFromC(params);
        const Point2 point{p[0], p[1]};
        const Vector2 k{kappa[0], kappa[1]};
        const Vector2 sigma = light.slope(point, k);
        const Point2 u = light.gelCoord(point, k);
        dlls_ray_eval eval{};
        eval.struct_size = sizeof eval;
        eval.slope[0] = sigma.x;
        eval.slope[1] = sigma.y;
        eval.gel_uv[0] = u.x;
        eval.gel_uv[1] = u.y;
        eval.inside_gel = (u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1) ? 1u : 0u;
        eval.geometry_ratio = light.geometryRatio(sigma);
        writeVersionedOutput(out, eval);
    });
}

}  // namespace

const dlls_light_v1 &lightInterfaceV1() {
    static const dlls_light_v1 table = {paramsDefault,    validate,         derive,
                                        alphaSFromLength, lengthFromAlphaS, evaluateRay};
    return table;
}

}  // namespace dlls::abi
