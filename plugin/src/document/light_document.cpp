#include "document/light_document.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

#include "core/error.h"
#include "light/light_fields.h"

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

bool inForm(const LightField &field, bool single) {
    return field.forms == JsonForms::Both || (field.forms == JsonForms::Single) == single;
}

// The rows of the key `field` starts (rows of one key are adjacent in the table).
std::span<const LightField> rowsOfKey(std::span<const LightField> fields, size_t first) {
    size_t end = first + 1;
    while (end < fields.size() && std::string_view(fields[end].jsonKey) == fields[first].jsonKey)
        ++end;
    return fields.subspan(first, end - first);
}

// The first parameter the one-light form cannot hold that is not at its default.
const LightField *setOnlyFieldUsed(const LightParams &p) {
    for (const LightField &field : lightFields())
        if (field.forms == JsonForms::Set && field.get(p) != field.defaultValue) return &field;
    return nullptr;
}

Json jsonValue(const LightField &field, double value) {
    if (field.domain == FieldDomain::Normalization)
        return normalizationName(Normalization(int64_t(value)));
    return value;
}

// The fields of one light in the form `single` ("dlls.light", with the ambient) or a set's
// entry, in the table's order.
void writeLightFields(Json &j, const StoredLight &light, bool single) {
    if (!light.gel.empty()) j["gel"] = light.gel;
    const auto fields = lightFields();
    for (size_t k = 0; k < fields.size();) {
        const auto rows = rowsOfKey(fields, k);
        k += rows.size();
        if (!inForm(rows[0], single)) continue;
        Json &out = j[rows[0].jsonKey];
        if (rows[0].jsonIndex < 0) {
            out = jsonValue(rows[0], rows[0].get(light.params));
        } else {
            out = Json::array();
            for (const LightField &row : rows) out.push_back(row.get(light.params));
        }
    }
}

double fieldFromJson(const LightField &field, const Json &v, const std::string &key) {
    if (field.domain != FieldDomain::Normalization) return number(v, key);
    const auto n = v.is_string() ? normalizationNamed(v.get<std::string>()) : std::nullopt;
    if (!n) badField(key, "must be \"exact\" or \"paper\"");
    return fieldNumber(*n);
}

// Reads one light field; false when `key` is not one in this form.
bool readLightField(const std::string &key, const Json &v, StoredLight &light, bool single) {
    if (key == "gel") {
        if (!v.is_string()) badField(key, "must be a string");
        light.gel = v.get<std::string>();
        checkGelPath(light.gel);
        return true;
    }
    const auto fields = lightFields();
    for (size_t k = 0; k < fields.size(); ++k) {
        if (key != fields[k].jsonKey) continue;
        const auto rows = rowsOfKey(fields, k);
        if (!inForm(rows[0], single)) return false;
        if (rows[0].jsonIndex < 0) {
            rows[0].set(light.params, fieldFromJson(rows[0], v, key));
            return true;
        }
        if (!v.is_array() || v.size() != rows.size())
            badField(key, "must be an array of " + std::to_string(rows.size()) + " numbers");
        // Every element is checked before any is stored.
        std::vector<double> values;
        for (size_t i = 0; i < rows.size(); ++i) values.push_back(number(v[i], key));
        for (size_t i = 0; i < rows.size(); ++i) rows[i].set(light.params, values[i]);
        return true;
    }
    return false;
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
    std::string text;
    try {
        text = j.dump();
    } catch (const Json::exception &e) {
        throwInvalid(std::string("light gel path or name is not valid UTF-8: ") + e.what());
    }
    if (text.size() > kMaxLightJsonBytes)  // (cannot happen for a valid set: see the header)
        throw Error(ErrorCode::Limit, "light JSON would be " + std::to_string(text.size()) +
                                          " bytes; readers take at most " +
                                          std::to_string(kMaxLightJsonBytes));
    return text;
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
    // A set light's own ambient is not part of it (the set's is), nor written: left out, so a
    // one-light document's ambient carried into its set still reads back as the same light.
    LightParams a = light.params, b = o.light.params;
    a.ambient = b.ambient = 0;
    return light.gel == o.light.gel && a == b && name == o.name && color == o.color;
}

std::string lightToJson(const StoredLight &light) {
    validateLightParams(light.params);
    if (const LightField *f = setOnlyFieldUsed(light.params))
        throw Error(ErrorCode::Unsupported, std::string(f->name) +
                                                " is stored in the light-set form "
                                                "(dlls.document/2) only");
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
    requireAmbient(set.ambient);
    requireLightCount(set.lights.size());
    for (size_t k = 0; k < set.lights.size(); ++k) {
        const StoredSetLight &l = set.lights[k];
        try {
            validateLightParams(l.light.params);
            checkGelPath(l.light.gel);
            if (l.name.size() > kMaxLightNameBytes)
                throwInvalid("name is longer than " + std::to_string(kMaxLightNameBytes) +
                             " bytes");
            if (l.name.find('\0') != std::string::npos) throwInvalid("name contains a NUL");
            requireLightColor(l.color, l.light.params.intensity);
            requireUniqueName(k,
                              [&](size_t j) -> const std::string & { return set.lights[j].name; });
        } catch (const Error &e) {
            throw Error(e.code(), "lights[" + std::to_string(k) + "]: " + e.what());
        }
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
            if (v.size() > kMaxLights)
                throw Error(ErrorCode::Limit, "light JSON: a set holds at most " +
                                                  std::to_string(kMaxLights) + " lights");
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
        set.ambient[2] != set.ambient[0] || setOnlyFieldUsed(l.light.params))
        throw Error(ErrorCode::Unsupported,
                    "the stored light has a colour, a coloured ambient or a parameter of the "
                    "set form (a rotated gel); dlls.document/1 cannot say it (use "
                    "dlls.document/2)");
    StoredLight light = l.light;
    light.params.ambient = set.ambient[0];
    return light;
}

}  // namespace dlls
