// light_convert.h: C structs <-> core light types. The parameters convert row by row
// (light/light_fields.def).
#pragma once

#include <dlls/dlls.h>

#include "abi/guard.h"
#include "light/light.h"

namespace dlls::abi {

// The frozen fields; the parameters that came later keep their defaults.
LightParams lightParamsFromC(const dlls_light_params &c);
dlls_light_params lightParamsToC(const LightParams &params);
dlls_light_derived lightDerivedToC(const Light &light);

// A light struct of a later interface (dlls_set_light, dlls_stored_set_light,
// dlls_edit_light): the frozen `params` (its struct_size checked, named paramsName in
// messages) and the members beside it.
template <class CLight>
LightParams lightParamsFromCLight(const CLight &c, const char *paramsName) {
    LightParams p = lightParamsFromC(readEmbeddedInput(&c.params, paramsName));
#define DLLS_LIGHT_FIELD(...)
#define DLLS_LIGHT_FIELD_BESIDE(name, member, cMember, ...) p.member = c.cMember;
#include "light/light_fields.def"
#undef DLLS_LIGHT_FIELD
#undef DLLS_LIGHT_FIELD_BESIDE
    return p;
}

template <class CLight>
void lightParamsToCLight(const LightParams &p, CLight &c) {
    c.params = lightParamsToC(p);
#define DLLS_LIGHT_FIELD(...)
#define DLLS_LIGHT_FIELD_BESIDE(name, member, cMember, ...) c.cMember = p.member;
#include "light/light_fields.def"
#undef DLLS_LIGHT_FIELD
#undef DLLS_LIGHT_FIELD_BESIDE
}

}  // namespace dlls::abi
