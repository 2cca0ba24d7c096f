#include "edit/handles.h"

#include <algorithm>
#include <cmath>

namespace dlls {

namespace {

constexpr double kDegrees = 180 / M_PI;

void requirePositiveOption(const char *name, double v) {
    if (!(std::isfinite(v) && v > 0))
        throwInvalid(std::string(name) + " must be finite and > 0, got " + formatNumber(v));
}

double distanceToSegment(Point2 p, Point2 a, Point2 b) {
    const Vector2 ab = b - a;
    const double l2 = lengthSquared(ab);
    const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    return length(p - (a + ab * t));
}

}  // namespace

void validateEditOptions(const EditOptions &o) {
    requirePositiveOption("reference_height", o.referenceHeight);
    requirePositiveOption("automatic_gel_height", o.automaticGelHeight);
    if (!(std::isfinite(o.minGelHeight) && o.minGelHeight >= 0))
        throwInvalid("min_gel_height must be finite and >= 0, got " + formatNumber(o.minGelHeight));
    requirePositiveOption("gel_height_stem_scale", o.gelHeightStemScale);
    requirePositiveOption("min_handle_distance_px", o.minHandleDistancePx);
    requirePositiveOption("slider_offset_px", o.sliderOffsetPx);
    requirePositiveOption("min_rect_size_px", o.minRectSizePx);
    requirePositiveOption("rotation_handle_offset_px", o.rotationHandleOffsetPx);
    if (!(o.maxAlphaE > 0 && o.maxAlphaE < 1))
        throwInvalid("max_alpha_e must be in (0, 1), got " + formatNumber(o.maxAlphaE));
}

Vector2 blurAxisA(double angleDeg) {
    const double a = angleDeg / kDegrees;
    return {std::cos(a), std::sin(a)};
}

Vector2 blurAxisB(double angleDeg) {
    const Vector2 u = blurAxisA(angleDeg);
    return {-u.y, u.x};
}

Vector2 screenUpOnCanvas(const Affine &screenFromCanvas) {
    const Vector2 up = screenFromCanvas.inverse().applyVector({0, -1});
    return up / length(up);
}

Overlay layoutOverlay(const LightParams &p, const EditOptions &o, const Affine &screenFromCanvas) {
    validateLightParams(p);
    validateEditOptions(o);
    const Affine canvasFromScreen = screenFromCanvas.inverse();
    const double pixels = screenFromCanvas.scale();  // screen pixels per canvas unit
    Overlay overlay;
    auto set = [&](Handle h, Point2 at) { overlay.handles[size_t(h)] = {true, at}; };
    const Rect &r = p.textureRect;
    const Point2 c = r.center();
    overlay.center = c;
    // The gel's axes: the rectangle turns with it about its centre.
    const Vector2 u = unitFromDegreesExact(p.gelRotationDeg), v{-u.y, u.x};
    auto at = [&](double x, double y) {  // (x, y) in the rectangle's own frame, from c
        return c + u * x + v * y;
    };
    const double hw = 0.5 * r.width, hh = 0.5 * r.height;
    if (p.gelRotationDeg == 0) {  // (the upright corners exactly as given)
        overlay.corners = {Point2{r.x, r.y}, Point2{r.x + r.width, r.y},
                           Point2{r.x + r.width, r.y + r.height}, Point2{r.x, r.y + r.height}};
        set(Handle::Top, {c.x, r.y});
        set(Handle::Right, {r.x + r.width, c.y});
        set(Handle::Bottom, {c.x, r.y + r.height});
        set(Handle::Left, {r.x, c.y});
    } else {
        overlay.corners = {at(-hw, -hh), at(hw, -hh), at(hw, hh), at(-hw, hh)};
        set(Handle::Top, at(0, -hh));
        set(Handle::Right, at(hw, 0));
        set(Handle::Bottom, at(0, hh));
        set(Handle::Left, at(-hw, 0));
    }
    set(Handle::RectMove, c);
    set(Handle::TopLeft, overlay.corners[0]);
    set(Handle::TopRight, overlay.corners[1]);
    set(Handle::BottomRight, overlay.corners[2]);
    set(Handle::BottomLeft, overlay.corners[3]);
    overlay.gelRotationDeg = p.gelRotationDeg;
    if (o.rotationHandle) set(Handle::GelRotate, at(0, -hh - o.rotationHandleOffsetPx / pixels));

    // The shadow an object of the reference height casts, from the texture centre.
    const double dirLength = length(p.shadowDir);
    const Vector2 dir = dirLength > 0 ? p.shadowDir / dirLength : Vector2{1, 0};
    overlay.referenceHeight = o.referenceHeight;
    overlay.shadowLength = shadowLengthFromAlphaS(p.alphaS, o.referenceHeight);
    overlay.shadowAngleDeg = std::atan2(dir.y, dir.x) * kDegrees;
    set(Handle::Shadow, c + dir * overlay.shadowLength);

    // Blur axis ends, at least min_handle_distance_px out.
    overlay.blurA = p.blurA;
    overlay.blurB = p.blurB;
    overlay.blurAngleDeg = p.blurAngleDeg;
    const double least = o.minHandleDistancePx / pixels;
    set(Handle::BlurA, c + blurAxisA(p.blurAngleDeg) * std::max(p.blurA, least));
    set(Handle::BlurB, c + blurAxisB(p.blurAngleDeg) * std::max(p.blurB, least));

    // The alpha_e slider, slider_offset_px below the rectangle's bottom edge on screen.
    const Vector2 down = canvasFromScreen.applyVector({0, o.sliderOffsetPx});
    overlay.sliderStart = overlay.corners[3] + down;
    overlay.sliderEnd = overlay.corners[2] + down;
    const double t = std::clamp(p.alphaE / o.maxAlphaE, 0.0, 1.0);
    set(Handle::AlphaE, overlay.sliderStart + (overlay.sliderEnd - overlay.sliderStart) * t);

    // The gel-height stem, up the screen from the centre.
    overlay.gelHeight = p.gelHeight > 0 ? p.gelHeight : o.automaticGelHeight;
    set(Handle::GelHeight,
        c + screenUpOnCanvas(screenFromCanvas) * (overlay.gelHeight * o.gelHeightStemScale));
    return overlay;
}

Handle hitTest(const LightParams &p, const EditOptions &o, const Affine &screenFromCanvas,
               Point2 pointer, double tolerancePx) {
    if (!(std::isfinite(pointer.x) && std::isfinite(pointer.y)))
        throwInvalid("pointer must be finite");
    if (!(std::isfinite(tolerancePx) && tolerancePx >= 0))
        throwInvalid("tolerance_px must be finite and >= 0, got " + formatNumber(tolerancePx));
    const Overlay overlay = layoutOverlay(p, o, screenFromCanvas);
    // Point handles: the nearest wins (the move handle is the inside, not a point).
    Handle best = Handle::None;
    double bestDistance = tolerancePx;
    for (int h = int(Handle::TopLeft); h < kHandleCount; ++h) {
        const Overlay::Entry &e = overlay.handles[size_t(h)];
        if (!e.visible) continue;
        const double d = length(screenFromCanvas.apply(e.canvas) - pointer);
        if (d <= bestDistance) {
            best = Handle(h);
            bestDistance = d;
        }
    }
    if (best != Handle::None) return best;
    // Edges along their length.
    const Handle edges[4] = {Handle::Top, Handle::Right, Handle::Bottom, Handle::Left};
    std::array<Point2, 4> screen;
    for (int k = 0; k < 4; ++k)
        screen[size_t(k)] = screenFromCanvas.apply(overlay.corners[size_t(k)]);
    for (int k = 0; k < 4; ++k) {
        const double d = distanceToSegment(pointer, screen[size_t(k)], screen[size_t((k + 1) % 4)]);
        if (d <= bestDistance) {
            best = edges[k];
            bestDistance = d;
        }
    }
    if (best != Handle::None) return best;
    // Inside the (possibly sheared or rotated on screen) rectangle: same side of every edge.
    int positive = 0, negative = 0;
    for (int k = 0; k < 4; ++k) {
        const double side =
            cross(screen[size_t((k + 1) % 4)] - screen[size_t(k)], pointer - screen[size_t(k)]);
        positive += side > 0;
        negative += side < 0;
    }
    return positive == 0 || negative == 0 ? Handle::RectMove : Handle::None;
}

}  // namespace dlls
