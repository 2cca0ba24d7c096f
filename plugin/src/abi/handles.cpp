#include "abi/handles.h"

#include <unordered_map>

namespace dlls::abi {
namespace {

std::mutex &registryMutex() {
    static std::mutex mutex;
    return mutex;
}
std::unordered_map<const void *, HandleKind> &registry() {
    static std::unordered_map<const void *, HandleKind> handles;
    return handles;
}
thread_local std::string tOrphanError;

}  // namespace

void registerHandle(const void *handle, HandleKind kind) {
    std::lock_guard lock(registryMutex());
    registry()[handle] = kind;
}

void unregisterHandle(const void *handle) {
    std::lock_guard lock(registryMutex());
    registry().erase(handle);
}

bool isLiveHandle(const void *handle, HandleKind kind) {
    if (!handle) return false;
    std::lock_guard lock(registryMutex());
    const auto it = registry().find(handle);
    return it != registry().end() && it->second == kind;
}

dlls_instance_t *liveInstance(dlls_instance handle) {
    return isLiveHandle(handle, HandleKind::Instance) ? handle : nullptr;
}

void setOrphanError(std::string message) {
    tOrphanError = std::move(message);
}
std::string orphanError() {
    return tOrphanError;
}

}  // namespace dlls::abi

void dlls_instance_t::setError(std::string message) {
    std::lock_guard lock(mutex_);
    errors_[std::this_thread::get_id()] = std::move(message);
}

std::string dlls_instance_t::error() const {
    std::lock_guard lock(mutex_);
    const auto it = errors_.find(std::this_thread::get_id());
    return it == errors_.end() ? std::string() : it->second;
}
