#include "plugin_path.h"

#include <dlls/cpp/loader.hpp>

namespace demo {

std::string findPlugin(const std::string &explicitPath) {
    return dlls::findPluginModule(explicitPath);
}

}  // namespace demo
