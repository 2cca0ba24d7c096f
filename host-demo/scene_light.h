// scene_light.h: the lights a command uses for a scene (stored lights, modified by options).
#pragma once

#include <dlls/cpp/edit.hpp>

#include <array>
#include <string>
#include <vector>

#include "light_options.h"

namespace demo {

struct SceneLight {
    dlls_light_params params;
    std::string gelPath;    // the gel file; empty = white
    std::string storedGel;  // as the document stores it (relative to the SVG's folder)
    bool fromDocument = false;
    std::string name;
    std::array<double, 3> color{1, 1, 1};
    double gelRotationDeg = 0;
};

struct SceneLights {
    std::vector<SceneLight> lights;
    std::array<double, 3> ambient{0.2, 0.2, 0.2};
    size_t selected = 0;        // the light the per-light options changed
    bool fromDocument = false;  // the SVG's stored lights (not --light files or defaults)
};

// The light's gel (null when white): a document's gel is read only inside svgDir (or
// allowedDirs), or from the document itself when it is embedded ("#id").
dlls::Gel loadSceneGel(const dlls::RenderApi &api, const SceneLight &light,
                       const std::vector<char> &svg, const std::string &svgDir,
                       const std::vector<std::string> &allowedDirs = {});

// The default light of a scene: the defaults with the rectangle on the canvas.
SceneLight defaultSceneLight(const dlls::LightApi &lightApi, const dlls_rect_d &canvas);

// The lights a command uses: options.lightFiles', else (unless options.ignoreStored) the ones
// the SVG stores, else one default light; then the options given change the fields they
// name of the selected light (--gel replaces its gel with a file the user names) and the
// set's ambient. addLight appends a default light first and selects it (store --add).
SceneLights resolveSceneLights(const dlls::Instance &instance, const std::vector<char> &svg,
                               const std::string &svgDir, const dlls_rect_d &canvas,
                               const LightOptions &options, bool addLight = false);

// Index of the light `which` names (1-based index or name); std::invalid_argument if none.
size_t findLight(const SceneLights &set, const std::string &which, const std::string &option);

// The path of `gel` as an SVG in svgDir should store it: relative to svgDir. A gel outside
// svgDir's tree is refused (std::runtime_error): documents name gels only inside their folder.
std::string gelPathForDocument(const std::string &gel, const std::string &svgDir);

// The set as dlls.render/2 takes it; gels holds each light's gel handle (NULL: white), kept
// alive by the caller for the renders.
dlls::LightSet renderSetOf(const SceneLights &set, const std::vector<dlls_gel> &gels);

}  // namespace demo
