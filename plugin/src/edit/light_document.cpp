#include "edit/light_document.h"

#include <nlohmann/json.hpp>

#include <set>

#include "core/error.h"

namespace dlls {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char *kFormat = "dlls.light";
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

}  // namespace

bool StoredLight::operator==(const StoredLight &o) const {
    const LightParams &a = params, &b = o.params;
    return gel == o.gel && a.textureRect.x == b.textureRect.x &&
           a.textureRect.y == b.textureRect.y && a.textureRect.width == b.textureRect.width &&
           a.textureRect.height == b.textureRect.height && a.shadowDir == b.shadowDir &&
           a.alphaS == b.alphaS && a.blurA == b.blurA && a.blurB == b.blurB &&
           a.blurAngleDeg == b.blurAngleDeg && a.alphaE == b.alphaE && a.gelHeight == b.gelHeight &&
           a.intensity == b.intensity && a.ambient == b.ambient &&
           a.normalization == b.normalization;
}

std::string lightToJson(const StoredLight &light) {
    validateLightParams(light.params);
    checkGelPath(light.gel);
    const LightParams &p = light.params;
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    if (!light.gel.empty()) j["gel"] = light.gel;
    j["texture_rect"] = {p.textureRect.x, p.textureRect.y, p.textureRect.width,
                         p.textureRect.height};
    j["shadow_dir"] = {p.shadowDir.x, p.shadowDir.y};
    j["alpha_s"] = p.alphaS;
    j["blur"] = {p.blurA, p.blurB, p.blurAngleDeg};
    j["alpha_e"] = p.alphaE;
    j["gel_height"] = p.gelHeight;
    j["intensity"] = p.intensity;
    j["ambient"] = p.ambient;
    j["normalize"] = p.normalization == Normalization::Paper ? "paper" : "exact";
    // Invalid UTF-8 in the gel path is an error, not replaced.
    try {
        return j.dump();
    } catch (const Json::exception &e) {
        throwInvalid(std::string("light gel path is not valid UTF-8: ") + e.what());
    }
}

StoredLight lightFromJson(std::string_view text) {
    if (text.size() > kMaxLightJsonBytes)
        throw Error(ErrorCode::Limit,
                    "light JSON is larger than " + std::to_string(kMaxLightJsonBytes) + " bytes");
    // Repeated keys are an error (the DOM would keep one silently); nesting is bounded.
    std::set<std::string> seen;
    bool duplicate = false;
    std::string duplicateKey, lastKey;
    const Json::parser_callback_t callback = [&](int depth, Json::parse_event_t event,
                                                 Json &parsed) {
        if (depth > 3) throw Error(ErrorCode::Parse, "light JSON is nested too deeply");
        if (event == Json::parse_event_t::key && depth == 1) {
            lastKey = parsed.get<std::string>();
            if (!seen.insert(lastKey).second) {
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
    if (!j.contains("format") || j["format"] != kFormat)
        throw Error(ErrorCode::Parse, "light JSON: \"format\" must be \"dlls.light\"");
    if (!j.contains("version") || !j["version"].is_number_integer())
        throw Error(ErrorCode::Parse, "light JSON: \"version\" must be an integer");
    if (j["version"].get<int64_t>() != kVersion)
        throw Error(ErrorCode::Unsupported, "light JSON version " + j["version"].dump() +
                                                " is not supported (this "
                                                "plugin reads version 1)");
    StoredLight light;
    LightParams &p = light.params;
    for (const auto &[key, v] : j.items()) {
        if (key == "format" || key == "version") continue;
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
        } else if (key == "ambient") {
            p.ambient = number(v, key);
        } else if (key == "normalize") {
            if (v == "exact")
                p.normalization = Normalization::Exact;
            else if (v == "paper")
                p.normalization = Normalization::Paper;
            else
                badField(key, "must be \"exact\" or \"paper\"");
        } else {
            badField(key, "is not a light field");
        }
    }
    try {
        validateLightParams(p);
    } catch (const Error &e) {
        throw Error(ErrorCode::InvalidArgument, std::string("light JSON: ") + e.what());
    }
    return light;
}

}  // namespace dlls
