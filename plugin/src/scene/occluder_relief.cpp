// Occluder::reliefHits: a ray piece against a shaped top's solid (scene/relief.h): a plane's
// exactly, a bevel's or dome's by marching its height field.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "scene/occluders.h"

namespace dlls {

bool Occluder::reliefHits(Point2 a, Point2 b, double za, double zb, double skip) const {
    // Steps of one cell along the piece inside the mask's bounds (the field is bilinear
    // between cell centres).
    const Rect &r = mask->bounds();
    const Vector2 d = b - a;
    double t0 = 0, t1 = 1;
    for (const auto &[o, dd, lo, hi] :
         {std::tuple{a.x, d.x, r.x, r.x + r.width}, std::tuple{a.y, d.y, r.y, r.y + r.height}}) {
        if (dd == 0) {
            if (o < lo || o > hi) return false;
            continue;
        }
        const double tA = (lo - o) / dd, tB = (hi - o) / dd;
        t0 = std::max(t0, std::min(tA, tB));
        t1 = std::min(t1, std::max(tA, tB));
    }
    if (!(t0 <= t1)) return false;
    if (relief->plane()) {
        // Exact: the top and the ray are both linear in t. The solid is where the ray is
        // below the top (z - base <= lin) and the top above its base (lin > 0); the piece of
        // a -> b where both hold meets the solid where it meets the mask.
        const double base = relief->bottom();
        const double l0 = relief->planeAt(a), l1 = relief->planeAt(b);
        auto keep = [&](double v0, double v1, bool strict) {  // where v0 + t (v1 - v0) >= 0
            const double dv = v1 - v0;
            if (dv == 0) return strict ? v0 > 0 : v0 >= 0;
            const double t = -v0 / dv;
            if (dv > 0)
                t0 = std::max(t0, t);
            else
                t1 = std::min(t1, t);
            return t0 <= t1;
        };
        if (!keep(l0 - (za - base), l1 - (zb - base), false) || !keep(l0, l1, true)) return false;
        // (A receiver on the plane ignores the start of its own ray.)
        const double length = std::hypot(d.x, d.y);
        if (length > 0) t0 = std::max(t0, skip / length);
        return t0 <= t1 && mask->segmentHits(a + d * t0, a + d * t1);
    }
    const double length = std::hypot(d.x, d.y);
    const double step = relief->cellSize();
    const int steps = int(std::min(std::ceil((t1 - t0) * length / step), 65536.0));
    for (int k = 0; k <= steps; ++k) {
        // (A vertical ray is one point: tested at its lowest height.)
        const double t = steps ? t0 + (t1 - t0) * k / steps : t0;
        if (t * length < skip) continue;
        const Point2 x = a + d * t;
        const double z = za + (zb - za) * t;
        // (Where a plane's top meets its bottom there is no solid.)
        const double surface = relief->heightAt(x);
        if (z <= surface && surface > bottom && mask->inside(x)) return true;
    }
    return false;
}

}  // namespace dlls
