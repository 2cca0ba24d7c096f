// light_fields.h: the light's parameters as data (the rows of light_fields.def), so that
// validation, JSON, defaults and descriptions list them once.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "light/light_params.h"

namespace dlls {

// The values a parameter accepts. Bounds are in FieldBounds; messages name them.
enum class FieldDomain {
    Coordinate,    // finite, |v| <= kMaxCoordinate
    Length,        // [kMinLength, kMaxLength]
    LengthOrAuto,  // 0 (automatic) or a Length
    Extent,        // [0, kMaxLength]
    Direction,     // finite
    Angle,         // finite, degrees
    Rotation,      // finite, |v| <= kMaxGelRotationDeg
    AlphaS,        // (0, 1], at least kMinAlphaS
    EmitterRatio,  // [0, 1)
    Fraction,      // [0, 1]
    Intensity,     // (0, kMaxIntensity]
    Normalization  // 0 exact, 1 paper (the names are the JSON and command-line spelling)
};

// The JSON forms a parameter is written in: the one-light "dlls.light" and the set's entries.
enum class JsonForms { Both, Single, Set };

// The caches a field feeds (light_fields.def's `feeds`), as flags.
namespace field_feeds {
enum FieldFeed : unsigned {
    None = 0,
    GelFilter = 1,    // the filtered gel F0
    Geometry = 2,     // the geometry field (Gbar, g) and E0's normalization
    Shadows = 4,      // the hard-shadow passes and penumbra samples
    LampShadows = 8,  // those only when alpha_e > 0 (the rect's centre is the fan's apex)
    Scale = 16,       // E0's scale alone (intensity times the normalization factor)
};
}  // namespace field_feeds

struct FieldBounds {
    double minimum, maximum;
    bool minimumExclusive = false, maximumExclusive = false;
    bool zeroIsAutomatic = false;  // 0 is accepted below minimum, meaning "choose for me"
};

struct LightField {
    const char *name;  // the C name, as messages say it
    const char *unit;  // "canvas", "deg" or ""
    FieldDomain domain;
    double defaultValue;
    const char *jsonKey;
    int jsonIndex;  // position in the key's array; -1 for a scalar key
    JsonForms forms;
    bool inFrozenParams;  // a member of dlls_light_params (else beside it)
    const char *summary;
    unsigned feeds;  // field_feeds flags
    double (*get)(const LightParams &);
    void (*set)(LightParams &, double);
};

std::span<const LightField> lightFields();
FieldBounds boundsOf(FieldDomain domain);
// The domain as a reader writes it: "(0, 1e+30]", "0 (automatic) or [1e-12, 1e+12]".
const char *domainText(FieldDomain domain);

// The spelling of a Normalization value ("exact", "paper"); the value of a spelling.
const char *normalizationName(Normalization n);
std::optional<Normalization> normalizationNamed(std::string_view name);
// Every spelling by value, '|'-separated: "exact|paper".
const char *normalizationChoices();

// A member's value as the table holds it (enumerations by their number), and back.
template <class T>
constexpr double fieldNumber(T value) {
    if constexpr (std::is_enum_v<T>)
        return double(static_cast<std::underlying_type_t<T>>(value));
    else
        return double(value);
}

template <class T>
constexpr void assignField(T &member, double value) {
    if constexpr (std::is_enum_v<T> || std::is_integral_v<T>)
        member = static_cast<T>(static_cast<int64_t>(value));
    else
        member = value;
}

// Throws Error(InvalidArgument) naming the field when `value` is outside its domain.
void validateField(const LightField &field, double value);

}  // namespace dlls
