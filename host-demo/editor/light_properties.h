// light_properties.h: the editor's dialog for what a light has besides its handles: its name
// and its colour (linear RGB, shown as sRGB hex times a strength, as designers pick colours).
#pragma once

#include <gtk/gtk.h>

#include <array>
#include <functional>
#include <optional>
#include <string>

namespace demo {

struct LightProperties {
    std::string name;
    std::array<double, 3> color{1, 1, 1};  // linear, each >= 0
};

// "#rrggbb" (sRGB) for a linear colour whose components are at most 1.
std::string hexFromLinear(const std::array<double, 3> &linear);
// The linear colour of "#rrggbb" or "#rgb"; nullopt when the text is neither.
std::optional<std::array<double, 3>> linearFromHex(const std::string &hex);

// A modal dialog over `parent`; the edited properties, or nullopt when cancelled. `check`
// returns "" or why the properties cannot be taken (a name in use), shown in the dialog;
// `shown` is called once the dialog is on screen.
std::optional<LightProperties> runLightProperties(
    GtkWindow *parent, const LightProperties &start,
    const std::function<std::string(const LightProperties &)> &check,
    const std::function<void()> &shown);

}  // namespace demo
