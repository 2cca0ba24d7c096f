// light_options.h: the light options of the command-line contract (docs/cli.md).
#pragma once

#include <dlls/dlls.h>
#include <CLI/CLI.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace demo {

struct LightOptions {
    std::string gel, rect, shadowDir, alphaS, blur, alphaE, gelHeight, intensity, ambient;
    std::string normalize, color, name, gelRotation;
    // The lights the options modify (render, store): stored-light JSON files ("-": stdin),
    // each one light or a set, in order; else the SVG's stored lights unless ignoreStored,
    // else one light with the defaults.
    std::vector<std::string> lightFiles;
    bool ignoreStored = false;
    // The light the per-light options change: a 1-based index or a name (default: the first).
    std::string select;

    void addTo(CLI::App &app);
    // --light, --ignore-stored-light and --select (commands that read a scene).
    void addSourceTo(CLI::App &app);
    // True when any light option was given.
    bool anyGiven(const CLI::App &app) const;
    // True when an option that changes one light (not the set's ambient) was given.
    bool anyPerLightGiven(const CLI::App &app) const;

    // Applies the given per-light options over `params`, field by field; the others keep
    // their values (not --ambient: it belongs to the set). Throws std::invalid_argument with
    // a one-line message.
    void apply(dlls_light_params &params) const;
    // --color over a light's colour; --ambient over a set's (one number: grey).
    void applyColor(std::array<double, 3> &color) const;
    void applyAmbient(std::array<double, 3> &ambient) const;
    // --gel-rotation over a light's gel rotation (degrees).
    void applyRotation(double &degrees) const;
};

}  // namespace demo
