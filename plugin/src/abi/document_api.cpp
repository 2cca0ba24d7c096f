// document_api.cpp: "dlls.document/1": light JSON and the light stored in an SVG.
#include <cstring>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_convert.h"
#include "edit/svg_light_metadata.h"

namespace dlls::abi {
namespace {

StoredLight storedFromC(const dlls_stored_light *c) {
    const dlls_stored_light s = readVersionedInput(c, "light");
    requireReserved(s.reserved, "light->reserved");
    StoredLight light;
    light.params = lightParamsFromC(readVersionedInput(&s.params, "light->params"));
    const void *nul = std::memchr(s.gel, '\0', sizeof s.gel);
    if (!nul) throwInvalid("light->gel is not NUL-terminated");
    light.gel = s.gel;
    return light;
}

dlls_stored_light storedToC(const StoredLight &light) {
    dlls_stored_light c{};
    c.struct_size = sizeof c;
    c.params = lightParamsToC(light.params);
    std::memcpy(c.gel, light.gel.data(), std::min(light.gel.size(), sizeof c.gel - 1));
    return c;
}

// Copies bytes into a host buffer with the two-call pattern; `terminate` adds a NUL.
void deliver(const std::string &bytes, void *buffer, size_t capacity, size_t *length,
             bool terminate) {
    requirePointer(length, "length");
    *length = bytes.size();
    const size_t need = bytes.size() + (terminate ? 1 : 0);
    if (capacity < need || !buffer)
        throw Error(ErrorCode::Limit, "the buffer holds " + std::to_string(capacity) + " bytes; " +
                                          std::to_string(need) + " are needed");
    std::memcpy(buffer, bytes.data(), bytes.size());
    if (terminate) static_cast<char *>(buffer)[bytes.size()] = '\0';
}

std::span<const uint8_t> bytesFromC(const uint8_t *svg, size_t length) {
    requirePointer(svg, "svg");
    return {svg, length};
}

dlls_result DLLS_ABI toJson(dlls_instance inst, const dlls_stored_light *light, char *buffer,
                            size_t capacity, size_t *length) {
    return guarded(inst, [&](dlls_instance_t &) {
        deliver(lightToJson(storedFromC(light)), buffer, capacity, length, true);
    });
}

dlls_result DLLS_ABI fromJson(dlls_instance inst, const char *json, size_t length,
                              dlls_stored_light *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(json, "json");
        checkVersionedOutput(out, "out");
        writeVersionedOutput(out, storedToC(lightFromJson({json, length})));
    });
}

dlls_result DLLS_ABI svgRead(dlls_instance inst, const uint8_t *svg, size_t length,
                             dlls_stored_light *out, dlls_bool *found) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        requirePointer(found, "found");
        const std::optional<StoredLight> light = readSvgLight(bytesFromC(svg, length));
        *found = light ? 1 : 0;
        if (light) writeVersionedOutput(out, storedToC(*light));
    });
}

dlls_result DLLS_ABI svgWrite(dlls_instance inst, const uint8_t *svg, size_t length,
                              const dlls_stored_light *light, uint8_t *buffer, size_t capacity,
                              size_t *written) {
    return guarded(inst, [&](dlls_instance_t &) {
        std::optional<StoredLight> stored;
        if (light) stored = storedFromC(light);
        deliver(writeSvgLight(bytesFromC(svg, length), stored ? &*stored : nullptr), buffer,
                capacity, written, false);
    });
}

}  // namespace

const dlls_document_v1 &documentInterfaceV1() {
    static const dlls_document_v1 table = {toJson, fromJson, svgRead, svgWrite};
    return table;
}

}  // namespace dlls::abi
