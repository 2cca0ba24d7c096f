// light_set_convert.h: the lights of a render call (dlls.render/1's one light or a
// dlls_light_set), validated and derived for the scene they light.
#pragma once

#include <dlls/dlls.h>

#include <vector>

#include "render/light_set.h"
#include "scene/scene.h"

namespace dlls::abi {

struct RenderLights {
    std::vector<SetLight> lights;
    RgbFactor ambient{0.2, 0.2, 0.2};
    // Per light: the object indices excluded by the host (no_shadow_ids, no_light_ids).
    std::vector<std::vector<bool>> noShadow, noLight;
};

// Derives a light for `scene`: gel_height 0 becomes 1.5 x the tallest object top; an object
// reaching the gel is an error naming it.
Light deriveForScene(const LightParams &params, const Scene &scene);

// dlls.render/1's light: one white, unnamed light; the ambient is params->ambient, grey.
RenderLights renderLightsFromV1(const dlls_light_params *params, dlls_gel gel, const Scene &scene);

// A dlls_light_set: sizes, count, names (unique), colours, ambient and each light checked;
// messages about a light name it ("lights[2]: ...").
RenderLights renderLightsFromSet(const dlls_light_set *set, const Scene &scene);

}  // namespace dlls::abi
