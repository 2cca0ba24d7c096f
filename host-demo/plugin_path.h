// plugin_path.h: where dlls-demo finds the plugin module.
#pragma once

#include <string>

namespace demo {

// --plugin PATH if given, else the SDK's search (dlls::findPluginModule: $DLLS_PLUGIN,
// $DLLS_PLUGIN_PATH, the install folder, beside the executable).
std::string findPlugin(const std::string &explicitPath);

}  // namespace demo
