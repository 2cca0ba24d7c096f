#include "render/shadows/field_shadow_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/base/footprint.h"
#include "render/shadows/field_lines.h"

namespace dlls {

using namespace field_lines;

PixelGrid fieldGridFor(const OccluderSet &set, const PixelGrid &grid) {
    return {{0, 0}, std::min(set.maskScale(), 2 * grid.scale)};
}

TileWindow fieldBoxFor(const OccluderSet &set, const PixelGrid &fieldGrid, const PixelGrid &grid,
                       const TileWindow &region, const std::vector<PassRays> &passes) {
    const TileWindow none{0, 0, 0, 0};
    if (set.empty() || region.x0 >= region.x1 || region.y0 >= region.y1) return none;
    const double top = set.tallestTop();
    const Rect &e = set.extent();
    const double bx0 = e.x, by0 = e.y, bx1 = e.x + e.width, by1 = e.y + e.height;
    const Point2 p0 = grid.canvasFromPixel(region.x0, region.y0);
    const Point2 p1 = grid.canvasFromPixel(region.x1, region.y1);
    double x0 = p0.x, y0 = p0.y, x1 = p1.x, y1 = p1.y;
    for (const PassRays &pass : passes) {
        const Vector2 s = pass.slope;
        if (pass.convergence == 0) {
            x0 = std::min(x0, p0.x + top * s.x);
            y0 = std::min(y0, p0.y + top * s.y);
            x1 = std::max(x1, p1.x + top * s.x);
            y1 = std::max(y1, p1.y + top * s.y);
            continue;
        }
        // Converging on c: the region scaled about c by 1 - top a.
        const Point2 c{s.x / pass.convergence, s.y / pass.convergence};
        const double f = 1 - top * pass.convergence;
        for (const Point2 p : {p0, p1}) {
            const Point2 q = c + (p - c) * f;
            x0 = std::min(x0, q.x);
            y0 = std::min(y0, q.y);
            x1 = std::max(x1, q.x);
            y1 = std::max(y1, q.y);
        }
    }
    x0 = std::max(x0, bx0), y0 = std::max(y0, by0), x1 = std::min(x1, bx1), y1 = std::min(y1, by1);
    if (!(x0 < x1 && y0 < y1)) return none;
    const TileWindow box = pixelsCovering({x0, y0, x1 - x0, y1 - y0}, fieldGrid,
                                          {-1000000000, -1000000000, 1000000000, 1000000000});
    // Two cells more: a digital line strays half a cell, and a run's end rounds.
    return {box.x0 - 2, box.y0 - 2, box.x1 + 2, box.y1 + 2};
}

void fieldShadowPass(const OccluderField &field, const PixelGrid &fieldGrid, const OccluderSet &set,
                     const PixelGrid &grid, const TileWindow &region, const PassRays &rays,
                     int threads, FieldPassBuffers &buffers, float *v) {
    const int width = region.x1 - region.x0, height = region.y1 - region.y0;
    if (width <= 0 || height <= 0) return;
    std::fill(v, v + size_t(width) * size_t(height), 1.0f);
    const TileWindow &box = field.box();
    if (box.x0 >= box.x1 || box.y0 >= box.y1) return;
    if (rays.convergence > 0) {
        radialFieldPass(field, fieldGrid, set, grid, region, rays, threads, buffers, v);
        return;
    }
    const std::vector<Occluder> &occluders = set.occluders();
    // Major axis a, minor axis b (field cells): the line moves at most one b per a.
    const double fs = fieldGrid.scale;
    const double sx = rays.slope.x * fs, sy = rays.slope.y * fs;
    const bool xMajor = std::abs(sx) >= std::abs(sy);
    const double d = xMajor ? sx : sy;  // a per unit height
    const double rho = d != 0 ? (xMajor ? sy : sx) / d : 0;
    const bool forward = d >= 0;  // the light lies toward +a
    const int fa0 = xMajor ? box.x0 : box.y0, fa1 = xMajor ? box.x1 : box.y1;
    const int fb0 = xMajor ? box.y0 : box.x0, fb1 = xMajor ? box.y1 : box.x1;

    const std::vector<RunOfOccluder> runs = runsOf(set, d, 0);
    double reach = 0;
    for (const RunOfOccluder &r : runs)
        if (r.casts) reach = std::max({reach, std::abs(r.near), std::abs(r.far)});
    const int reachCells = int(std::min(std::ceil(reach), 5e8)) + 2;

    // The receivers: pixel (i, j) sits at field coordinates (A, B), A from its major-axis index
    // alone and B from its minor one, on line k = floor(B - rho A). Along a line, A grows with
    // the major index, and each major index holds the minor indices whose B falls in
    // [k + rho A, k + 1 + rho A): lines enumerate their receivers in order, without sorting.
    const int ra0 = xMajor ? region.x0 : region.y0, ra1 = xMajor ? region.x1 : region.y1;
    const int rb0 = xMajor ? region.y0 : region.x0, rb1 = xMajor ? region.y1 : region.x1;
    std::vector<double> &majorAt = buffers.major, &minorAt = buffers.minor;
    majorAt.resize(size_t(ra1 - ra0));
    minorAt.resize(size_t(rb1 - rb0));
    const double oa = xMajor ? rays.ox : rays.oy, ob = xMajor ? rays.oy : rays.ox;
    const double originA = xMajor ? grid.origin.x : grid.origin.y;
    const double originB = xMajor ? grid.origin.y : grid.origin.x;
    for (int u = ra0; u < ra1; ++u)
        majorAt[size_t(u - ra0)] = (originA + (u + oa) / grid.scale) * fs;
    for (int u = rb0; u < rb1; ++u)
        minorAt[size_t(u - rb0)] = (originB + (u + ob) / grid.scale) * fs;
    auto lineOf = [&](int a, int b) {
        return floorToInt(minorAt[size_t(b - rb0)] - rho * majorAt[size_t(a - ra0)]);
    };
    int kMin = INT32_MAX, kMax = INT32_MIN;
    for (const int a : {ra0, ra1 - 1})
        for (const int b : {rb0, rb1 - 1}) {
            kMin = std::min(kMin, lineOf(a, b));
            kMax = std::max(kMax, lineOf(a, b));
        }
    const double minorStep = (minorAt.size() > 1 ? minorAt[1] - minorAt[0] : fs / grid.scale);
    const double majorStep = (majorAt.size() > 1 ? majorAt[1] - majorAt[0] : fs / grid.scale);
    // The major indices whose minor range can hold receivers of line k (a superset).
    auto majorRange = [&](int k, int &a0, int &a1) {
        a0 = ra0;
        a1 = ra1 - 1;
        if (rho == 0) return;
        // rho A in [B_first - k - 1, B_last - k], with a cell of slack each way.
        const double lo = (minorAt.front() - k - 2) / rho, hi = (minorAt.back() - k + 1) / rho;
        const double aLo = std::min(lo, hi), aHi = std::max(lo, hi);
        a0 = std::max(ra0, ra0 + floorToInt((aLo - majorAt.front()) / majorStep) - 1);
        a1 = std::min(ra1 - 1, ra0 + ceilToInt((aHi - majorAt.front()) / majorStep) + 1);
    };

    // Line k holds cell (a, k + shift[a - fa0]) (the digital line's offset at each a).
    std::vector<int32_t> &shift = buffers.shift;
    shift.resize(size_t(fa1 - fa0));
    for (int a = fa0; a < fa1; ++a) shift[size_t(a - fa0)] = floorToInt(0.5 + rho * (a + 0.5));

    // Lines go in bundles of kBundle neighbours walked side by side, cell column by cell
    // column: their cells share cache lines of the field (one line alone would touch a new
    // cache line at nearly every step).
    parallelTiles(
        {0, kMin, 1, kMax + 1}, kBundle, threads,
        [&](const TileWindow &t) {
            thread_local LineScratch scratch;
            LineScratch &s = scratch;
            const int lines = t.y1 - t.y0;
            prepare(s, occluders.size(), lines);
            for (int l = 0; l < lines; ++l) s.bundle[size_t(l)].clear(t.y0 + l);
            // The bundle's receivers, major index by major index (so each line's come in order
            // along it): the minor indices whose line falls in the bundle.
            int a0, a1, c0, c1;
            majorRange(t.y0, a0, a1);
            majorRange(t.y1 - 1, c0, c1);
            a0 = std::min(a0, c0), a1 = std::max(a1, c1);
            for (int a = a0; a <= a1; ++a) {
                const double at = rho * majorAt[size_t(a - ra0)] - minorAt[0];
                const int b0 = std::max(rb0, rb0 + floorToInt((t.y0 + at) / minorStep) - 1);
                const int b1 = std::min(rb1 - 1, rb0 + floorToInt((t.y1 + at) / minorStep) + 1);
                for (int b = b0; b <= b1; ++b) {
                    const int k = lineOf(a, b);
                    if (k < t.y0 || k >= t.y1) continue;
                    LineWalk &w = s.bundle[size_t(k - t.y0)];
                    const int i = xMajor ? a : b, j = xMajor ? b : a;
                    w.pos.push_back(majorAt[size_t(a - ra0)]);
                    w.receivers.push_back(
                        uint32_t(size_t(j - region.y0) * size_t(width) + size_t(i - region.x0)));
                }
            }
            int walkFrom = INT32_MAX, walkTo = INT32_MIN;
            for (int l = 0; l < lines; ++l) {
                LineWalk &w = s.bundle[size_t(l)];
                if (w.pos.empty()) continue;
                startLine(w);
                // The field's cells from the receivers toward the light, to the tallest reach.
                const int first = floorToInt(w.pos.front()), last = floorToInt(w.pos.back());
                w.from = std::max(fa0, forward ? first - 2 : first - reachCells);
                w.to = std::min(fa1 - 1, forward ? last + reachCells : last + 2);
                walkFrom = std::min(walkFrom, w.from);
                walkTo = std::max(walkTo, w.to);
            }
            // The receivers occluder r's cells [lo, hi] (one, or a run of them) hide: those whose
            // run [A + near, A + far] meets the cells' span [lo, hi + 1).
            auto hidden = [](const LineWalk &w, const RunOfOccluder &r, int lo, int hi, int &r0,
                             int &r1) { w.range(lo - r.far, hi + 1 - r.near, true, r0, r1); };
            const bool anyOthers = field.hasOthers();
            for (int step = 0; step <= walkTo - walkFrom; ++step) {
                const int cell = forward ? walkFrom + step : walkTo - step;
                const int offset = shift[size_t(cell - fa0)];
                for (int l = 0; l < lines; ++l) {
                    LineWalk &w = s.bundle[size_t(l)];
                    if (cell < w.from || cell > w.to) continue;
                    const int b = w.k + offset;
                    visitCell(w, runs, field, b >= fb0 && b < fb1, xMajor ? cell : b,
                              xMajor ? b : cell, cell, anyOthers, hidden);
                }
            }
            for (int l = 0; l < lines; ++l)
                finishLine(s.bundle[size_t(l)], runs, s, forward, hidden, v);
        },
        nullptr);
}

}  // namespace dlls
