#include "scene/height_profile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "core/finite_number.h"

namespace dlls {

Vector2 HeightProfile::riseDirection() const {
    return unitFromDegreesExact(angleDegrees);
}

namespace {

// The words of `text`, split at spaces and commas.
std::vector<std::string_view> words(std::string_view text) {
    std::vector<std::string_view> out;
    size_t at = 0;
    while (at < text.size()) {
        const size_t start = text.find_first_not_of(" \t\r\n,", at);
        if (start == std::string_view::npos) break;
        const size_t end = std::min(text.find_first_of(" \t\r\n,", start), text.size());
        out.push_back(text.substr(start, end - start));
        at = end;
    }
    return out;
}

std::string formatNumber17(double v) {
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, r.ptr);
}

}  // namespace

bool parseProfile(std::string_view text, HeightProfile &out, std::string &why) {
    const std::vector<std::string_view> w = words(text);
    auto arity = [&](size_t n, const char *form) {
        if (w.size() == n + 1) return true;
        why = std::string("expected \"") + form + "\"";
        return false;
    };
    if (w.empty()) {
        why = "empty (expected flat, bevel W, round W, dome or plane SLOPE ANGLE)";
        return false;
    }
    HeightProfile p;
    const std::string_view kind = w[0];
    if (kind == "flat" || kind == "dome") {
        if (!arity(0, kind == "flat" ? "flat" : "dome")) return false;
        p.kind = kind == "flat" ? ProfileKind::Flat : ProfileKind::Dome;
    } else if (kind == "bevel" || kind == "round") {
        if (!arity(1, kind == "bevel" ? "bevel W" : "round W")) return false;
        p.kind = kind == "bevel" ? ProfileKind::Bevel : ProfileKind::Round;
        if (!parseFiniteNumber(w[1], p.width) || !(p.width > 0) || p.width > kMaxProfileWidth) {
            why = "the width must be a number in (0, 1e12], got '" + std::string(w[1]) + "'";
            return false;
        }
    } else if (kind == "plane") {
        if (!arity(2, "plane SLOPE ANGLE")) return false;
        p.kind = ProfileKind::Plane;
        if (!parseFiniteNumber(w[1], p.slope) || p.slope < 0 || p.slope > kMaxProfileSlope) {
            why = "the slope must be a number in [0, 1e6], got '" + std::string(w[1]) + "'";
            return false;
        }
        if (!parseFiniteNumber(w[2], p.angleDegrees) || std::abs(p.angleDegrees) > 1e6) {
            why = "the angle must be a number of degrees, got '" + std::string(w[2]) + "'";
            return false;
        }
    } else {
        why = "unknown profile '" + std::string(kind) +
              "' (expected flat, bevel W, round W, dome or plane SLOPE ANGLE)";
        return false;
    }
    out = p;
    return true;
}

std::string formatProfile(const HeightProfile &p) {
    switch (p.kind) {
        case ProfileKind::Flat:
            return "flat";
        case ProfileKind::Dome:
            return "dome";
        case ProfileKind::Bevel:
            return "bevel " + formatNumber17(p.width);
        case ProfileKind::Round:
            return "round " + formatNumber17(p.width);
        case ProfileKind::Plane:
            return "plane " + formatNumber17(p.slope) + " " + formatNumber17(p.angleDegrees);
    }
    return "flat";
}

double profileFraction(ProfileKind kind, double d, double w) {
    if (!(w > 0)) return 1;
    const double x = std::clamp(d / w, 0.0, 1.0);
    if (kind == ProfileKind::Bevel) return x;
    const double rest = 1 - x;
    return std::sqrt(std::max(0.0, (1 - rest) * (1 + rest)));  // sqrt(1 - rest^2), no cancellation
}

}  // namespace dlls
