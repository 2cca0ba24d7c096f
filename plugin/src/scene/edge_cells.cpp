#include "scene/edge_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/packed_edge_cells.h"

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

HalfPlane CoverageRaster::line(int x, int y) const {
    constexpr double r2 = 1.4142135623730951;
    const double alpha = at(x, y);
    if (alpha <= 0 || alpha >= 1) return alpha > 0 ? kFullSubcell : kEmptySubcell;
    const double gx = at(x + 1, y - 1) + r2 * at(x + 1, y) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                      r2 * at(x - 1, y) - at(x - 1, y + 1);
    const double gy = at(x - 1, y + 1) + r2 * at(x, y + 1) + at(x + 1, y + 1) - at(x - 1, y - 1) -
                      r2 * at(x, y - 1) - at(x + 1, y - 1);
    return halfPlaneFromCoverage(alpha, gx, gy);
}

namespace {

struct Vertex {
    double x, y;
};

// The part of a convex polygon inside half-plane h.
int clipToHalfPlane(const Vertex *in, int n, const HalfPlane &h, Vertex *out) {
    int m = 0;
    for (int i = 0; i < n; ++i) {
        const Vertex p = in[i], q = in[(i + 1) % n];
        const double fp = h.nx * p.x + h.ny * p.y - h.d, fq = h.nx * q.x + h.ny * q.y - h.d;
        if (fp <= 0) out[m++] = p;
        if ((fp <= 0) != (fq <= 0)) {
            const double t = fp / (fp - fq);
            out[m++] = {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
        }
    }
    return m;
}

double polygonArea(const Vertex *v, int n) {
    double a = 0;
    for (int i = 0; i < n; ++i) a += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
    return 0.5 * std::abs(a);
}

double areaOfBoth(const HalfPlane &a, const HalfPlane *b, double dx, double dy) {
    Vertex square[4] = {{dx, dy}, {dx + 1, dy}, {dx + 1, dy + 1}, {dx, dy + 1}};
    Vertex one[8], two[12];
    const int n = clipToHalfPlane(square, 4, a, one);
    if (!b) return polygonArea(one, n);
    return polygonArea(two, clipToHalfPlane(one, n, *b, two));
}

// h, given in the coordinates of the sub-cell at offset (i, j), in those of the sub-cell at 0.
HalfPlane shifted(const HalfPlane &h, int i, int j) {
    return {h.nx, h.ny, h.d + h.nx * float(i) + h.ny * float(j)};
}

}  // namespace

double areaInSquare(const SubcellShape &shape, double dx, double dy) {
    switch (shape.mode) {
        case SubcellShape::kBoth:
            return areaOfBoth(shape.a, &shape.b, dx, dy);
        case SubcellShape::kEither:
            return areaOfBoth(shape.a, nullptr, dx, dy) + areaOfBoth(shape.b, nullptr, dx, dy) -
                   areaOfBoth(shape.a, &shape.b, dx, dy);
        default:
            return areaOfBoth(shape.a, nullptr, dx, dy);
    }
}

double CoverageRaster::residual(const SubcellShape &shape, int x, int y) const {
    double r = 0;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            const double e = areaInSquare(shape, i, j) - at(x + i, y + j);
            r += e * e;
        }
    return r;
}

