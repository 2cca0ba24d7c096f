// render_command.h: `dlls-demo render SCENE.svg -o OUT.png [--irradiance OUT.exr] ...`.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "light_options.h"

namespace demo {

struct RenderOptions {
    std::string scene, output, irradiance;
    std::string quality = "final", samples, seed, scale = "1", threads;
    bool lightArt = false;
    LightOptions light;

    void addTo(CLI::App &command);
    int run(const std::string &pluginPath) const;
};

}  // namespace demo
