// document_folders.h: where a document's files may come from: --base-dir (the folder its
// relative references resolve in; default the scene's own) and --allow-dir (further folders),
// passed to the plugin, which reads nothing outside them.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace demo {

struct DocumentFolders {
    std::string baseDir;
    std::vector<std::string> allowed;

    void addTo(CLI::App &command);
    // The base folder for `scene`, every folder checked to exist (std::invalid_argument
    // naming the option otherwise).
    std::string base(const std::string &scene) const;
};

}  // namespace demo
