// core_api.cpp: "dlls.core/1": instances and error messages.
#include <algorithm>
#include <cstring>
#include <memory>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "core/printable.h"

namespace dlls::abi {
namespace {

dlls_result DLLS_ABI instanceCreate(const dlls_host *host, dlls_instance *out) {
    if (!moduleInitialized())
        return fail(nullptr, DLLS_ERR_NOT_INITIALIZED, kNotInitializedMessage);
    if (!out) return fail(nullptr, DLLS_ERR_NULL_POINTER, "instance_create: out is NULL");
    if (host && host->struct_size < sizeof(dlls_host))
        return fail(nullptr, DLLS_ERR_STRUCT_SIZE,
                    "instance_create: host->struct_size is " + std::to_string(host->struct_size) +
                        ", expected at least " + std::to_string(sizeof(dlls_host)));
    if (host && host->reserved != 0)
        return fail(
            nullptr, DLLS_ERR_INVALID_ARGUMENT,
            "instance_create: host->reserved must be 0, got " + std::to_string(host->reserved));
    try {
        auto instance = std::make_unique<dlls_instance_t>();
        instance->host = host;
        registerHandle(instance.get(), HandleKind::Instance);
        *out = instance.release();
        return DLLS_OK;
    } catch (...) {
        return fail(nullptr, DLLS_ERR_OUT_OF_MEMORY, "instance_create: out of memory");
    }
}

void DLLS_ABI instanceDestroy(dlls_instance inst) {
    destroyHandle(inst, HandleKind::Instance);
}

uint64_t DLLS_ABI lastError(dlls_instance inst, char *buffer, uint64_t capacity) {
    try {
        const dlls_instance_t *instance = liveInstance(inst);
        const std::string message = instance ? instance->error() : orphanError();
        if (buffer && capacity > 0) {
            const size_t n =
                utf8Prefix(message, size_t(std::min<uint64_t>(message.size(), capacity - 1)));
            std::memcpy(buffer, message.data(), n);
            buffer[n] = '\0';
        }
        return message.size();
    } catch (...) {
        if (buffer && capacity > 0) buffer[0] = '\0';
        return 0;
    }
}

const char *DLLS_ABI resultName(dlls_result result) {
    switch (result) {
        case DLLS_OK:
            return "DLLS_OK";
        case DLLS_ERR_INVALID_ARGUMENT:
            return "DLLS_ERR_INVALID_ARGUMENT";
        case DLLS_ERR_NULL_POINTER:
            return "DLLS_ERR_NULL_POINTER";
        case DLLS_ERR_INVALID_HANDLE:
            return "DLLS_ERR_INVALID_HANDLE";
        case DLLS_ERR_STRUCT_SIZE:
            return "DLLS_ERR_STRUCT_SIZE";
        case DLLS_ERR_VERSION_MISMATCH:
            return "DLLS_ERR_VERSION_MISMATCH";
        case DLLS_ERR_NOT_INITIALIZED:
            return "DLLS_ERR_NOT_INITIALIZED";
        case DLLS_ERR_INVALID_STATE:
            return "DLLS_ERR_INVALID_STATE";
        case DLLS_ERR_OUT_OF_MEMORY:
            return "DLLS_ERR_OUT_OF_MEMORY";
        case DLLS_ERR_IO:
            return "DLLS_ERR_IO";
        case DLLS_ERR_PARSE:
            return "DLLS_ERR_PARSE";
        case DLLS_ERR_LIMIT:
            return "DLLS_ERR_LIMIT";
        case DLLS_ERR_CANCELLED:
            return "DLLS_ERR_CANCELLED";
        case DLLS_ERR_UNSUPPORTED:
            return "DLLS_ERR_UNSUPPORTED";
        case DLLS_ERR_INTERNAL:
            return "DLLS_ERR_INTERNAL";
        default:
            return "DLLS_ERR_UNKNOWN";
    }
}

}  // namespace

const dlls_core_v1 &coreInterfaceV1() {
    static const dlls_core_v1 table = {instanceCreate, instanceDestroy, lastError, resultName};
    return table;
}

}  // namespace dlls::abi
