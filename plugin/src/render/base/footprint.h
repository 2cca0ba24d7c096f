// footprint.h: where a light can reach on the canvas, in canvas units and in pixels.
//
// A ground point p sees the gel at u = (p - c_t + kappa) / (w_t, h_t) + 1/2 for kappa in the
// blur ellipse (docs/design.md, "The maths"), whatever alpha_s and alpha_e: the footprint is the
// (rotated) texture rectangle's bounds grown by the ellipse's half extents. Outside it E = 0
// exactly.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "light/light.h"
#include "scene/scene.h"

namespace dlls {

// Half extents (x, y) of the blur ellipse on the canvas.
inline Vector2 kernelHalfExtent(const Light &light) {
    return {std::hypot(light.kernelAxisA.x, light.kernelAxisB.x),
            std::hypot(light.kernelAxisA.y, light.kernelAxisB.y)};
}

inline Rect lightFootprint(const Light &light) {
    const Vector2 e = kernelHalfExtent(light);
    const Point2 c = light.textureCenter;
    const Vector2 h = light.textureHalfExtent() + e;
    return {c.x - h.x, c.y - h.y, 2 * h.x, 2 * h.y};
}

// The pixels of `window` whose squares meet canvas rectangle r (may be empty: x0 >= x1).
inline TileWindow pixelsCovering(const Rect &r, const PixelGrid &grid, const TileWindow &window) {
    auto lo = [](double v) { return int(std::clamp(std::floor(v), -1e9, 1e9)); };
    auto hi = [](double v) { return int(std::clamp(std::ceil(v), -1e9, 1e9)); };
    const double s = grid.scale;
    TileWindow p{lo((r.x - grid.origin.x) * s), lo((r.y - grid.origin.y) * s),
                 hi((r.x + r.width - grid.origin.x) * s), hi((r.y + r.height - grid.origin.y) * s)};
    p.x0 = std::max(p.x0, window.x0);
    p.y0 = std::max(p.y0, window.y0);
    p.x1 = std::min(p.x1, window.x1);
    p.y1 = std::min(p.y1, window.y1);
    if (p.x0 >= p.x1 || p.y0 >= p.y1) p = {window.x0, window.y0, window.x0, window.y0};
    return p;
}

}  // namespace dlls
