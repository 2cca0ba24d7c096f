/// @file
/// loader.hpp: loads a DLLS plugin module with dlopen and checks its ABI version before
/// anything else is touched. Header-only; a host links only libc (and libdl).
#pragma once

#include <dlfcn.h>
#include <dlls/dlls.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#if defined(DLLS_HAVE_PLUGIN_DIR_H) && !defined(DLLS_PLUGIN_DIR)
#include <dlls/dlls_plugin_dir.h>  // (installed with the SDK: pkg-config's Cflags ask for it)
#endif

namespace dlls {

/// A failed plugin call or load, with the result code and the plugin's message. Thrown only on
/// the host side of the boundary; the plugin itself never throws through the ABI.
class Failure : public std::runtime_error {
  public:
    Failure(dlls_result code, const std::string &message)
        : std::runtime_error(message), code_(code) {}
    dlls_result code() const { return code_; }

  private:
    dlls_result code_;
};

inline std::string versionString(dlls_version v) {
    return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

/// The module file name a plugin folder holds.
inline constexpr const char *kPluginFileName = "libdlls.so";

/// Where a host finds the plugin module, in order: `explicitPath` when given; $DLLS_PLUGIN (a
/// file); each folder of $DLLS_PLUGIN_PATH (colon-separated); DLLS_PLUGIN_DIR when the build
/// defines it (the installed package's plugin folder: find_package(dlls) defines it, pkg-config
/// gives it as `--variable=plugindir`); beside the executable; ../lib/dlls from the
/// executable's folder (an installed tree). The first that exists; else Failure naming every
/// place looked at.
inline std::string findPluginModule(const std::string &explicitPath = {}) {
    if (!explicitPath.empty()) return explicitPath;
    if (const char *file = std::getenv("DLLS_PLUGIN"); file && *file) return file;
    std::vector<std::string> folders;
    if (const char *path = std::getenv("DLLS_PLUGIN_PATH"); path && *path) {
        std::string list = path;
        for (size_t start = 0; start <= list.size();) {
            const size_t end = std::min(list.find(':', start), list.size());
            if (end > start) folders.push_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
#ifdef DLLS_PLUGIN_DIR
    folders.push_back(DLLS_PLUGIN_DIR);
#endif
    std::string exe(4096, '\0');
    const ssize_t n = readlink("/proc/self/exe", exe.data(), exe.size() - 1);
    if (n > 0) {
        exe.resize(size_t(n));
        const std::string dir = exe.substr(0, exe.find_last_of('/'));
        folders.push_back(dir);
        folders.push_back(dir + "/../lib/dlls");
    }
    std::string looked;
    for (const std::string &folder : folders) {
        const std::string candidate = folder + "/" + kPluginFileName;
        if (access(candidate.c_str(), R_OK) == 0) return candidate;
        looked += (looked.empty() ? "" : ", ") + folder;
    }
    throw Failure(DLLS_ERR_IO, std::string("no ") + kPluginFileName + " in " +
                                   (looked.empty() ? "any folder" : looked) +
                                   " (set DLLS_PLUGIN_PATH or DLLS_PLUGIN)");
}

/// An initialized plugin module. Move-only; deinitializes and unloads on destruction.
class Plugin {
  public:
    /// Loads `path` with RTLD_NOW | RTLD_LOCAL (so the plugin's dependencies never leak into the
    /// host's symbol namespace) and calls init. Throws Failure.
    explicit Plugin(const std::string &path) {
        dlerror();
        module_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module_) {
            const char *why = dlerror();
            throw Failure(DLLS_ERR_IO, "cannot load plugin " + path + ": " + (why ? why : "?"));
        }
        entry_ = static_cast<const dlls_plugin_entry *>(dlsym(module_, DLLS_ENTRY_SYMBOL));
        if (!entry_) {
            close();
            throw Failure(DLLS_ERR_UNSUPPORTED,
                          path + " is not a DLLS plugin (no " DLLS_ENTRY_SYMBOL " symbol)");
        }
        if (!dlls_version_is_compatible(entry_->abi_version)) {
            const dlls_version host{DLLS_ABI_VERSION_MAJOR, DLLS_ABI_VERSION_MINOR,
                                    DLLS_ABI_VERSION_PATCH};
            const std::string message =
                "plugin " + path + " has ABI " + versionString(entry_->abi_version) +
                ", incompatible with this host's ABI " + versionString(host);
            close();
            throw Failure(DLLS_ERR_VERSION_MISMATCH, message);
        }
        if (const dlls_result r = entry_->init(); r != DLLS_OK) {
            close();
            throw Failure(r, "plugin " + path + " failed to initialize");
        }
        initialized_ = true;
        core_ = interface<dlls_core_v1>(DLLS_CORE_ID);
        if (!core_) {
            close();
            throw Failure(DLLS_ERR_UNSUPPORTED, path + " lacks the " DLLS_CORE_ID " interface");
        }
    }
    Plugin(Plugin &&other) noexcept { *this = std::move(other); }
    Plugin &operator=(Plugin &&other) noexcept {
        if (this != &other) {
            close();
            std::swap(module_, other.module_);
            std::swap(entry_, other.entry_);
            std::swap(core_, other.core_);
            std::swap(initialized_, other.initialized_);
        }
        return *this;
    }
    Plugin(const Plugin &) = delete;
    Plugin &operator=(const Plugin &) = delete;
    ~Plugin() { close(); }

    const dlls_plugin_entry &entry() const { return *entry_; }
    const dlls_core_v1 &core() const { return *core_; }

    /// The plugin's table for `id`, or nullptr when it does not offer it.
    template <class Table>
    const Table *interface(const char *id) const {
        return static_cast<const Table *>(entry_->get_interface(id));
    }
    /// Like interface(), but throws Failure when the plugin lacks it.
    template <class Table>
    const Table &require(const char *id) const {
        if (const Table *table = interface<Table>(id)) return *table;
        throw Failure(DLLS_ERR_UNSUPPORTED,
                      std::string("the plugin lacks the ") + id + " interface");
    }

  private:
    void close() noexcept {
        if (initialized_ && entry_) entry_->deinit();
        if (module_) dlclose(module_);
        module_ = nullptr;
        entry_ = nullptr;
        core_ = nullptr;
        initialized_ = false;
    }

    void *module_ = nullptr;
    const dlls_plugin_entry *entry_ = nullptr;
    const dlls_core_v1 *core_ = nullptr;
    bool initialized_ = false;
};

}  // namespace dlls
