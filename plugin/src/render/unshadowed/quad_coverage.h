// quad_coverage.h: the area a convex quadrilateral (a rotated texture rectangle) covers of an
// axis-aligned box (a pixel), exact up to rounding: the quad clipped by the box's four sides
// (Sutherland-Hodgman), then the shoelace formula.
#pragma once

#include <array>
#include <cmath>

#include "core/geometry.h"

namespace dlls {

inline double quadBoxOverlap(const std::array<Point2, 4> &quad, double x0, double y0, double x1,
                             double y1) {
    // At most 8 vertices after four clips of a quadrilateral.
    std::array<Point2, 12> a{}, b{};
    int n = 4;
    for (int k = 0; k < 4; ++k) a[size_t(k)] = quad[size_t(k)];
    // side: 0 x >= x0, 1 x <= x1, 2 y >= y0, 3 y <= y1.
    for (int side = 0; side < 4 && n > 0; ++side) {
        auto inside = [&](Point2 p) {
            switch (side) {
                case 0:
                    return p.x >= x0;
                case 1:
                    return p.x <= x1;
                case 2:
                    return p.y >= y0;
                default:
                    return p.y <= y1;
            }
        };
        auto cross = [&](Point2 p, Point2 q) {
            const bool vertical = side < 2;
            const double edge = side == 0 ? x0 : side == 1 ? x1 : side == 2 ? y0 : y1;
            const double t = vertical ? (edge - p.x) / (q.x - p.x) : (edge - p.y) / (q.y - p.y);
            return vertical ? Point2{edge, p.y + t * (q.y - p.y)}
                            : Point2{p.x + t * (q.x - p.x), edge};
        };
        int m = 0;
        for (int k = 0; k < n; ++k) {
            const Point2 p = a[size_t(k)], q = a[size_t((k + 1) % n)];
            const bool pin = inside(p), qin = inside(q);
            if (pin) b[size_t(m++)] = p;
            if (pin != qin) b[size_t(m++)] = cross(p, q);
        }
        a = b;
        n = m;
    }
    double twice = 0;
    for (int k = 0; k < n; ++k) {
        const Point2 p = a[size_t(k)], q = a[size_t((k + 1) % n)];
        twice += p.x * q.y - q.x * p.y;
    }
    return 0.5 * std::abs(twice);
}

}  // namespace dlls
