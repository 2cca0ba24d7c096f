// The converging case of the field passes (render/shadows/field_shadow_pass.h): rays of one emitter
// point at finite height, walked along digital lines through the canvas point below it.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/shadows/field_lines.h"
#include "render/shadows/field_shadow_pass.h"

namespace dlls {

using namespace field_lines;

namespace {

// The faces around c: +x, -x (major axis x), +y, -y (major axis y).
constexpr int kFaces = 4;

}  // namespace

void radialFieldPass(const OccluderField &field, const PixelGrid &fieldGrid, const OccluderSet &set,
                     const PixelGrid &grid, const TileWindow &region, const PassRays &rays,
                     int threads, FieldPassBuffers &buffers, float *v) {
    // (fieldShadowPass has set v to 1 and seen the region and the field's box non-empty.)
    const int width = region.x1 - region.x0;
    const size_t pixels = size_t(width) * size_t(region.y1 - region.y0);
    const TileWindow &box = field.box();
    const double fs = fieldGrid.scale, a = rays.convergence;
    // c in field units (the rays' slope is zero there).
    const double cx = rays.slope.x / a * fs, cy = rays.slope.y / a * fs;
    const std::vector<RunOfOccluder> runs = runsOf(set, 0, a);
    double nearest = 1;  // the smallest 1 - top a: how close to c a sample can hide a receiver
    for (size_t o = 0; o < runs.size(); ++o)
        if (runs[o].casts) nearest = std::min(nearest, 1 / runs[o].high);

    // Lines 1/T apart in ratio, T the farthest a shadowed receiver can be from c (the objects'
    // farthest corner, over the nearest a sample hides a receiver): within half a cell of each
    // other wherever a shadow can fall, and the same lines whatever the region.
    const Rect &e = set.extent();
    double reach = 1;
    for (const double x : {e.x, e.x + e.width})
        for (const double y : {e.y, e.y + e.height})
            reach = std::max({reach, std::abs(x * fs - cx), std::abs(y * fs - cy)});
    reach /= nearest;
    // Each receiver's face, its distance t from c along the face's major axis and its ratio u
    // = minor / major offset.
    std::vector<uint8_t> &face = buffers.face;
    std::vector<double> &distance = buffers.distance;
    std::vector<int32_t> &line = buffers.line;
    face.resize(pixels);
    distance.resize(pixels);
    line.resize(pixels);
    std::vector<double> &ratio = buffers.ratio;
    ratio.resize(pixels);
    for (int j = region.y0; j < region.y1; ++j)
        for (int i = region.x0; i < region.x1; ++i) {
            const size_t q = size_t(j - region.y0) * size_t(width) + size_t(i - region.x0);
            const Point2 p = grid.canvasFromPixel(i + rays.ox, j + rays.oy);
            const double dx = p.x * fs - cx, dy = p.y * fs - cy;
            const bool xMajor = std::abs(dx) >= std::abs(dy);
            const double major = xMajor ? dx : dy, minor = xMajor ? dy : dx;
            const int f = (xMajor ? 0 : 2) + (major < 0);
            const double t = std::abs(major);
            face[q] = t > 1e-9 ? uint8_t(f) : uint8_t(kFaces);  // (at c: lit)
            distance[q] = t;
            ratio[q] = t > 1e-9 ? minor / t : 0;
        }
    int kMin[kFaces], kMax[kFaces];
    std::fill(kMin, kMin + kFaces, INT32_MAX);
    std::fill(kMax, kMax + kFaces, INT32_MIN);
    for (size_t q = 0; q < pixels; ++q) {
        if (face[q] == kFaces) continue;
        const int f = face[q];
        line[q] = floorToInt(ratio[q] * reach + 0.5);
        kMin[f] = std::min(kMin[f], line[q]);
        kMax[f] = std::max(kMax[f], line[q]);
    }
    // The receivers by face and line, each line's in order of distance: visited per face along
    // its major axis outward from c.
    size_t firstLine[kFaces + 1] = {0, 0, 0, 0, 0};
    for (int f = 0; f < kFaces; ++f)
        firstLine[f + 1] = firstLine[f] + (kMin[f] <= kMax[f] ? size_t(kMax[f] - kMin[f] + 1) : 0);
    std::vector<uint32_t> &lineStart = buffers.lineStart;
    lineStart.assign(firstLine[kFaces] + 1, 0);
    auto slotOf = [&](size_t q) { return firstLine[face[q]] + size_t(line[q] - kMin[face[q]]); };
    for (size_t q = 0; q < pixels; ++q)
        if (face[q] != kFaces) ++lineStart[slotOf(q) + 1];
    for (size_t k = 1; k < lineStart.size(); ++k) lineStart[k] += lineStart[k - 1];
    std::vector<uint32_t> &order = buffers.order;
    order.resize(lineStart.back());
    {
        std::vector<uint32_t> cursor(lineStart.begin(), lineStart.end() - 1);
        for (int f = 0; f < kFaces; ++f) {
            const bool xMajor = f < 2, outward = f % 2 == 0;
            const int outer0 = xMajor ? region.x0 : region.y0,
                      outer1 = xMajor ? region.x1 : region.y1;
            const int inner0 = xMajor ? region.y0 : region.x0,
                      inner1 = xMajor ? region.y1 : region.x1;
            for (int step = 0; step < outer1 - outer0; ++step) {
                const int u = outward ? outer0 + step : outer1 - 1 - step;
                for (int w = inner0; w < inner1; ++w) {
                    const int i = xMajor ? u : w, j = xMajor ? w : u;
                    const size_t q = size_t(j - region.y0) * size_t(width) + size_t(i - region.x0);
                    if (face[q] == f) order[cursor[slotOf(q)]++] = uint32_t(q);
                }
            }
        }
    }

    for (int f = 0; f < kFaces; ++f) {
        if (kMin[f] > kMax[f]) continue;
        const bool xMajor = f < 2;
        const int dir = f % 2 == 0 ? 1 : -1;  // the major axis outward from c
        const double cMajor = xMajor ? cx : cy, cMinor = xMajor ? cy : cx;
        const int fa0 = xMajor ? box.x0 : box.y0, fa1 = xMajor ? box.x1 : box.y1;
        const int fb0 = xMajor ? box.y0 : box.x0, fb1 = xMajor ? box.y1 : box.x1;
        const double spacing = 1 / reach;  // between lines' ratios
        parallelTiles(
            {0, kMin[f], 1, kMax[f] + 1}, kBundle, threads,
            [&](const TileWindow &t) {
                thread_local LineScratch scratch;
                LineScratch &s = scratch;
                const int lines = t.y1 - t.y0;
                prepare(s, runs.size(), lines);
                // The bundle's cells, outward from c: step n is the major index index0 + dir n,
                // its centre at distance t0 + n.
                double tFrom = 1e300, tTo = -1e300;
                for (int l = 0; l < lines; ++l) {
                    LineWalk &w = s.bundle[size_t(l)];
                    w.clear(t.y0 + l);
                    const size_t slot = firstLine[f] + size_t(w.k - kMin[f]);
                    for (uint32_t r = lineStart[slot]; r < lineStart[slot + 1]; ++r) {
                        w.receivers.push_back(order[r]);
                        w.pos.push_back(distance[order[r]]);
                    }
                    if (w.pos.empty()) continue;
                    startLine(w);
                    tFrom = std::min(tFrom, w.pos.front() * nearest - 2);
                    tTo = std::max(tTo, w.pos.back() + 2);
                }
                if (tFrom > tTo) return;
                // Major index of the cell whose centre is at distance t: c + dir t - 1/2.
                auto indexAt = [&](double d) { return floorToInt(cMajor + dir * d); };
                const int index0 = indexAt(std::max(tFrom, 0.0)), end = indexAt(tTo);
                const int steps = dir > 0 ? end - index0 : index0 - end;
                const double t0 = dir * (index0 + 0.5 - cMajor);
                for (int l = 0; l < lines; ++l) {
                    LineWalk &w = s.bundle[size_t(l)];
                    if (w.pos.empty()) continue;
                    w.from = int(std::floor(w.pos.front() * nearest - 2 - t0));
                    w.to = int(std::ceil(w.pos.back() + 2 - t0));
                }
                // Cells [lo, hi] (steps) of occluder r hide the receivers whose run [t (1 - top
                // a), t (1 - bottom a)] meets the cells' span [t_lo - 1/2, t_hi + 1/2).
                auto hidden = [&](const LineWalk &w, const RunOfOccluder &r, int lo, int hi,
                                  int &r0, int &r1) {
                    w.range((t0 + lo - 0.5) * r.low, (t0 + hi + 0.5) * r.high, true, r0, r1);
                };
                const bool anyOthers = field.hasOthers();
                for (int step = 0; step <= steps; ++step) {
                    const int index = index0 + dir * step;
                    if (index < fa0 || index >= fa1) {
                        for (int l = 0; l < lines; ++l) flushRun(s.bundle[size_t(l)], runs, hidden);
                        continue;
                    }
                    const double tc = t0 + step;
                    for (int l = 0; l < lines; ++l) {
                        LineWalk &w = s.bundle[size_t(l)];
                        if (step < w.from || step > w.to) continue;
                        const int b = floorToInt(cMinor + w.k * spacing * tc);
                        visitCell(w, runs, field, tc > 0 && b >= fb0 && b < fb1, xMajor ? index : b,
                                  xMajor ? b : index, step, anyOthers, hidden);
                    }
                }
                for (int l = 0; l < lines; ++l)
                    finishLine(s.bundle[size_t(l)], runs, s, true, hidden, v);
            },
            nullptr);
    }
    // A ray starts at its receiver: one inside a resting opaque object's cell is hidden, whether
    // or not that cell lies on its digital line (receivers fall anywhere across the lines through
    // c; on parallel lines they sit at the same place in every cell).
    for (int j = region.y0; j < region.y1; ++j)
        for (int i = region.x0; i < region.x1; ++i) {
            const Point2 p = grid.canvasFromPixel(i + rays.ox, j + rays.oy);
            const int ci = floorToInt(p.x * fs), cj = floorToInt(p.y * fs);
            if (!field.contains(ci, cj)) continue;
            const uint32_t o = field.tallestOpaque(ci, cj);
            float &vp = v[size_t(j - region.y0) * size_t(width) + size_t(i - region.x0)];
            if (o != OccluderField::kNone && runs[o].casts) vp = 0;
            // (A profiled opaque object resting there hides it as well.)
            const std::span<const float> tops = field.otherTops(ci, cj);
            const std::span<const uint32_t> others = field.others(ci, cj);
            for (size_t k = 0; k < tops.size(); ++k) {
                const RunOfOccluder &r = runs[others[k]];
                if (!std::isnan(tops[k]) && r.opaque && r.bottom <= 0 && r.atTop(tops[k]).casts)
                    vp = 0;
            }
        }
}

}  // namespace dlls
