#include "abi/light_convert.h"

namespace dlls::abi {

LightParams lightParamsFromC(const dlls_light_params &c) {
    LightParams p;
    p.textureRect = {c.texture_rect.x, c.texture_rect.y, c.texture_rect.width,
                     c.texture_rect.height};
    p.shadowDir = {c.shadow_dir[0], c.shadow_dir[1]};
    p.alphaS = c.alpha_s;
    p.blurA = c.blur_a;
    p.blurB = c.blur_b;
    p.blurAngleDeg = c.blur_angle_deg;
    p.alphaE = c.alpha_e;
    p.gelHeight = c.gel_height;
    p.intensity = c.intensity;
    p.ambient = c.ambient;
    p.normalization = static_cast<Normalization>(c.normalization);
    return p;
}

dlls_light_params lightParamsToC(const LightParams &p) {
    dlls_light_params c{};
    c.struct_size = sizeof c;
    c.normalization = static_cast<uint32_t>(p.normalization);
    c.texture_rect = {p.textureRect.x, p.textureRect.y, p.textureRect.width, p.textureRect.height};
    c.shadow_dir[0] = p.shadowDir.x;
    c.shadow_dir[1] = p.shadowDir.y;
    c.alpha_s = p.alphaS;
    c.blur_a = p.blurA;
    c.blur_b = p.blurB;
    c.blur_angle_deg = p.blurAngleDeg;
    c.alpha_e = p.alphaE;
    c.gel_height = p.gelHeight;
    c.intensity = p.intensity;
    c.ambient = p.ambient;
    return c;
}

dlls_light_derived lightDerivedToC(const Light &l) {
    dlls_light_derived c{};
    c.struct_size = sizeof c;
    c.flags = (l.atInfinity ? uint32_t{DLLS_EMITTER_AT_INFINITY} : 0u) |
              (l.emitterHasArea() ? 0u : uint32_t{DLLS_EMITTER_ZERO_AREA});
    c.omega_l[0] = l.omegaL.x;
    c.omega_l[1] = l.omegaL.y;
    c.omega_l[2] = l.omegaL.z;
    c.shadow_dir[0] = l.shadowDir.x;
    c.shadow_dir[1] = l.shadowDir.y;
    c.tan_theta = l.tanTheta;
    c.gel_height = l.gelHeight;
    c.gel_center[0] = l.gelCenter.x;
    c.gel_center[1] = l.gelCenter.y;
    c.gel_center[2] = l.gelCenter.z;
    c.gel_size[0] = l.gelSize.x;
    c.gel_size[1] = l.gelSize.y;
    if (!l.atInfinity) {
        c.emitter_center[0] = l.emitterCenter.x;
        c.emitter_center[1] = l.emitterCenter.y;
        c.emitter_center[2] = l.emitterCenter.z;
        c.emitter_semi_axes[0] = l.emitterSemiAxes.x;
        c.emitter_semi_axes[1] = l.emitterSemiAxes.y;
        c.z_e = l.zE;
    }
    c.emitter_angle_deg = l.params.blurAngleDeg;
    c.L_e_paper = l.lePaper;
    c.L_e_exact = l.leExact;
    c.center_irradiance_paper = l.centerIrradiancePaper;
    c.normalization_factor = l.normalizationFactor;
    return c;
}

}  // namespace dlls::abi
