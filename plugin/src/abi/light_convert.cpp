#include "abi/light_convert.h"

#include "light/light_fields.h"

namespace dlls::abi {

LightParams lightParamsFromC(const dlls_light_params &c) {
    LightParams p;
#define DLLS_LIGHT_FIELD(name, member, cMember, ...) assignField(p.member, fieldNumber(c.cMember));
#define DLLS_LIGHT_FIELD_BESIDE(...)
#include "light/light_fields.def"
#undef DLLS_LIGHT_FIELD
#undef DLLS_LIGHT_FIELD_BESIDE
    return p;
}

dlls_light_params lightParamsToC(const LightParams &p) {
    dlls_light_params c{};
    c.struct_size = sizeof c;
#define DLLS_LIGHT_FIELD(name, member, cMember, ...) assignField(c.cMember, fieldNumber(p.member));
#define DLLS_LIGHT_FIELD_BESIDE(...)
#include "light/light_fields.def"
#undef DLLS_LIGHT_FIELD
#undef DLLS_LIGHT_FIELD_BESIDE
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
