// document_api.cpp: "dlls.document/1" and "/2": light JSON and the lights stored in an SVG.
#include <cstring>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_convert.h"
#include "abi/profile_convert.h"
#include "document/svg_light_metadata.h"
#include "document/svg_profiles.h"

namespace dlls::abi {
namespace {

StoredLight storedFromC(const dlls_stored_light *c) {
    const dlls_stored_light s = readVersionedInput(c, "light");
    requireReserved(s.reserved, "light->reserved");
    StoredLight light;
    light.params = lightParamsFromC(readEmbeddedInput(&s.params, "light->params"));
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

StoredLightSet setFromC(const dlls_stored_light_set *input) {
    requirePointer(input, "set");
    const dlls_stored_light_set s = readVersionedInput(input, "set");
    requireLightCount(s.count);
    StoredLightSet set;
    for (int k = 0; k < 3; ++k) set.ambient[size_t(k)] = s.ambient[k];
    for (uint32_t k = 0; k < s.count; ++k) {
        const dlls_stored_set_light &l = s.lights[k];
        const std::string where = "set->lights[" + std::to_string(k) + "]";
        if (l.struct_size != sizeof l)
            throw Error(ErrorCode::StructSize, where + ".struct_size is " +
                                                   std::to_string(l.struct_size) + ", expected " +
                                                   std::to_string(sizeof l));
        requireReserved(l.reserved, (where + ".reserved").c_str());
        StoredSetLight one;
        one.light.params = lightParamsFromCLight(l, "params");
        for (int c = 0; c < 3; ++c) one.color[size_t(c)] = l.color[c];
        if (!std::memchr(l.name, '\0', sizeof l.name))
            throwInvalid(where + ".name is not NUL-terminated");
        if (!std::memchr(l.gel, '\0', sizeof l.gel))
            throwInvalid(where + ".gel is not NUL-terminated");
        one.name = l.name;
        one.light.gel = l.gel;
        set.lights.push_back(std::move(one));
    }
    validateLightSet(set);
    return set;
}

dlls_stored_light_set setToC(const StoredLightSet &set) {
    dlls_stored_light_set c{};
    c.struct_size = sizeof c;
    c.count = uint32_t(set.lights.size());
    for (int k = 0; k < 3; ++k) c.ambient[k] = set.ambient[size_t(k)];
    for (size_t k = 0; k < set.lights.size(); ++k) {
        const StoredSetLight &l = set.lights[k];
        dlls_stored_set_light &o = c.lights[k];
        o.struct_size = sizeof o;
        lightParamsToCLight(l.light.params, o);
        for (int q = 0; q < 3; ++q) o.color[q] = l.color[size_t(q)];
        std::memcpy(o.name, l.name.data(), std::min(l.name.size(), sizeof o.name - 1));
        std::memcpy(o.gel, l.light.gel.data(), std::min(l.light.gel.size(), sizeof o.gel - 1));
    }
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

dlls_result DLLS_ABI setToJson(dlls_instance inst, const dlls_stored_light_set *set, char *buffer,
                               size_t capacity, size_t *length) {
    return guarded(inst, [&](dlls_instance_t &) {
        deliver(lightSetToJson(setFromC(set)), buffer, capacity, length, true);
    });
}

dlls_result DLLS_ABI setFromJson(dlls_instance inst, const char *json, size_t length,
                                 dlls_stored_light_set *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(json, "json");
        checkVersionedOutput(out, "out");
        writeVersionedOutput(out, setToC(lightSetFromJson({json, length})));
    });
}

dlls_result DLLS_ABI svgReadSet(dlls_instance inst, const uint8_t *svg, size_t length,
                                dlls_stored_light_set *out, dlls_bool *found) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        requirePointer(found, "found");
        const std::optional<StoredLightSet> set = readSvgLightSet(bytesFromC(svg, length));
        *found = set ? 1 : 0;
        if (set) writeVersionedOutput(out, setToC(*set));
    });
}

dlls_result DLLS_ABI svgWriteSet(dlls_instance inst, const uint8_t *svg, size_t length,
                                 const dlls_stored_light_set *set, uint8_t *buffer, size_t capacity,
                                 size_t *written) {
    return guarded(inst, [&](dlls_instance_t &) {
        std::optional<StoredLightSet> stored;
        if (set) stored = setFromC(set);
        deliver(writeSvgLightSet(bytesFromC(svg, length), stored ? &*stored : nullptr), buffer,
                capacity, written, false);
    });
}

dlls_result DLLS_ABI svgWriteProfiles(dlls_instance inst, const uint8_t *svg, size_t length,
                                      const dlls_profile_override *profiles, uint32_t count,
                                      uint8_t *buffer, size_t capacity, size_t *written) {
    return guarded(inst, [&](dlls_instance_t &) {
        deliver(
            writeSvgProfiles(bytesFromC(svg, length), profilesFromC(profiles, count, "profiles")),
            buffer, capacity, written, false);
    });
}

}  // namespace

const dlls_document_v3 &documentInterfaceV3() {
    static const dlls_document_v3 table = {setToJson, setFromJson, svgReadSet, svgWriteSet,
                                           svgWriteProfiles};
    return table;
}

const dlls_document_v2 &documentInterfaceV2() {
    static const dlls_document_v2 table = {setToJson, setFromJson, svgReadSet, svgWriteSet};
    return table;
}

const dlls_document_v1 &documentInterfaceV1() {
    static const dlls_document_v1 table = {toJson, fromJson, svgRead, svgWrite};
    return table;
}

}  // namespace dlls::abi
