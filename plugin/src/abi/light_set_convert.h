// light_set_convert.h: the lights of a render call (dlls.render/1's one light or a
// dlls_light_set), validated and derived for the scene they light.
#pragma once

#include <dlls/dlls.h>

#include <vector>

#include "render/scene_render.h"
#include "scene/scene.h"

namespace dlls::abi {

// dlls.render/1's light: one white, unnamed light; the ambient is params->ambient, grey.
RenderLights renderLightsFromV1(const dlls_light_params *params, dlls_gel gel, const Scene &scene);

// A dlls_light_set: sizes, count, names (unique), colours, ambient and each light checked;
// messages about a light name it ("lights[2]: ...").
RenderLights renderLightsFromSet(const dlls_light_set *set, const Scene &scene);

}  // namespace dlls::abi
