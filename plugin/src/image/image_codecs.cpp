#include "image/image_codecs.h"

#include <dlfcn.h>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "core/error.h"

namespace dlls {
namespace {

std::atomic<const ImageCodecs *> loaded{nullptr};

// The folder of the object this code is linked into (libdlls.so, or a test executable), made
// absolute when that object is loaded: a host that loads "./libdlls.so" and later changes into a
// document's folder must not have the codecs module looked up there (its constructor would run).
std::filesystem::path ownFolder() {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<const void *>(&imageCodecs), &info) || !info.dli_fname) return {};
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec) return self.parent_path();
    const std::filesystem::path absolute = std::filesystem::absolute(info.dli_fname, ec);
    return ec ? std::filesystem::path() : absolute.parent_path();
}
// (A dynamic initializer: it runs while the plugin is being loaded, before any host call.)
const std::filesystem::path kOwnFolder = ownFolder();

const ImageCodecs *load() {
    if (kOwnFolder.empty() || !kOwnFolder.is_absolute())
        throw Error(ErrorCode::Unsupported,
                    "cannot load the image codecs: the plugin's own "
                    "folder was not known when it was loaded");
    const std::filesystem::path path = kOwnFolder / kImageCodecsModule;
    // RTLD_LOCAL: OpenImageIO's symbols stay out of the host's namespace. Never closed:
    // its libraries keep static state until exit.
    void *module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
        const char *why = dlerror();
        throw Error(ErrorCode::Unsupported, "cannot load the image codecs " + path.string() + ": " +
                                                (why ? why : "unknown error"));
    }
    const auto entry = reinterpret_cast<ImageCodecsEntry>(dlsym(module, kImageCodecsEntry));
    const ImageCodecs *codecs = entry ? entry(kImageCodecsVersion) : nullptr;
    if (!codecs)
        throw Error(ErrorCode::Unsupported,
                    "the image codecs " + path.string() + " are from another build of DLLS");
    return codecs;
}

}  // namespace

const ImageCodecs &imageCodecs() {
    if (const ImageCodecs *codecs = loaded.load(std::memory_order_acquire)) return *codecs;
    static std::mutex mutex;
    std::lock_guard lock(mutex);
    if (!loaded.load(std::memory_order_relaxed)) loaded.store(load(), std::memory_order_release);
    return *loaded.load(std::memory_order_relaxed);
}

}  // namespace dlls
