// test_scene.h: scenes for unit tests, from SVG body markup on a w x h canvas.
#pragma once

#include <memory>
#include <string>

#include "scene/scene.h"

namespace dlls::testing {

inline std::shared_ptr<const Scene> sceneFrom(const std::string &body, int w = 160, int h = 120) {
    const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " +
                            std::to_string(w) + " " + std::to_string(h) + "'>" + body + "</svg>";
    return Scene::load({reinterpret_cast<const uint8_t *>(svg.data()), svg.size()}, "", {});
}

}  // namespace dlls::testing
