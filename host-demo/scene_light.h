// scene_light.h: the light a command uses for a scene (a stored light, modified by options).
#pragma once

#include <dlls/cpp/edit.hpp>

#include <string>
#include <vector>

#include "light_options.h"

namespace demo {

struct SceneLight {
    dlls_light_params params;
    std::string gelPath;    // the gel file; empty = white
    std::string storedGel;  // as the document stores it (relative to the SVG's folder)
    bool fromDocument = false;
};

// The light's gel (null when white): a document's gel is read only inside svgDir (or
// allowedDirs), or from the document itself when it is embedded ("#id").
dlls::Gel loadSceneGel(const dlls::RenderApi &api, const SceneLight &light,
                       const std::vector<char> &svg, const std::string &svgDir,
                       const std::vector<std::string> &allowedDirs = {});

// The light a command uses: options.lightFile's, else (unless options.ignoreStored) the one
// the SVG stores, else the defaults with the rectangle on the canvas; then the options given
// change the fields they name (--gel replaces the gel with a file the user names).
SceneLight resolveSceneLight(const dlls::Instance &instance, const std::vector<char> &svg,
                             const std::string &svgDir, const dlls_rect_d &canvas,
                             const LightOptions &options);

// The path of `gel` as an SVG in svgDir should store it: relative to svgDir. A gel outside
// svgDir's tree is refused (std::runtime_error): documents name gels only inside their folder.
std::string gelPathForDocument(const std::string &gel, const std::string &svgDir);

}  // namespace demo
