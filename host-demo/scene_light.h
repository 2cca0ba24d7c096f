// scene_light.h: the light a command uses for a scene: the light options when any is given,
// else the light stored in the SVG, else the defaults (the rectangle covering the canvas).
#pragma once

#include <dlls/cpp/edit.hpp>

#include <string>
#include <vector>

#include "light_options.h"

namespace demo {

struct SceneLight {
    dlls_light_params params;
    std::string gelPath;    // as opened (absolute when it came from the SVG); empty = white
    std::string storedGel;  // as the document stores it (relative to the SVG when possible)
    bool fromDocument = false;
};

SceneLight resolveSceneLight(const dlls::Instance &instance, const std::vector<char> &svg,
                             const std::string &svgDir, const dlls_rect_d &canvas,
                             const LightOptions &options, bool optionsGiven);

// The path of `gel` as an SVG in svgDir should store it: relative when inside svgDir's tree.
std::string gelPathForDocument(const std::string &gel, const std::string &svgDir);

}  // namespace demo
