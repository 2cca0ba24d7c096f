// height_profile.h: the shape of a raised object's top (data-profile). A flat prism is the
// default; a bevel rises from the outline over a width (straight or rounded), a dome caps the
// whole outline, a plane tilts the top. Heights come from the distance d to the outline (the
// bevels and the dome) or from the position (the plane); docs/design.md, "Relief".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/geometry.h"

namespace dlls {

enum class ProfileKind : uint8_t { Flat, Bevel, Round, Dome, Plane };

struct HeightProfile {
    ProfileKind kind = ProfileKind::Flat;
    double width = 0;         // Bevel, Round: how far from the outline the top is reached (> 0)
    double slope = 0;         // Plane: height per canvas unit along `angleDegrees` (>= 0)
    double angleDegrees = 0;  // Plane: where the top rises, canvas frame (0: +x, 90: +y)

    bool flat() const { return kind == ProfileKind::Flat; }
    // Whether the height follows the distance to the outline (else the position).
    bool fromDistance() const {
        return kind == ProfileKind::Bevel || kind == ProfileKind::Round ||
               kind == ProfileKind::Dome;
    }
    // The plane's unit direction of rise.
    Vector2 riseDirection() const;
    bool operator==(const HeightProfile &) const = default;
};

// The largest bevel width and plane slope accepted (a plane steeper than this is a wall).
inline constexpr double kMaxProfileWidth = 1e12;
inline constexpr double kMaxProfileSlope = 1e6;

// Parses data-profile's grammar: "flat", "bevel W", "round W", "dome", "plane SLOPE ANGLE"
// (numbers after the keyword, separated by spaces or commas; ANGLE in degrees). False with
// `why` naming what was wrong.
bool parseProfile(std::string_view text, HeightProfile &out, std::string &why);
// The same text back (parseProfile(formatProfile(p)) == p up to the numbers' %.17g).
std::string formatProfile(const HeightProfile &profile);

// The fraction of the object's height reached at distance d >= 0 from the outline: a straight
// bevel min(1, d/w), a rounded one sqrt(1 - (1 - min(1, d/w))^2); the dome is the rounded
// form with w the largest distance inside the outline.
double profileFraction(ProfileKind kind, double d, double w);

}  // namespace dlls
