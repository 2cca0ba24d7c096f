// pixel_grid.h: the output's pixel grid and windows of it, the value types every room shares.
#pragma once

#include <algorithm>

#include "core/geometry.h"

namespace dlls {

// Maps canvas units to a pixel grid: pixel (i, j) covers canvas
// [origin.x + i/scale, origin.x + (i+1)/scale] x [origin.y + j/scale, ...].
struct PixelGrid {
    Point2 origin;
    double scale = 1;
    Point2 canvasFromPixel(double i, double j) const {
        return {origin.x + i / scale, origin.y + j / scale};
    }
};

// A half-open window of pixels [x0, x1) x [y0, y1).
struct TileWindow {
    int x0, y0, x1, y1;
};

inline bool emptyWindow(const TileWindow &w) {
    return w.x0 >= w.x1 || w.y0 >= w.y1;
}

// The smallest window holding both (an empty one, x0 >= x1, holds nothing).
inline TileWindow unite(const TileWindow &a, const TileWindow &b) {
    if (a.x0 >= a.x1) return b;
    if (b.x0 >= b.x1) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace dlls