SubcellShape CoverageRaster::fit(int x, int y) const {
    // Squared 3 x 3 coverage error below which one line explains a sub-cell (a straight edge's
    // fit leaves a few 1e-3, a corner ~1), and the cleanliness asked of a line carried over.
    constexpr double kExplained = 0.01, kClean = 0.01;
    const SubcellShape single{line(x, y), {}, SubcellShape::kOne};
    const double alpha = at(x, y);
    if (alpha <= 0 || alpha >= 1) return single;
    const double own = residual(single, x, y);
    if (own < kExplained) return single;
    // Lines of clean partial sub-cells within two steps, in this sub-cell's coordinates.
    struct Candidate {
        HalfPlane h;
        double residual;
    };
    Candidate candidates[24];
    int count = 0;
    for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) {
            if ((i == 0 && j == 0) || !(at(x + i, y + j) > 0 && at(x + i, y + j) < 1)) continue;
            const SubcellShape other{line(x + i, y + j), {}, SubcellShape::kOne};
            const double r = residual(other, x + i, y + j);
            if (r < kClean) candidates[count++] = {shifted(other.a, i, j), r};
        }
    // The cleanest six, then the best pair and mode.
    std::sort(candidates, candidates + count,
              [](const Candidate &p, const Candidate &q) { return p.residual < q.residual; });
    count = std::min(count, 6);
    SubcellShape best = single;
    double bestResidual = own;
    for (int p = 0; p < count; ++p)
        for (int q = p + 1; q < count; ++q) {
            const HalfPlane &a = candidates[p].h, &b = candidates[q].h;
            if (std::abs(a.nx * b.ny - a.ny * b.nx) < 0.2) continue;  // one edge, not two
            for (const auto mode : {SubcellShape::kBoth, SubcellShape::kEither}) {
                const SubcellShape shape{a, b, mode};
                const double r = residual(shape, x, y);
                if (r < bestResidual) {
                    best = shape;
                    bestResidual = r;
                }
            }
        }
    return bestResidual < 0.5 * own ? best : single;
}

namespace {

// The parameters t in [lo, hi] of the segment p + t (q - p), t in [0, 1], inside h (linear
// in t, so an interval).
bool insideInterval(const HalfPlane &h, double px, double py, double qx, double qy, double &lo,
                    double &hi) {
    const double f0 = h.nx * px + h.ny * py - h.d, f1 = h.nx * qx + h.ny * qy - h.d;
    if (f0 <= 0 && f1 <= 0) return true;
    if (f0 > 0 && f1 > 0) return false;
    const double t = f0 / (f0 - f1);
    if (f0 <= 0)
        hi = std::min(hi, t);
    else
        lo = std::max(lo, t);
    return lo <= hi;
}

// Whether the segment (px, py) -> (qx, qy), inside one sub-cell, meets `shape`.
bool pieceMeets(const SubcellShape &shape, double px, double py, double qx, double qy) {
    auto meets = [&](const HalfPlane &h) { return h.contains(px, py) || h.contains(qx, qy); };
    if (shape.mode == SubcellShape::kBoth) {
        double lo = 0, hi = 1;
        return insideInterval(shape.a, px, py, qx, qy, lo, hi) &&
               insideInterval(shape.b, px, py, qx, qy, lo, hi);
    }
    return meets(shape.a) || (shape.mode == SubcellShape::kEither && meets(shape.b));
}

}  // namespace

bool segmentMeetsEdgeCell(const EdgeCellView &cell, const CellRay &ray, int i, int j, double ta,
                          double tb) {
    constexpr int k = kSubcells;
    // In sub-cell units: x(t) = ox + t dx.
    const double ox = (ray.ax - i) * k, oy = (ray.ay - j) * k, dx = ray.dx * k, dy = ray.dy * k;
    int si = std::clamp(int(std::floor(ox + ta * dx)), 0, k - 1);
    int sj = std::clamp(int(std::floor(oy + ta * dy)), 0, k - 1);
    const double inf = std::numeric_limits<double>::infinity();
    const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    const double invX = ray.invDx * (1.0 / k), invY = ray.invDy * (1.0 / k);
    double nextX = dx != 0 ? (si + (dx > 0) - ox) * invX : inf;
    double nextY = dy != 0 ? (sj + (dy > 0) - oy) * invY : inf;
    const double deltaX = dx != 0 ? std::abs(invX) : inf, deltaY = dy != 0 ? std::abs(invY) : inf;
    double t = ta;
    for (int steps = 2 * k + 2; steps > 0; --steps) {
        const double tOut = std::min({nextX, nextY, tb});
        if (pieceMeets(cell[size_t(sj) * k + si], ox + t * dx - si, oy + t * dy - sj,
                       ox + tOut * dx - si, oy + tOut * dy - sj))
            return true;
        if (tOut >= tb) return false;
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
