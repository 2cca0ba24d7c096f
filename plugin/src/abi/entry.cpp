// entry.cpp: the one exported symbol, reference-counted init/deinit, interface lookup.
#include <dlls/dlls.h>

#include <atomic>
#include <cstring>
#include <mutex>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "core/printable.h"

namespace dlls::abi {
namespace {

std::mutex gInitMutex;
std::atomic<int> gInitCount{0};

dlls_result DLLS_ABI pluginInit() {
    std::lock_guard lock(gInitMutex);
    gInitCount.fetch_add(1);
    return DLLS_OK;
}

void DLLS_ABI pluginDeinit() {
    std::lock_guard lock(gInitMutex);
    if (gInitCount.load() > 0) gInitCount.fetch_sub(1);
}

const void *DLLS_ABI pluginGetInterface(const char *id) {
    if (!id || gInitCount.load() == 0) return nullptr;
    if (std::strcmp(id, DLLS_CORE_ID) == 0) return &coreInterfaceV1();
    if (std::strcmp(id, DLLS_LIGHT_ID) == 0) return &lightInterfaceV1();
    if (std::strcmp(id, DLLS_LIGHT_FIELDS_ID) == 0) return &lightFieldsInterfaceV1();
    if (std::strcmp(id, DLLS_SCENE_ID) == 0) return &sceneInterfaceV1();
    if (std::strcmp(id, DLLS_GEL_ID) == 0) return &gelInterfaceV1();
    if (std::strcmp(id, DLLS_GEL_V2_ID) == 0) return &gelInterfaceV2();
    if (std::strcmp(id, DLLS_GEL_V3_ID) == 0) return &gelInterfaceV3();
    if (std::strcmp(id, DLLS_RENDER_ID) == 0) return &renderInterfaceV1();
    if (std::strcmp(id, DLLS_PROGRESSIVE_ID) == 0) return &progressiveInterfaceV1();
    if (std::strcmp(id, DLLS_RENDER_V2_ID) == 0) return &renderInterfaceV2();
    if (std::strcmp(id, DLLS_PROGRESSIVE_V2_ID) == 0) return &progressiveInterfaceV2();
    if (std::strcmp(id, DLLS_IMAGE_IO_ID) == 0) return &imageIoInterfaceV1();
    if (std::strcmp(id, DLLS_IMAGE_IO_V2_ID) == 0) return &imageIoInterfaceV2();
    if (std::strcmp(id, DLLS_IMAGE_STREAM_ID) == 0) return &imageStreamInterfaceV1();
    if (std::strcmp(id, DLLS_EDIT_ID) == 0) return &editInterfaceV1();
    if (std::strcmp(id, DLLS_EDIT_V2_ID) == 0) return &editInterfaceV2();
    if (std::strcmp(id, DLLS_DOCUMENT_ID) == 0) return &documentInterfaceV1();
    if (std::strcmp(id, DLLS_DOCUMENT_V2_ID) == 0) return &documentInterfaceV2();
    if (std::strcmp(id, DLLS_DOCUMENT_V3_ID) == 0) return &documentInterfaceV3();
    return nullptr;
}

}  // namespace

bool moduleInitialized() {
    return gInitCount.load() > 0;
}

dlls_result fail(dlls_instance inst, dlls_result code, std::string message) {
    // Messages quote names, ids and paths from documents: valid UTF-8, no control characters.
    message = printableUtf8(message);
    if (dlls_instance_t *instance = liveInstance(inst))
        instance->setError(std::move(message));
    else
        setOrphanError(std::move(message));
    return code;
}

}  // namespace dlls::abi

extern "C" {
const dlls_plugin_entry dlls_entry = {
    // exported by its declaration in dlls_entry.h
    {DLLS_ABI_VERSION_MAJOR, DLLS_ABI_VERSION_MINOR, DLLS_ABI_VERSION_PATCH},
    "org.dlls.reference",
    DLLS_PLUGIN_VERSION,
    dlls::abi::pluginInit,
    dlls::abi::pluginDeinit,
    dlls::abi::pluginGetInterface,
};
}
