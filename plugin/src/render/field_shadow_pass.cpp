#include "render/field_shadow_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "render/footprint.h"

namespace dlls {
namespace {

// -log transmittance in integer units of 2^-40; below e^-40 an object counts as opaque.
constexpr double kLogUnit = 1099511627776.0;
constexpr double kOpaqueLog = 40;

// What one occluder does to a ray in this pass.
struct RunOfOccluder {
    double near = 0, far = 0;  // its heights' run along the line: min and max of z D
    double middle = 0;         // the run's middle
    int64_t log = 0;           // quantized -log transmittance (partial occluders)
    bool opaque = false, casts = false;
    bool shortRun = false;  // shorter than a cell: the cell nearest its middle
};

constexpr int kBundle = 32;  // lines walked side by side

// One line of a bundle: its receivers, difference arrays, the run of cells being gathered and
// the other occluders' samples met.
struct LineWalk {
    int k = 0, from = 1, to = 0;       // the line, and the cells it walks
    std::vector<double> pos;           // its receivers: position along it
    std::vector<uint32_t> receivers;  // and pixel index
    std::vector<int32_t> opaque;       // counts of opaque cover (difference array)
    std::vector<int64_t> partial;      // sums of quantized -log transmittance (likewise)
    uint32_t runObject = 0;
    int runLo = 0, runHi = 0;
    bool any = false;
    std::vector<std::pair<int, uint32_t>> others;  // (cell, occluder), in walk order
};

// Per thread: a bundle's lines, and each object's coverage so far on the line being finished.
struct LineScratch {
    std::vector<LineWalk> bundle;
    std::vector<uint64_t> line;  // per occluder: the last line it touched
    std::vector<int32_t> edge;   // per occluder: where its coverage on that line ends (begins)
    uint64_t lines = 0;
};

}  // namespace

PixelGrid fieldGridFor(const OccluderSet &set, const PixelGrid &grid) {
    return {{0, 0}, std::min(set.maskScale(), 2 * grid.scale)};
}

TileWindow fieldBoxFor(const OccluderSet &set, const PixelGrid &fieldGrid, const PixelGrid &grid,
                       const TileWindow &region, const std::vector<Vector2> &slopes) {
    const TileWindow none{0, 0, 0, 0};
    if (set.empty() || region.x0 >= region.x1 || region.y0 >= region.y1) return none;
    double top = 0, bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
    for (const Occluder &o : set.occluders()) {
        top = std::max(top, o.top);
        const Rect &b = o.mask->bounds();
        bx0 = std::min(bx0, b.x);
        by0 = std::min(by0, b.y);
        bx1 = std::max(bx1, b.x + b.width);
        by1 = std::max(by1, b.y + b.height);
    }
    const Point2 p0 = grid.canvasFromPixel(region.x0, region.y0);
    const Point2 p1 = grid.canvasFromPixel(region.x1, region.y1);
    double x0 = p0.x, y0 = p0.y, x1 = p1.x, y1 = p1.y;
    for (const Vector2 &s : slopes) {
        x0 = std::min(x0, p0.x + top * s.x);
        y0 = std::min(y0, p0.y + top * s.y);
        x1 = std::max(x1, p1.x + top * s.x);
        y1 = std::max(y1, p1.y + top * s.y);
    }
    x0 = std::max(x0, bx0), y0 = std::max(y0, by0), x1 = std::min(x1, bx1), y1 = std::min(y1, by1);
    if (!(x0 < x1 && y0 < y1)) return none;
    const TileWindow box = pixelsCovering({x0, y0, x1 - x0, y1 - y0}, fieldGrid,
                                          {-1000000000, -1000000000, 1000000000, 1000000000});
    // Two cells more: a digital line strays half a cell, and a run's end rounds.
    return {box.x0 - 2, box.y0 - 2, box.x1 + 2, box.y1 + 2};
}

void fieldShadowPass(const OccluderField &field, const PixelGrid &fieldGrid,
                     const OccluderSet &set, const PixelGrid &grid, const TileWindow &region,
                     const ParallelPassRays &rays, int threads, FieldPassBuffers &buffers,
                     float *v) {
    const int width = region.x1 - region.x0, height = region.y1 - region.y0;
    if (width <= 0 || height <= 0) return;
    const size_t pixels = size_t(width) * size_t(height);
    std::fill(v, v + pixels, 1.0f);
    const TileWindow &box = field.box();
    if (box.x0 >= box.x1 || box.y0 >= box.y1) return;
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

    std::vector<RunOfOccluder> runs(occluders.size());
    double reach = 0;
    for (size_t o = 0; o < occluders.size(); ++o) {
        const Occluder &oc = occluders[o];
        RunOfOccluder &r = runs[o];
        const double bottom = std::max(oc.bottom, 0.0), top = oc.top;
        if (!(top > 0) || oc.transmittance >= 1) continue;
        const double log = oc.transmittance > 0 ? -std::log(oc.transmittance) : kOpaqueLog + 1;
        r.opaque = log > kOpaqueLog;
        r.log = r.opaque ? 0 : std::llround(log * kLogUnit);
        if (!r.opaque && r.log == 0) continue;  // (transmits all but 2^-40)
        r.casts = true;
        r.near = std::min(bottom * d, top * d);
        r.far = std::max(bottom * d, top * d);
        r.middle = 0.5 * (bottom + top) * d;
        r.shortRun = r.far - r.near < 1;
        reach = std::max({reach, std::abs(r.near), std::abs(r.far)});
    }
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
    for (int u = ra0; u < ra1; ++u) majorAt[size_t(u - ra0)] = (originA + (u + oa) / grid.scale) * fs;
    for (int u = rb0; u < rb1; ++u) minorAt[size_t(u - rb0)] = (originB + (u + ob) / grid.scale) * fs;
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
            if (s.line.size() < occluders.size()) {
                s.line.assign(occluders.size(), 0);
                s.edge.assign(occluders.size(), 0);
            }
            const int lines = t.y1 - t.y0;
            if (s.bundle.size() < size_t(lines)) s.bundle.resize(size_t(lines));
            for (int l = 0; l < lines; ++l) {
                LineWalk &w = s.bundle[size_t(l)];
                w.k = t.y0 + l;
                w.pos.clear();
                w.receivers.clear();
                w.others.clear();
                w.runObject = OccluderField::kNone;
                w.any = false;
            }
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
                const int n = int(w.pos.size());
                if (n == 0) {
                    w.from = 1, w.to = 0;
                    continue;
                }
                w.opaque.assign(size_t(n) + 1, 0);
                w.partial.assign(size_t(n) + 1, 0);
                // The field's cells from the receivers toward the light, to the tallest reach.
                const int first = floorToInt(w.pos.front()), last = floorToInt(w.pos.back());
                w.from = std::max(fa0, forward ? first - 2 : first - reachCells);
                w.to = std::min(fa1 - 1, forward ? last + reachCells : last + 2);
                walkFrom = std::min(walkFrom, w.from);
                walkTo = std::max(walkTo, w.to);
            }
            // Receivers of w with position in [lo, hi] (closed) or [lo, hi) (open).
            auto range = [](const LineWalk &w, double lo, double hi, bool open, int &r0, int &r1) {
                r0 = int(std::lower_bound(w.pos.begin(), w.pos.end(), lo) - w.pos.begin());
                r1 = int((open ? std::lower_bound(w.pos.begin(), w.pos.end(), hi)
                               : std::upper_bound(w.pos.begin(), w.pos.end(), hi)) -
                         w.pos.begin()) -
                     1;
            };
            // The receivers occluder o's cells [lo, hi] (one cell, or a run of them) hide.
            auto hidden = [&](const LineWalk &w, const RunOfOccluder &r, int lo, int hi, int &r0,
                              int &r1) {
                if (r.shortRun)
                    range(w, lo - r.middle, hi + 1 - r.middle, true, r0, r1);
                else
                    range(w, lo + 0.5 - r.far, hi + 0.5 - r.near, false, r0, r1);
            };
            // Consecutive cells of one opaque resting object hide one interval together: cast
            // once per such run rather than once per cell.
            auto flush = [&](LineWalk &w) {
                if (w.runObject == OccluderField::kNone) return;
                const RunOfOccluder &r = runs[w.runObject];
                w.runObject = OccluderField::kNone;
                if (!r.casts) return;
                int r0, r1;
                hidden(w, r, w.runLo, w.runHi, r0, r1);
                if (r0 > r1) return;
                w.any = true;
                ++w.opaque[size_t(r0)];
                --w.opaque[size_t(r1) + 1];
            };
            const bool anyOthers = field.hasOthers();
            for (int step = 0; step <= walkTo - walkFrom; ++step) {
                const int cell = forward ? walkFrom + step : walkTo - step;
                const int offset = shift[size_t(cell - fa0)];
                for (int l = 0; l < lines; ++l) {
                    LineWalk &w = s.bundle[size_t(l)];
                    if (cell < w.from || cell > w.to) continue;
                    const int b = w.k + offset;
                    if (b < fb0 || b >= fb1) {
                        flush(w);
                        continue;
                    }
                    const int i = xMajor ? cell : b, j = xMajor ? b : cell;
                    const uint32_t tallest = field.tallestOpaque(i, j);
                    if (tallest != w.runObject || tallest == OccluderField::kNone) {
                        flush(w);
                        w.runObject = tallest;
                        w.runLo = w.runHi = cell;
                    } else {
                        w.runLo = std::min(w.runLo, cell);
                        w.runHi = std::max(w.runHi, cell);
                    }
                    if (anyOthers)
                        for (const uint32_t o : field.others(i, j)) w.others.push_back({cell, o});
                }
            }
            for (int l = 0; l < lines; ++l) {
                LineWalk &w = s.bundle[size_t(l)];
                const int n = int(w.pos.size());
                if (n == 0) continue;
                flush(w);
                // The other occluders' samples, in walk order, one line at a time: each object
                // once per ray (walked toward the light, its intervals move one way).
                const uint64_t line = ++s.lines;
                for (const auto &[cell, o] : w.others) {
                    const RunOfOccluder &r = runs[o];
                    if (!r.casts) continue;
                    int r0, r1;
                    hidden(w, r, cell, cell, r0, r1);
                    if (r0 > r1) continue;
                    w.any = true;
                    if (r.opaque) {
                        ++w.opaque[size_t(r0)];
                        --w.opaque[size_t(r1) + 1];
                        continue;
                    }
                    if (s.line[o] != line) {
                        s.line[o] = line;
                        s.edge[o] = forward ? r1 + 1 : r0;
                    } else if (forward) {
                        r0 = std::max(r0, s.edge[o]);
                        if (r0 > r1) continue;
                        s.edge[o] = std::max(s.edge[o], r1 + 1);
                    } else {
                        r1 = std::min(r1, s.edge[o] - 1);
                        if (r0 > r1) continue;
                        s.edge[o] = std::min(s.edge[o], r0);
                    }
                    w.partial[size_t(r0)] += r.log;
                    w.partial[size_t(r1) + 1] -= r.log;
                }
                if (!w.any) continue;
                int32_t covered = 0;
                int64_t log = 0;
                for (int r = 0; r < n; ++r) {
                    covered += w.opaque[size_t(r)];
                    log += w.partial[size_t(r)];
                    if (covered == 0 && log == 0) continue;
                    v[w.receivers[size_t(r)]] =
                        covered > 0 ? 0.0f : float(std::exp(-double(log) / kLogUnit));
                }
            }
        },
        nullptr);
}

}  // namespace dlls
