// render_command.h: `dlls-demo render SCENE.svg -o OUT.png [--irradiance OUT.exr] ...`.
// Renders beyond one call's pixel budget (or with --tile N) go tile by tile into tiled
// EXR / TIFF files ("dlls.image-stream/1"), in memory bounded by the tile size.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "document_folders.h"
#include "light_options.h"

namespace demo {

struct RenderOptions {
    std::string scene, output, irradiance, lightMap, depth = "8";
    std::string quality = "final", samples, seed, scale, dpi, width, height, threads, tile, region;
    DocumentFolders folders;
    bool lightArt = false, report = false;
    std::vector<std::string> profiles;  // --profile ID=SPEC, repeated
    LightOptions light;
    const CLI::App *command_ = nullptr;  // to tell whether any light option was given

    void addTo(CLI::App &command);
    int run(const std::string &pluginPath) const;
};

}  // namespace demo
