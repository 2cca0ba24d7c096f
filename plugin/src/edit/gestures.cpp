#include "edit/gestures.h"

#include <algorithm>
#include <cmath>

namespace dlls {

namespace {

constexpr double kDegrees = 180 / M_PI;

double snapDegrees(double degrees, double step) {
    return std::round(degrees / step) * step;
}

// A rectangle from an anchor and a dragged corner, each side at least `least` (keeping the
// side the corner was on when it collapses onto the anchor).
Rect spanRect(Point2 anchor, Point2 corner, Vector2 side, double least) {
    auto span = [&](double a, double c, double s, double &lo, double &extent) {
        double d = c - a;
        if (std::abs(d) < least) d = (d != 0 ? (d > 0 ? 1 : -1) : (s >= 0 ? 1 : -1)) * least;
        lo = std::min(a, a + d);
        extent = std::abs(d);
    };
    Rect r;
    span(anchor.x, corner.x, side.x, r.x, r.width);
    span(anchor.y, corner.y, side.y, r.y, r.height);
    return r;
}

Rect dragCorner(const Rect &r0, Handle h, Vector2 delta, uint32_t mods, double least) {
    const bool right = h == Handle::TopRight || h == Handle::BottomRight;
    const bool bottom = h == Handle::BottomRight || h == Handle::BottomLeft;
    const Point2 corner0{right ? r0.x + r0.width : r0.x, bottom ? r0.y + r0.height : r0.y};
    const Vector2 side{right ? 1.0 : -1.0, bottom ? 1.0 : -1.0};  // from the anchor
    const bool aboutCenter = mods & kModifierAlt;
    const Point2 anchor =
        aboutCenter ? r0.center() : corner0 - Vector2{side.x * r0.width, side.y * r0.height};
    Point2 corner = corner0 + delta;
    if (mods & kModifierShift) {
        // Keep the aspect: the larger relative stretch sets both sides, in the quadrant
        // the pointer is in.
        const Vector2 d = corner - anchor, d0 = corner0 - anchor;
        const double s = std::max(std::abs(d.x / d0.x), std::abs(d.y / d0.y));
        const double sx = d.x != 0 ? (d.x > 0 ? 1 : -1) : (d0.x > 0 ? 1 : -1);
        const double sy = d.y != 0 ? (d.y > 0 ? 1 : -1) : (d0.y > 0 ? 1 : -1);
        const double k =
            std::max(s, least / std::min(std::abs(d0.x), std::abs(d0.y)) * (aboutCenter ? 2 : 1));
        corner = anchor + Vector2{sx * std::abs(d0.x) * k, sy * std::abs(d0.y) * k};
    }
    if (!aboutCenter) return spanRect(anchor, corner, side, least);
    const Rect half = spanRect(anchor, corner, side, least / 2);
    const Vector2 h2{half.width, half.height};
    return {anchor.x - h2.x, anchor.y - h2.y, 2 * h2.x, 2 * h2.y};
}

Rect dragEdge(const Rect &r0, Handle h, Vector2 delta, uint32_t mods, double least) {
    const bool horizontal = h == Handle::Left || h == Handle::Right;  // moves x
    const double sign = (h == Handle::Right || h == Handle::Bottom) ? 1 : -1;
    double lo = horizontal ? r0.x : r0.y, size = horizontal ? r0.width : r0.height;
    const double d = horizontal ? delta.x : delta.y;
    const double center = lo + size / 2;
    double a, b;  // the interval after the drag
    if (mods & kModifierAlt) {
        const double half = std::max(least / 2, size / 2 + sign * d);
        a = center - half;
        b = center + half;
    } else if (sign > 0) {
        a = lo;
        b = std::max(lo + least, lo + size + d);
    } else {
        b = lo + size;
        a = std::min(b - least, lo + d);
    }
    Rect r = r0;
    (horizontal ? r.x : r.y) = a;
    (horizontal ? r.width : r.height) = b - a;
    return r;
}

}  // namespace

LightParams dragTo(const DragStart &drag, Point2 pointer, uint32_t mods) {
    if (!(std::isfinite(pointer.x) && std::isfinite(pointer.y)))
        throwInvalid("pointer must be finite");
    if (!(std::isfinite(drag.pointerStart.x) && std::isfinite(drag.pointerStart.y)))
        throwInvalid("drag pointer_start must be finite");
    const Overlay overlay = layoutOverlay(drag.start, drag.options, drag.screenFromCanvas);
    const Affine canvasFromScreen = drag.screenFromCanvas.inverse();
    const Vector2 delta =
        canvasFromScreen.apply(pointer) - canvasFromScreen.apply(drag.pointerStart);
    const EditOptions &o = drag.options;
    const double least = o.minRectSizePx / drag.screenFromCanvas.scale();
    const Point2 c = overlay.center;
    const Point2 handle0 = overlay.handles[size_t(drag.handle)].canvas;
    const Point2 handle = handle0 + delta;
    LightParams p = drag.start;
    switch (drag.handle) {
        case Handle::RectMove: {
            Vector2 d = delta;
            if (mods & kModifierShift) (std::abs(d.x) >= std::abs(d.y) ? d.y : d.x) = 0;
            p.textureRect.x += d.x;
            p.textureRect.y += d.y;
            break;
        }
        case Handle::TopLeft:
        case Handle::TopRight:
        case Handle::BottomRight:
        case Handle::BottomLeft:
        case Handle::Top:
        case Handle::Right:
        case Handle::Bottom:
        case Handle::Left: {
            const bool corner = drag.handle <= Handle::BottomLeft;
            const Rect &r0 = drag.start.textureRect;
            if (drag.start.gelRotationDeg == 0) {
                p.textureRect = corner ? dragCorner(r0, drag.handle, delta, mods, least)
                                       : dragEdge(r0, drag.handle, delta, mods, least);
                break;
            }
            // A turned rectangle: the same drag in its own frame (centred on its centre),
            // the result's centre mapped back to the canvas.
            const Vector2 u = unitFromDegreesExact(drag.start.gelRotationDeg), v{-u.y, u.x};
            const Rect local{-0.5 * r0.width, -0.5 * r0.height, r0.width, r0.height};
            const Vector2 d{dot(delta, u), dot(delta, v)};
            const Rect r = corner ? dragCorner(local, drag.handle, d, mods, least)
                                  : dragEdge(local, drag.handle, d, mods, least);
            const Point2 moved = c + u * r.center().x + v * r.center().y;
            p.textureRect = {moved.x - 0.5 * r.width, moved.y - 0.5 * r.height, r.width, r.height};
            break;
        }
        case Handle::GelRotate: {
            // The handle points up the gel's own frame (-v), at the rotation plus -90 degrees.
            const Vector2 w = handle - c;
            if (!(length(w) > 0)) break;  // onto the centre: the rotation is kept
            double degrees = std::atan2(w.y, w.x) * kDegrees + 90;
            if (mods & kModifierShift) degrees = snapDegrees(degrees, 15);
            p.gelRotationDeg = degrees;
            break;
        }
        case Handle::Shadow: {
            Vector2 v = handle - c;
            const double l = length(v);
            if (!(l > 0)) {  // onto the centre: overhead light, direction kept
                p.alphaS = 1;
                break;
            }
            if (mods & kModifierShift) {
                const double a = snapDegrees(std::atan2(v.y, v.x) * kDegrees, 15) / kDegrees;
                v = Vector2{std::cos(a), std::sin(a)} * l;
            }
            p.shadowDir = v / l;
            p.alphaS = std::max(kMinAlphaS, alphaSFromShadowLength(l, o.referenceHeight));
            break;
        }
        case Handle::BlurA: {
            // Relative to where the handle was drawn, so grabbing a zero blur changes nothing.
            const Vector2 v = handle - c;
            const double shown = length(handle0 - c), l = length(v);
            double angle = drag.start.blurAngleDeg;
            if (l > 0) angle = std::atan2(v.y, v.x) * kDegrees;
            if (mods & kModifierShift) angle = snapDegrees(angle, 15);
            p.blurAngleDeg = angle;
            p.blurA = std::max(0.0, drag.start.blurA + (l - shown));
            if (mods & kModifierAlt)
                p.blurB =
                    drag.start.blurA > 0 ? drag.start.blurB * p.blurA / drag.start.blurA : p.blurA;
            break;
        }
        case Handle::BlurB: {
            const Vector2 axis = blurAxisB(drag.start.blurAngleDeg);
            const double shown = dot(handle0 - c, axis);
            p.blurB = std::max(0.0, drag.start.blurB + (dot(handle - c, axis) - shown));
            if (mods & kModifierShift) p.blurA = p.blurB;
            break;
        }
        case Handle::AlphaE: {
            const Vector2 track = overlay.sliderEnd - overlay.sliderStart;
            const double t = dot(handle - overlay.sliderStart, track) / lengthSquared(track);
            p.alphaE = std::clamp(t, 0.0, 1.0) * o.maxAlphaE;
            break;
        }
        case Handle::GelHeight: {
            const double z =
                dot(handle - c, screenUpOnCanvas(drag.screenFromCanvas)) / o.gelHeightStemScale;
            // Strictly above min_gel_height (the tallest object top), and never zero, which
            // would mean "automatic".
            const double floor = std::max(o.minGelHeight * (1 + 1e-6), 1e-6);
            p.gelHeight = std::max(z, floor);
            break;
        }
        default:
            throwInvalid("drag handle " + std::to_string(uint32_t(drag.handle)) +
                         " is not a handle (DLLS_HANDLE_RECT_MOVE .. DLLS_HANDLE_GEL_ROTATE)");
    }
    validateLightParams(p);
    return p;
}

}  // namespace dlls
