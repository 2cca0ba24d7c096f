// light_help.h: the light options' help completed from the plugin's own description of the
// light's parameters ("dlls.light_fields/1"): their domains, units and defaults.
#pragma once

#include <dlls/dlls.h>
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace demo {

// The light JSON key an option sets ("--rect": texture_rect, "--alpha-s": alpha_s), or "".
std::string jsonKeyOfOption(const std::string &longName);

// "(0, 1], at least 1e-09 (default 0.8)" for the rows of one JSON key.
std::string describeFields(const std::vector<dlls_light_field_info> &rows, bool withDefault = true);

// Appends the description to every light option of `app` and its commands. An option whose
// own text states a default ("the whole canvas") keeps it.
void describeLightOptions(CLI::App &app, const std::vector<dlls_light_field_info> &fields);

// The same, from the plugin the command line names (--plugin, else the usual search); a
// plugin that cannot be loaded leaves the help as it is.
void describeLightOptionsFromPlugin(CLI::App &app, int argc, char **argv);

}  // namespace demo
