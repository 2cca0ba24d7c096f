// light_options.h: the light options of the command-line contract (DESIGN.md section 5).
#pragma once

#include <dlls/dlls.h>
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace demo {

struct LightOptions {
    std::string gel, rect, shadowDir, alphaS, blur, alphaE, gelHeight, intensity, ambient;
    std::string normalize = "exact";

    void addTo(CLI::App &app);
    // True when any light option was given (a light stored in the SVG is used otherwise).
    bool anyGiven(const CLI::App &app) const;

    // Applies the given options over `params` (the defaults: params_default, with the rect set
    // to the canvas). Throws std::invalid_argument with a one-line message.
    void apply(dlls_light_params &params) const;
};

}  // namespace demo
