// store_command.h: `dlls-demo store SCENE.svg [light] [-o OUT.svg] [--add | --remove-light L |
// --remove | --print | --list]`: writes the lights into the SVG's metadata (in place unless
// -o), so the lit design travels as one file.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "document_folders.h"
#include "light_options.h"

namespace demo {

struct StoreOptions {
    std::string scene, output, removeLight;
    bool remove = false, print = false, list = false, add = false;
    LightOptions light;
    DocumentFolders folders;
    const CLI::App *command_ = nullptr;

    void addTo(CLI::App &command);
    int run(const std::string &pluginPath) const;
};

}  // namespace demo
