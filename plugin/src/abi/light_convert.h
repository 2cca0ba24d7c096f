// light_convert.h: C structs <-> core light types.
#pragma once

#include <dlls/dlls.h>

#include "light/light.h"

namespace dlls::abi {

LightParams lightParamsFromC(const dlls_light_params &c);
dlls_light_params lightParamsToC(const LightParams &params);
dlls_light_derived lightDerivedToC(const Light &light);

}  // namespace dlls::abi
