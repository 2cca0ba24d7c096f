#include "edit/light_document.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

#include "core/error.h"

namespace dlls {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char *kFormat = "dlls.light";
constexpr const char *kSetFormat = "dlls.lights";
constexpr int kVersion = 1;

[[noreturn]] void badField(const std::string &key, const std::string &what) {
    throw Error(ErrorCode::Parse, "light JSON: \"" + key + "\" " + what);
}

double number(const Json &v, const std::string &key) {
    if (!v.is_number()) badField(key, "must be a number");
    return v.get<double>();
}

template <size_t N>
std::array<double, N> numbers(const Json &v, const std::string &key) {
    if (!v.is_array() || v.size() != N)
        badField(key, "must be an array of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) out[i] = number(v[i], key);
    return out;
}

void checkGelPath(const std::string &gel) {
    if (gel.size() > kMaxGelPathBytes)
        throw Error(ErrorCode::Limit,
                    "light gel path is longer than " + std::to_string(kMaxGelPathBytes) + " bytes");
    if (gel.find('\0') != std::string::npos) throwInvalid("light gel path contains a NUL byte");
}

// Parses hostile JSON: bounded size and nesting, repeated keys (in any object) an error.
Json parseStrict(std::string_view text, int maxDepth) {
    if (text.size() > kMaxLightJsonBytes)
        throw Error(ErrorCode::Limit,
                    "light JSON is larger than " + std::to_string(kMaxLightJsonBytes) + " bytes");
    // (The DOM would keep one of two repeated keys silently.)
    std::vector<std::set<std::string>> open;
    bool duplicate = false;
    std::string duplicateKey, lastKey;
    const Json::parser_callback_t callback = [&](int depth, Json::parse_event_t event,
                                                 Json &parsed) {
        if (depth > maxDepth) throw Error(ErrorCode::Parse, "light JSON is nested too deeply");
        if (event == Json::parse_event_t::object_start) open.emplace_back();
        if (event == Json::parse_event_t::object_end && !open.empty()) open.pop_back();
        if (event == Json::parse_event_t::key && !open.empty()) {
            lastKey = parsed.get<std::string>();
            if (!open.back().insert(lastKey).second && !duplicate) {
                duplicate = true;
                duplicateKey = lastKey;
            }
        }
        return true;
    };
    Json j;
    try {
        j = Json::parse(text.begin(), text.end(), callback);
    } catch (const Json::exception &e) {
        // Name the field being read, in our words (not the library's exception tag).
        std::string why = e.what();
        if (const size_t tag = why.find("] ");
            why.rfind("[json.exception", 0) == 0 && tag != std::string::npos)
            why = why.substr(tag + 2);
        const std::string where = lastKey.empty() ? "" : " in \"" + lastKey + "\"";
        throw Error(ErrorCode::Parse, "malformed light JSON" + where + ": " + why);
    }
    if (duplicate) badField(duplicateKey, "appears twice");
    if (!j.is_object()) throw Error(ErrorCode::Parse, "light JSON must be an object");
    return j;
}

// The format's version: 1, else Unsupported.
void checkVersion(const Json &j) {
    if (!j.contains("version") || !j["version"].is_number_integer())
        throw Error(ErrorCode::Parse, "light JSON: \"version\" must be an integer");
    if (j["version"].get<int64_t>() != kVersion)
        throw Error(ErrorCode::Unsupported, "light JSON version " + j["version"].dump() +
                                                " is not supported (this "
                                                "plugin reads version 1)");
}

// The fields of one light (shared by both forms); ambient is one of them only in the
// one-light form.
void writeLightFields(Json &j, const StoredLight &light, bool ambient) {
    const LightParams &p = light.params;
    if (!light.gel.empty()) j["gel"] = light.gel;
    j["texture_rect"] = {p.textureRect.x, p.textureRect.y, p.textureRect.width,
                         p.textureRect.height};
    j["shadow_dir"] = {p.shadowDir.x, p.shadowDir.y};
    j["alpha_s"] = p.alphaS;
    j["blur"] = {p.blurA, p.blurB, p.blurAngleDeg};
    j["alpha_e"] = p.alphaE;
    j["gel_height"] = p.gelHeight;
    j["intensity"] = p.intensity;
    if (ambient) j["ambient"] = p.ambient;
    j["normalize"] = p.normalization == Normalization::Paper ? "paper" : "exact";
    if (!ambient) j["gel_rotation"] = p.gelRotationDeg;  // (the set form only)
}

// Reads one light field; false when `key` is not one.
bool readLightField(const std::string &key, const Json &v, StoredLight &light, bool ambient) {
    LightParams &p = light.params;
    if (key == "gel") {
        if (!v.is_string()) badField(key, "must be a string");
        light.gel = v.get<std::string>();
        checkGelPath(light.gel);
    } else if (key == "texture_rect") {
        const auto r = numbers<4>(v, key);
        p.textureRect = {r[0], r[1], r[2], r[3]};
    } else if (key == "shadow_dir") {
        const auto d = numbers<2>(v, key);
        p.shadowDir = {d[0], d[1]};
    } else if (key == "blur") {
        const auto b = numbers<3>(v, key);
        p.blurA = b[0];
        p.blurB = b[1];
        p.blurAngleDeg = b[2];
    } else if (key == "alpha_s") {
        p.alphaS = number(v, key);
    } else if (key == "alpha_e") {
        p.alphaE = number(v, key);
    } else if (key == "gel_height") {
        p.gelHeight = number(v, key);
    } else if (key == "intensity") {
        p.intensity = number(v, key);
    } else if (key == "ambient" && ambient) {
        p.ambient = number(v, key);
    } else if (key == "gel_rotation" && !ambient) {
        p.gelRotationDeg = number(v, key);
    } else if (key == "normalize") {
        if (v == "exact")
            p.normalization = Normalization::Exact;
        else if (v == "paper")
            p.normalization = Normalization::Paper;
        else
            badField(key, "must be \"exact\" or \"paper\"");
    } else {
        return false;
    }
    return true;
}

void validateStored(const LightParams &p, const std::string &where) {
    try {
        validateLightParams(p);
    } catch (const Error &e) {
        throw Error(ErrorCode::InvalidArgument, "light JSON: " + where + e.what());
    }
}

std::string dump(const Json &j) {
    // Invalid UTF-8 in a gel path or name is an error, not replaced.
    try {
        return j.dump();
    } catch (const Json::exception &e) {
        throwInvalid(std::string("light gel path or name is not valid UTF-8: ") + e.what());
    }
}

StoredLight singleFromJson(const Json &j) {
    checkVersion(j);
    StoredLight light;
    for (const auto &[key, v] : j.items()) {
        if (key == "format" || key == "version") continue;
        if (!readLightField(key, v, light, true)) badField(key, "is not a light field");
    }
    validateStored(light.params, "");
    return light;
}

std::string formatOf(const Json &j) {
    if (j.contains("format") && j["format"].is_string()) return j["format"].get<std::string>();
    return {};
}

}  // namespace

bool StoredLight::operator==(const StoredLight &o) const {
    return gel == o.gel && params == o.params;
}

bool StoredSetLight::operator==(const StoredSetLight &o) const {
    return light == o.light && name == o.name && color == o.color;
}

std::string lightToJson(const StoredLight &light) {
    validateLightParams(light.params);
    if (light.params.gelRotationDeg != 0)
        throw Error(ErrorCode::Unsupported,
                    "a rotated gel is stored in the light-set form (dlls.document/2) only");
    checkGelPath(light.gel);
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    writeLightFields(j, light, true);
    return dump(j);
}

StoredLight lightFromJson(std::string_view text) {
    const Json j = parseStrict(text, 3);
    if (formatOf(j) != kFormat)
        throw Error(ErrorCode::Parse, "light JSON: \"format\" must be \"dlls.light\"");
    return singleFromJson(j);
}

void validateLightSet(const StoredLightSet &set) {
    for (size_t c = 0; c < 3; ++c)
        if (!(std::isfinite(set.ambient[c]) && set.ambient[c] >= 0 && set.ambient[c] <= 1))
            throwInvalid("ambient[" + std::to_string(c) + "] must be in [0, 1], got " +
                         formatNumber(set.ambient[c]));
    if (set.lights.size() > kMaxStoredLights)
        throw Error(ErrorCode::Limit, "a light set holds at most " +
                                          std::to_string(kMaxStoredLights) + " lights, got " +
                                          std::to_string(set.lights.size()));
    for (size_t k = 0; k < set.lights.size(); ++k) {
        const StoredSetLight &l = set.lights[k];
        const std::string where = "lights[" + std::to_string(k) + "]: ";
        try {
            validateLightParams(l.light.params);
            checkGelPath(l.light.gel);
        } catch (const Error &e) {
            throw Error(e.code(), where + e.what());
        }
        if (l.name.size() > kMaxLightNameBytes)
            throwInvalid(where + "name is longer than " + std::to_string(kMaxLightNameBytes) +
                         " bytes");
        if (l.name.find('\0') != std::string::npos) throwInvalid(where + "name contains a NUL");
        for (size_t c = 0; c < 3; ++c)
            if (!(std::isfinite(l.color[c]) && l.color[c] >= 0 && l.color[c] <= kMaxLightColor))
                throwInvalid(where + "color[" + std::to_string(c) + "] must be in [0, " +
                             formatNumber(kMaxLightColor) + "], got " + formatNumber(l.color[c]));
        for (size_t other = 0; other < k; ++other)
            if (!l.name.empty() && set.lights[other].name == l.name)
                throwInvalid(where + "the name \"" + l.name + "\" is also lights[" +
                             std::to_string(other) + "]'s (names are unique in a set)");
    }
}

std::string lightSetToJson(const StoredLightSet &set) {
    validateLightSet(set);
    Json j;
    j["format"] = kSetFormat;
    j["version"] = kVersion;
    j["ambient"] = {set.ambient[0], set.ambient[1], set.ambient[2]};
    Json lights = Json::array();
    for (const StoredSetLight &l : set.lights) {
        Json one;
        if (!l.name.empty()) one["name"] = l.name;
        one["color"] = {l.color[0], l.color[1], l.color[2]};
        writeLightFields(one, l.light, false);
        lights.push_back(std::move(one));
    }
    j["lights"] = std::move(lights);
    return dump(j);
}

StoredLightSet lightSetFromJson(std::string_view text) {
    const Json j = parseStrict(text, 4);
    const std::string format = formatOf(j);
    StoredLightSet set;
    if (format == kFormat) {
        StoredSetLight one;
        one.light = singleFromJson(j);
        const double a = one.light.params.ambient;
        set.ambient = {a, a, a};
        set.lights.push_back(std::move(one));
        return set;
    }
    if (format != kSetFormat)
        throw Error(ErrorCode::Parse,
                    "light JSON: \"format\" must be \"dlls.light\" or \"dlls.lights\"");
    checkVersion(j);
    for (const auto &[key, v] : j.items()) {
        if (key == "format" || key == "version") continue;
        if (key == "ambient") {
            set.ambient = numbers<3>(v, key);
        } else if (key == "lights") {
            if (!v.is_array()) badField(key, "must be an array of lights");
            if (v.size() > kMaxStoredLights)
                throw Error(ErrorCode::Limit, "light JSON: a set holds at most " +
                                                  std::to_string(kMaxStoredLights) + " lights");
            for (const Json &item : v) {
                if (!item.is_object()) badField(key, "must be an array of light objects");
                StoredSetLight one;
                for (const auto &[field, value] : item.items()) {
                    if (field == "name") {
                        if (!value.is_string()) badField(field, "must be a string");
                        one.name = value.get<std::string>();
                    } else if (field == "color") {
                        one.color = numbers<3>(value, field);
                    } else if (!readLightField(field, value, one.light, false)) {
                        badField(field, "is not a light field");
                    }
                }
                set.lights.push_back(std::move(one));
            }
        } else {
            badField(key, "is not a light-set field");
        }
    }
    try {
        validateLightSet(set);
    } catch (const Error &e) {
        throw Error(e.code() == ErrorCode::Limit ? ErrorCode::Limit : ErrorCode::InvalidArgument,
                    std::string("light JSON: ") + e.what());
    }
    return set;
}

StoredLight singleLightOf(const StoredLightSet &set) {
    if (set.lights.size() != 1)
        throw Error(ErrorCode::Unsupported,
                    "the document stores " + std::to_string(set.lights.size()) +
                        " lights; dlls.document/1 reads one (use dlls.document/2)");
    const StoredSetLight &l = set.lights[0];
    if (l.color != RgbFactor{1, 1, 1} || set.ambient[1] != set.ambient[0] ||
        set.ambient[2] != set.ambient[0] || l.light.params.gelRotationDeg != 0)
        throw Error(ErrorCode::Unsupported,
                    "the stored light has a colour, a coloured ambient or a rotated gel; "
                    "dlls.document/1 cannot say it (use dlls.document/2)");
    StoredLight light = l.light;
    light.params.ambient = set.ambient[0];
    return light;
}

}  // namespace dlls
