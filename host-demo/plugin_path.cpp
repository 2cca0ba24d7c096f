#include "plugin_path.h"

#include <cstdlib>
#include <filesystem>

namespace demo {

std::string findPlugin(const std::string &explicitPath) {
    if (!explicitPath.empty()) return explicitPath;
    if (const char *env = std::getenv("DLLS_PLUGIN"); env && *env) return env;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) return (exe.parent_path() / "libdlls.so").string();
    return "libdlls.so";
}

}  // namespace demo
