#include "scene/edge_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dlls {

HalfPlane halfPlaneFromCoverage(double alpha, double gx, double gy) {
    if (!(alpha > 0)) return kEmptySubcell;
    if (!(alpha < 1)) return kFullSubcell;
    const double g = std::hypot(gx, gy);
    if (!(g > 1e-9)) return alpha >= 0.5 ? kFullSubcell : kEmptySubcell;
    // Outward normal n; inside is {n . (x - centre) <= t}. With a >= b the sides' projections,
    // the area as u = t + (a + b)/2 grows is a triangle (u <= b), a trapezoid (u <= a), then
    // the complement of a triangle; inverted here.
    const double nx = -gx / g, ny = -gy / g;
    const double a = std::max(std::abs(nx), std::abs(ny)), b = std::min(std::abs(nx), std::abs(ny));
    double u;
    if (b < 1e-12)
        u = alpha * a;
    else if (alpha <= b / (2 * a))
        u = std::sqrt(2 * a * b * alpha);
    else if (alpha <= 1 - b / (2 * a))
        u = alpha * a + b / 2;
    else
        u = a + b - std::sqrt(2 * a * b * (1 - alpha));
    const double t = u - (a + b) / 2;
    return {float(nx), float(ny), float(t + 0.5 * (nx + ny))};
}

HalfPlane CoverageRaster::fit(int x, int y) const {
    constexpr double r2 = 1.4142135623730951;
    const double alpha = at(x, y);
    if (alpha <= 0 || alpha >= 1) return alpha > 0 ? kFullSubcell : kEmptySubcell;
    const double gx = at(x + 1, y - 1) + r2 * at(x + 1, y) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                      r2 * at(x - 1, y) - at(x - 1, y + 1);
    const double gy = at(x - 1, y + 1) + r2 * at(x, y + 1) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                      r2 * at(x, y - 1) - at(x + 1, y - 1);
    return halfPlaneFromCoverage(alpha, gx, gy);
}

bool segmentMeetsEdgeCell(const EdgeCell &cell, double x0, double y0, double x1, double y1) {
    constexpr int k = kSubcells;
    const double dx = x1 - x0, dy = y1 - y0;
    int si = std::clamp(int(std::floor(x0)), 0, k - 1), sj = std::clamp(int(std::floor(y0)), 0, k - 1);
    const double inf = std::numeric_limits<double>::infinity();
    const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    double nextX = dx != 0 ? (si + (dx > 0) - x0) / dx : inf;
    double nextY = dy != 0 ? (sj + (dy > 0) - y0) / dy : inf;
    const double deltaX = dx != 0 ? std::abs(1 / dx) : inf, deltaY = dy != 0 ? std::abs(1 / dy) : inf;
    double t = 0;
    for (int steps = 2 * k + 2; steps > 0; --steps) {
        const double tOut = std::min({nextX, nextY, 1.0});
        const HalfPlane &h = cell[size_t(sj) * k + si];
        // Linear along the segment: the ends of its piece in this sub-cell decide.
        if (h.contains(x0 + t * dx - si, y0 + t * dy - sj) ||
            h.contains(x0 + tOut * dx - si, y0 + tOut * dy - sj))
            return true;
        if (tOut >= 1) return false;
        if (nextX < nextY) {
            si += stepX;
            t = nextX;
            nextX += deltaX;
        } else {
            sj += stepY;
            t = nextY;
            nextY += deltaY;
        }
        if (si < 0 || sj < 0 || si >= k || sj >= k) return false;
    }
    return false;
}

}  // namespace dlls
