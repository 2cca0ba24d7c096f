#include "light/light_fields.h"

#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/require.h"

namespace dlls {
namespace {

#define DLLS_FIELD_ROW(name, member, unit, domain, value, json, index, forms, frozen, summary, \
                       feeds)                                                                  \
    LightField{#name,                                                                          \
               unit,                                                                           \
               FieldDomain::domain,                                                            \
               value,                                                                          \
               #json,                                                                          \
               index,                                                                          \
               JsonForms::forms,                                                               \
               frozen,                                                                         \
               summary,                                                                        \
               unsigned(feeds),                                                                \
               [](const LightParams &p) { return fieldNumber(p.member); },                     \
               [](LightParams &p, double v) { assignField(p.member, v); }},
#define DLLS_LIGHT_FIELD(name, member, c, unit, domain, value, json, index, forms, summary, feeds) \
    DLLS_FIELD_ROW(name, member, unit, domain, value, json, index, forms, true, summary, feeds)
#define DLLS_LIGHT_FIELD_BESIDE(name, member, c, unit, domain, value, json, index, forms, summary, \
                                feeds)                                                             \
    DLLS_FIELD_ROW(name, member, unit, domain, value, json, index, forms, false, summary, feeds)

using namespace field_feeds;
constexpr LightField kFields[] = {
#include "light/light_fields.def"
};

#undef DLLS_LIGHT_FIELD
#undef DLLS_LIGHT_FIELD_BESIDE
#undef DLLS_FIELD_ROW

constexpr const char *kNormalizationNames[] = {"exact", "paper"};
constexpr double kUnbounded = HUGE_VAL;

void requireLength(const char *name, double value) {
    requirePositive(name, value);
    if (!(value >= kMinLength && value <= kMaxLength))
        throwInvalid(std::string(name) + " must be in [" + formatNumber(kMinLength) + ", " +
                     formatNumber(kMaxLength) + "], got " + formatNumber(value));
}

void requireUnitInterval(const char *name, double value, const char *interval, bool inside) {
    requireFinite(name, value);
    if (!inside)
        throwInvalid(std::string(name) + " must be in " + interval + ", got " +
                     formatNumber(value));
}

std::string textOf(FieldDomain domain) {
    const FieldBounds b = boundsOf(domain);
    const auto interval = [&] {
        return std::string(b.minimumExclusive ? "(" : "[") + formatNumber(b.minimum) + ", " +
               formatNumber(b.maximum) + (b.maximumExclusive ? ")" : "]");
    };
    switch (domain) {
        case FieldDomain::Coordinate:
        case FieldDomain::Rotation:
            return "|v| <= " + formatNumber(b.maximum);
        case FieldDomain::Direction:
        case FieldDomain::Angle:
            return "any finite number";
        case FieldDomain::LengthOrAuto:
            return "0 (automatic) or " + interval();
        case FieldDomain::AlphaS:
            return "(0, 1], at least " + formatNumber(b.minimum);
        case FieldDomain::Normalization:
            return "0 (exact) or 1 (paper)";
        default:
            return interval();
    }
}

}  // namespace

std::span<const LightField> lightFields() {
    return kFields;
}

FieldBounds boundsOf(FieldDomain domain) {
    switch (domain) {
        case FieldDomain::Coordinate:
            return {-kMaxCoordinate, kMaxCoordinate};
        case FieldDomain::Length:
            return {kMinLength, kMaxLength};
        case FieldDomain::LengthOrAuto:
            return {kMinLength, kMaxLength, false, false, true};
        case FieldDomain::Extent:
            return {0, kMaxLength};
        case FieldDomain::Direction:
        case FieldDomain::Angle:
            return {-kUnbounded, kUnbounded};
        case FieldDomain::Rotation:
            return {-kMaxGelRotationDeg, kMaxGelRotationDeg};
        case FieldDomain::AlphaS:
            return {kMinAlphaS, 1};
        case FieldDomain::EmitterRatio:
            return {0, 1, false, true};
        case FieldDomain::Fraction:
            return {0, 1};
        case FieldDomain::Intensity:
            return {0, kMaxIntensity, true, false};
        case FieldDomain::Normalization:
            return {0, 1};
    }
    return {-kUnbounded, kUnbounded};
}

const char *domainText(FieldDomain domain) {
    static const auto texts = [] {
        std::array<std::string, size_t(FieldDomain::Normalization) + 1> t;
        for (size_t k = 0; k < t.size(); ++k) t[k] = textOf(FieldDomain(k));
        return t;
    }();
    return texts[size_t(domain)].c_str();
}

const char *normalizationName(Normalization n) {
    return kNormalizationNames[n == Normalization::Paper ? 1 : 0];
}

std::optional<Normalization> normalizationNamed(std::string_view name) {
    for (size_t k = 0; k < std::size(kNormalizationNames); ++k)
        if (name == kNormalizationNames[k]) return Normalization(k);
    return std::nullopt;
}

const char *normalizationChoices() {
    static const std::string choices = [] {
        std::string joined;
        for (const char *name : kNormalizationNames) {
            if (!joined.empty()) joined += '|';
            joined += name;
        }
        return joined;
    }();
    return choices.c_str();
}

void validateField(const LightField &field, double v) {
    const char *name = field.name;
    switch (field.domain) {
        case FieldDomain::Coordinate:
            requireFinite(name, v);
            requireAtMost(name, v, kMaxCoordinate);
            break;
        case FieldDomain::Length:
            requireLength(name, v);
            break;
        case FieldDomain::LengthOrAuto:
            requireNonNegative(name, v);
            if (v != 0) requireLength(name, v);
            break;
        case FieldDomain::Extent:
            requireNonNegative(name, v);
            requireAtMost(name, v, kMaxLength);
            break;
        case FieldDomain::Direction:
        case FieldDomain::Angle:
            requireFinite(name, v);
            break;
        case FieldDomain::Rotation:
            requireFinite(name, v);
            requireAtMost(name, v, kMaxGelRotationDeg);
            break;
        case FieldDomain::AlphaS:
            requireUnitInterval(name, v, "(0, 1]", v > 0 && v <= 1);
            if (v < kMinAlphaS)
                throwInvalid(std::string(name) + " below " + formatNumber(kMinAlphaS) +
                             " is not supported (shadows longer than 1e9 x height), got " +
                             formatNumber(v));
            break;
        case FieldDomain::EmitterRatio:
            requireUnitInterval(name, v, "[0, 1)", v >= 0 && v < 1);
            break;
        case FieldDomain::Fraction:
            requireUnitInterval(name, v, "[0, 1]", v >= 0 && v <= 1);
            break;
        case FieldDomain::Intensity:
            requirePositive(name, v);
            requireAtMost(name, v, kMaxIntensity);
            break;
        case FieldDomain::Normalization:
            if (v != 0 && v != 1)
                throwInvalid(std::string(name) + " must be 0 (exact) or 1 (paper), got " +
                             std::to_string(int64_t(v)));
            break;
    }
}

}  // namespace dlls
