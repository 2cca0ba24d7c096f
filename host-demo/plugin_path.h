// plugin_path.h: where dlls-demo finds the plugin module.
#pragma once

#include <string>

namespace demo {

// --plugin PATH if given, else $DLLS_PLUGIN, else libdlls.so next to the executable.
std::string findPlugin(const std::string &explicitPath);

}  // namespace demo
