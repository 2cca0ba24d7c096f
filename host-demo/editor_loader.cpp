#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "editor/editor_module.h"

namespace demo {

int runEditorModule(const EditorOptions &options) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe", ec);
    const std::vector<std::filesystem::path> candidates = {
        exe.parent_path() / kEditorModule,
        exe.parent_path() / ".." / "lib" / "dlls" / kEditorModule};
    std::string tried;
    for (const std::filesystem::path &path : candidates) {
        if (!std::filesystem::exists(path, ec)) {
            tried += (tried.empty() ? "" : ", ") + path.string();
            continue;
        }
        void *module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            const char *why = dlerror();
            throw std::runtime_error("cannot load the editor " + path.string() + ": " +
                                     (why ? why : "unknown error"));
        }
        const auto entry = reinterpret_cast<EditorEntry>(dlsym(module, kEditorEntry));
        if (!entry) throw std::runtime_error(path.string() + " is not the dlls-demo editor");
        std::string error;
        const int status = entry(kEditorModuleVersion, &options, &error);
        if (status < 0) throw std::runtime_error(error);
        return status;  // (the module stays loaded: GTK cannot be unloaded)
    }
    throw std::runtime_error("the editor module " + std::string(kEditorModule) +
                             " is not installed (looked for " + tried + ")");
}

}  // namespace demo
