#include "abi/light_set_convert.h"

#include <cmath>
#include <cstddef>
#include <cstring>

#include "abi/guard.h"
#include "abi/light_convert.h"
#include "abi/objects.h"
#include "light/light_set_rules.h"

namespace dlls::abi {

static_assert(DLLS_MAX_LIGHTS == kMaxLights && DLLS_MAX_LIGHT_NAME_BYTES == kMaxLightNameBytes &&
              DLLS_MAX_LIGHT_COLOR == kMaxLightColor);

namespace {

std::shared_ptr<const Gel> gelOf(dlls_gel handle) {
    const dlls_gel_t *gel = optionalGel(handle);
    return gel ? gel->gel : nullptr;
}

std::string nameOf(const char *name) {
    if (!name) return {};
    // (Bounded: the host's string is read no further than a name can be.)
    const size_t length = strnlen(name, kMaxLightNameBytes + 1);
    if (length > kMaxLightNameBytes)
        throwInvalid("name is longer than " + std::to_string(kMaxLightNameBytes) + " bytes");
    return {name, length};
}

SetLight setLightFromC(const dlls_set_light &c, const Scene &scene) {
    requireReserved(c.reserved, "reserved");
    SetLight light;
    light.light = deriveForScene(lightParamsFromCLight(c, "params"), scene);
    light.gel = gelOf(c.gel);
    for (int k = 0; k < 3; ++k) light.color[size_t(k)] = c.color[k];
    requireLightColor(light.color, light.light.params.intensity);
    light.name = nameOf(c.name);
    return light;
}

// The scene objects an id list names (every id must name a raised object).
std::vector<bool> objectsNamed(const char *const *ids, uint32_t count, const Scene &scene,
                               const char *field) {
    std::vector<bool> named(scene.objects().size(), false);
    if (count == 0) return named;
    if (count > DLLS_MAX_MASK_IDS)
        throw Error(ErrorCode::Limit, std::string(field) + " holds more than " +
                                          std::to_string(DLLS_MAX_MASK_IDS) + " ids");
    requirePointer(ids, field);
    for (uint32_t k = 0; k < count; ++k) {
        const std::string where = std::string(field) + "[" + std::to_string(k) + "]";
        requirePointer(ids[k], where.c_str());
        const std::string id(ids[k], strnlen(ids[k], 4096));
        bool found = false;
        for (size_t o = 0; o < scene.objects().size(); ++o)
            if (scene.objects()[o].id == id) named[o] = found = true;
        if (!found) throwInvalid(where + ": no raised object has the id \"" + id + "\"");
    }
    return named;
}

}  // namespace

RenderLights renderLightsFromV1(const dlls_light_params *params, dlls_gel gel, const Scene &scene) {
    RenderLights out;
    SetLight light;
    light.light = deriveForScene(lightParamsFromC(readVersionedInput(params, "light")), scene);
    light.gel = gelOf(gel);
    const double a = light.light.params.ambient;
    out.ambient = {a, a, a};
    out.lights.push_back(std::move(light));
    return out;
}

RenderLights renderLightsFromSet(const dlls_light_set *set, const Scene &scene) {
    const dlls_light_set s = readVersionedInput(set, "lights");
    RenderLights out;
    for (int k = 0; k < 3; ++k) out.ambient[size_t(k)] = s.ambient[k];
    requireAmbient(out.ambient);
    requireLightCount(s.count);
    if (s.count == 0) return out;
    requirePointer(s.lights, "lights->lights");
    // Entries are lights[0].struct_size apart (a newer host's larger entries).
    const uint32_t stride =
        requireStructSize(s.lights, "lights->lights[0]", sizeof(dlls_set_light));
    const auto *bytes = reinterpret_cast<const unsigned char *>(s.lights);
    for (uint32_t k = 0; k < s.count; ++k) {
        const std::string where = "lights[" + std::to_string(k) + "]";
        const auto *entry = reinterpret_cast<const dlls_set_light *>(bytes + size_t(k) * stride);
        try {
            uint32_t size = 0;
            std::memcpy(&size, entry, sizeof size);
            if (size != stride)
                throw Error(ErrorCode::StructSize, "struct_size is " + std::to_string(size) +
                                                       ", lights[0]'s is " +
                                                       std::to_string(stride));
            const dlls_set_light c = readVersionedInput(entry, "light");
            out.lights.push_back(setLightFromC(c, scene));
            out.noShadow.push_back(
                objectsNamed(c.no_shadow_ids, c.no_shadow_count, scene, "no_shadow_ids"));
            out.noLight.push_back(
                objectsNamed(c.no_light_ids, c.no_light_count, scene, "no_light_ids"));
            requireUniqueName(k,
                              [&](size_t j) -> const std::string & { return out.lights[j].name; });
        } catch (const Error &e) {
            throw Error(e.code(), where + ": " + e.what());
        }
    }
    return out;
}

}  // namespace dlls::abi
