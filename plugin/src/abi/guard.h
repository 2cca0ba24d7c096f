// guard.h: the exception firewall every ABI function goes through.
//
// guarded() checks that the module is initialized and the instance is live, runs the body,
// and maps every exception to a result code plus a per-thread message on the instance.
// Nothing unwinds across the C boundary.
#pragma once

#include <dlls/dlls.h>

#include <cstring>
#include <new>
#include <string>

#include "abi/handles.h"
#include "core/error.h"

namespace dlls::abi {

bool moduleInitialized();
inline constexpr const char *kNotInitializedMessage =
    "the plugin is not initialized: call dlls_entry.init() first";

// Reports a failure: on the instance when it is live, else on the calling thread.
dlls_result fail(dlls_instance inst, dlls_result code, std::string message);

template <class Body>
dlls_result guarded(dlls_instance inst, Body &&body) noexcept {
    if (!moduleInitialized())
        return fail(nullptr, DLLS_ERR_NOT_INITIALIZED, kNotInitializedMessage);
    dlls_instance_t *instance = liveInstance(inst);
    if (!instance)
        return fail(nullptr, DLLS_ERR_INVALID_HANDLE,
                    inst ? "the instance handle is not valid (destroyed or foreign)"
                         : "the instance handle is NULL");
    try {
        instance->setError({});
        body(*instance);
        return DLLS_OK;
    } catch (const Error &e) {
        return fail(inst, static_cast<dlls_result>(e.code()), e.what());
    } catch (const std::bad_alloc &) {
        return fail(inst, DLLS_ERR_OUT_OF_MEMORY, "out of memory");
    } catch (const std::exception &e) {
        return fail(inst, DLLS_ERR_INTERNAL, std::string("internal error: ") + e.what());
    } catch (...) {
        return fail(inst, DLLS_ERR_INTERNAL, "internal error: unknown exception");
    }
}

// Throws Error(NullPointer) naming the NULL pointer argument.
inline void requirePointer(const void *pointer, const char *name) {
    if (!pointer) throw Error(ErrorCode::NullPointer, std::string(name) + " is NULL");
}

// Throws Error(InvalidArgument) unless a reserved field is 0.
inline void requireReserved(uint32_t value, const char *name) {
    if (value != 0)
        throw Error(ErrorCode::InvalidArgument,
                    std::string(name) + " is reserved and must be 0, got " + std::to_string(value));
}

// Reads a struct_size-versioned input struct: the known prefix is copied, a larger struct is
// accepted when the unknown tail is zero. minSize is the size of the 1.0 layout.
// The struct_size of a versioned struct, checked against the 1.0 layout's size.
inline uint32_t requireStructSize(const void *s, const char *name, size_t minSize) {
    requirePointer(s, name);
    uint32_t size = 0;
    std::memcpy(&size, s, sizeof size);
    if (size < minSize)
        throw Error(ErrorCode::StructSize, std::string(name) + "->struct_size is " +
                                               std::to_string(size) + ", expected at least " +
                                               std::to_string(minSize));
    return size;
}

template <class T>
T readVersionedInput(const T *input, const char *name, size_t minSize = sizeof(T)) {
    const uint32_t size = requireStructSize(input, name, minSize);
    T value{};
    std::memcpy(&value, input, std::min<size_t>(size, sizeof(T)));
    const auto *bytes = reinterpret_cast<const unsigned char *>(input);
    for (size_t i = sizeof(T); i < size; ++i)
        if (bytes[i] != 0)
            throw Error(ErrorCode::Unsupported,
                        std::string(name) + " has fields this plugin does not know (struct_size " +
                            std::to_string(size) + " > " + std::to_string(sizeof(T)) + ")");
    return value;
}

// Reads a versioned struct embedded by value in another (dlls_set_light's params): its layout is
// frozen with the struct that holds it, so its struct_size is exactly sizeof(T). A larger one
// would name bytes that belong to the fields after it, or lie past the host's struct.
template <class T>
T readEmbeddedInput(const T *input, const char *name) {
    const uint32_t size = requireStructSize(input, name, sizeof(T));
    if (size != sizeof(T))
        throw Error(ErrorCode::StructSize,
                    std::string(name) + ".struct_size is " + std::to_string(size) + ", expected " +
                        std::to_string(sizeof(T)) + " (it is embedded by value)");
    T value;
    std::memcpy(&value, input, sizeof(T));
    return value;
}

// Checks an output struct's struct_size before anything is computed.
template <class T>
void checkVersionedOutput(const T *output, const char *name, size_t minSize = sizeof(T)) {
    requireStructSize(output, name, minSize);
}

// Writes the prefix of `value` that fits the caller's struct_size (struct_size is kept); a
// tail this plugin does not know is zeroed, which every later field reads as "not provided".
template <class T>
void writeVersionedOutput(T *output, const T &value) {
    uint32_t size = 0;
    std::memcpy(&size, output, sizeof size);
    auto *bytes = reinterpret_cast<unsigned char *>(output);
    std::memcpy(bytes, &value, std::min<size_t>(size, sizeof(T)));
    if (size > sizeof(T)) std::memset(bytes + sizeof(T), 0, size - sizeof(T));
    std::memcpy(bytes, &size, sizeof size);
}

}  // namespace dlls::abi
