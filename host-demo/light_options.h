// light_options.h: the light options of the command-line contract (DESIGN.md section 5).
#pragma once

#include <dlls/dlls.h>
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace demo {

struct LightOptions {
    std::string gel, rect, shadowDir, alphaS, blur, alphaE, gelHeight, intensity, ambient;
    std::string normalize;
    // The light the options modify (render, store): a stored-light JSON file ("-": stdin),
    // else the SVG's stored light unless ignoreStored, else the defaults.
    std::string lightFile;
    bool ignoreStored = false;

    void addTo(CLI::App &app);
    // --light and --ignore-stored-light (commands that read a scene).
    void addSourceTo(CLI::App &app);
    // True when any light option was given.
    bool anyGiven(const CLI::App &app) const;

    // Applies the given options over `params`, field by field; the others keep their values.
    // Throws std::invalid_argument with a one-line message.
    void apply(dlls_light_params &params) const;
};

}  // namespace demo
