// handles.h: validation of opaque handles and the per-instance error store.
//
// Every live handle is registered with its kind, so a NULL, destroyed or foreign pointer is
// detected before it is dereferenced (a magic number inside freed memory would not be).
#pragma once

#include <dlls/dlls.h>

#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>

namespace dlls::abi {

enum class HandleKind { Instance, Scene, Gel, Accumulator, ImageStream };

void registerHandle(const void *handle, HandleKind kind);
void unregisterHandle(const void *handle);
bool isLiveHandle(const void *handle, HandleKind kind);

}  // namespace dlls::abi

// The object behind dlls_instance.
struct dlls_instance_t {
    const dlls_host *host = nullptr;

    // The message of the last failed call, per calling thread.
    void setError(std::string message);
    std::string error() const;

  private:
    mutable std::mutex mutex_;
    std::unordered_map<std::thread::id, std::string> errors_;
};

namespace dlls::abi {

// The object behind a handle of `kind`, or nullptr when it is not live.
template <class T>
T *liveObject(T *handle, HandleKind kind) {
    return isLiveHandle(handle, kind) ? handle : nullptr;
}

// Destroys the object behind a live handle of `kind`; NULL and dead handles are ignored.
template <class T>
void destroyHandle(T *handle, HandleKind kind) {
    if (T *object = liveObject(handle, kind)) {
        unregisterHandle(object);
        delete object;
    }
}

// The instance if the handle is live, else nullptr.
dlls_instance_t *liveInstance(dlls_instance handle);

// Errors that have no live instance to go to stay with the calling thread.
void setOrphanError(std::string message);
std::string orphanError();

}  // namespace dlls::abi
