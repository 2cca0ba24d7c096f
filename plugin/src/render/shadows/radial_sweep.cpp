#include "render/shadows/radial_sweep.h"

#include <algorithm>
#include <cmath>

namespace dlls {

namespace {

// A table larger than this is resampled more coarsely (a window far beyond any view).
constexpr double kMaxFaceCells = 1 << 24;

struct Vertex {
    double m, n;  // face coordinates: major (toward the face), minor
};

// Clips a convex polygon to n <= m (side = +1) or -n <= m (side = -1).
std::vector<Vertex> clipToCone(const std::vector<Vertex> &poly, double side) {
    std::vector<Vertex> out;
    const size_t count = poly.size();
    for (size_t i = 0; i < count; ++i) {
        const Vertex &p = poly[i], &q = poly[(i + 1) % count];
        const double dp = p.m - side * p.n, dq = q.m - side * q.n;  // >= 0 inside
        if (dp >= 0) out.push_back(p);
        if ((dp >= 0) != (dq >= 0)) {
            const double t = dp / (dp - dq);
            out.push_back({p.m + t * (q.m - p.m), p.n + t * (q.n - p.n)});
        }
    }
    return out;
}

}  // namespace

RadialSweep::RadialSweep(const OccluderMask &mask, Point2 center, double a, const Rect *relevant,
                         SweepBuffers *buffers)
    : center_(center), a_(a) {
    if (buffers)
        for (size_t f = 0; f < faces_.size(); ++f) faces_[f].prefix = std::move(buffers->tables[f]);
    const Rect whole = mask.bounds();
    Rect box = whole;
    if (relevant) {
        const double x0 = std::max(box.x, relevant->x), y0 = std::max(box.y, relevant->y);
        const double x1 = std::min(box.x + box.width, relevant->x + relevant->width);
        const double y1 = std::min(box.y + box.height, relevant->y + relevant->height);
        if (!(x0 < x1 && y0 < y1)) return;  // no segment reaches the shape
        box = {x0, y0, x1 - x0, y1 - y0};
    }
    centerInside_ = mask.inside(center);
    buildFace(faces_[0], true, 1, box, whole, mask);
    buildFace(faces_[1], true, -1, box, whole, mask);
    buildFace(faces_[2], false, 1, box, whole, mask);
    buildFace(faces_[3], false, -1, box, whole, mask);
}

void RadialSweep::hitRow(double x0, double dx, double y, int n, double z0, double z1,
                         float transmittance, float *v) const {
    const double f0 = 1 - z1 * a_, f1 = 1 - z0 * a_;  // 0 < f0 <= f1 <= 1
    const double ry = y - center_.y, ary = std::abs(ry);
    auto rxAt = [&](int q) { return x0 + q * dx - center_.x; };
    // The table cells [c0, c1] a run [lo, hi] (in lattice columns: column n spans [n, n + 1))
    // meets. False when it misses the table.
    auto cellRange = [](const Face &face, double lo, double hi, int &c0, int &c1) {
        c0 = floorToInt(lo);
        c1 = floorToInt(hi);
        c0 = std::max(c0 - face.colLo, 0);
        c1 = std::min(c1 - face.colLo, face.cols - 1);
        return c0 <= c1;
    };
    auto column = [](const Face &face, double t) { return (t - face.t0) * face.invDt + 0.5; };
    auto tableRow = [](const Face &face, double s) {
        return floorToInt((s - face.s0) * face.invDs + 0.5) - face.rowLo;
    };
    // x faces: major = |rx| varies along the run, minor = ry is fixed.
    auto xRun = [&](const Face &face, int q0, int q1, double sign) {
        if (face.rows == 0) return;
        for (int q = q0; q < q1; ++q) {
            if (v[q] == 0) continue;
            const double m = sign * rxAt(q);
            const int row = tableRow(face, ry / m);
            if (unsigned(row) >= unsigned(face.rows)) continue;
            int c0, c1;
            if (!cellRange(face, column(face, m * f0), column(face, m * f1), c0, c1)) continue;
            const uint16_t *r = &face.prefix[size_t(row) * (face.cols + 1)];
            if (r[c1 + 1] != r[c0]) v[q] *= transmittance;
        }
    };
    // y faces: major = |ry| is fixed, so the cells are too; minor = rx moves the table row.
    auto yRun = [&](const Face &face, int q0, int q1) {
        if (face.rows == 0 || q0 >= q1) return;
        int c0, c1;
        if (!cellRange(face, column(face, ary * f0), column(face, ary * f1), c0, c1)) return;
        const double invM = 1 / ary;
        const size_t stride = size_t(face.cols) + 1;
        const uint16_t *first = face.prefix.data() + c0, *last = face.prefix.data() + c1 + 1;
        for (int q = q0; q < q1; ++q) {
            const int row = tableRow(face, rxAt(q) * invM);
            if (unsigned(row) >= unsigned(face.rows)) continue;
            const size_t k = size_t(row) * stride;
            if (last[k] != first[k]) v[q] *= transmittance;
        }
    };
    // rx <= -|ry|: the -x face; |rx| < |ry|: a y face; rx >= |ry|: the +x face. rx is monotone
    // in q, so each boundary is a partition point.
    // (A plain bisection: clang 14 with libstdc++ 12 cannot partition_point an iota_view.)
    auto firstWith = [&](auto &&predicate) {
        int lo = 0, hi = n;
        while (lo < hi) {
            const int mid = lo + (hi - lo) / 2;
            if (predicate(mid))
                hi = mid;
            else
                lo = mid + 1;
        }
        return lo;
    };
    const int qA = firstWith([&](int q) { return rxAt(q) > -ary; });
    const int qB = firstWith([&](int q) { return rxAt(q) >= ary; });
    if (ary > 0) {
        xRun(faces_[1], 0, qA, -1);
        yRun(faces_[ry > 0 ? 2 : 3], qA, qB);
        xRun(faces_[0], qB, n, 1);
    } else {  // on the horizontal through c: rx = 0 is c itself, seen at every height
        xRun(faces_[1], 0, qB, -1);
        if (centerInside_)
            for (int q = qB; q < qA; ++q) v[q] *= transmittance;
        xRun(faces_[0], qA, n, 1);
    }
}

void RadialSweep::release(SweepBuffers &buffers) {
    for (size_t f = 0; f < faces_.size(); ++f)
        if (faces_[f].prefix.capacity() > 0) buffers.tables[f] = std::move(faces_[f].prefix);
}

size_t RadialSweep::cells() const {
    size_t n = 0;
    for (const Face &f : faces_) n += size_t(f.rows) * f.cols;
    return n;
}

namespace {

// The extent of a box in a face's coordinates: t (major) in [t0, t1], s = minor / major in
// [s0, s1]; false when the box misses the face's cone |minor| <= major.
bool faceExtent(const Rect &box, Point2 center, bool xMajor, double sign, double &t0, double &t1,
                double &s0, double &s1) {
    std::vector<Vertex> poly;
    for (const auto &[x, y] : {std::pair{box.x, box.y},
                               {box.x + box.width, box.y},
                               {box.x + box.width, box.y + box.height},
                               {box.x, box.y + box.height}}) {
        const double rx = x - center.x, ry = y - center.y;
        poly.push_back(xMajor ? Vertex{sign * rx, ry} : Vertex{sign * ry, rx});
    }
    poly = clipToCone(clipToCone(poly, 1), -1);
    if (poly.size() < 3) return false;
    t0 = 1e300, t1 = 0, s0 = 1, s1 = -1;
    for (const Vertex &v : poly) {
        t0 = std::min(t0, v.m);
        t1 = std::max(t1, v.m);
        if (v.m > 0) {
            s0 = std::min(s0, v.n / v.m);
            s1 = std::max(s1, v.n / v.m);
        }
    }
    t0 = std::max(0.0, t0);
    return t1 > t0 && s1 >= s0;
}

}  // namespace

void RadialSweep::buildFace(Face &face, bool xMajor, double sign, const Rect &box,
                            const Rect &whole, const OccluderMask &mask) {
    // The lattice, from the whole mask: lines one cell apart at the far end; half-cell steps
    // along them (the run ends are where nearest-cell resampling costs most).
    double T0, T1, S0, S1;
    if (!faceExtent(whole, center_, xMajor, sign, T0, T1, S0, S1)) return;
    const double cell = 1 / mask.scale();
    double ds = cell / T1, dt = 0.5 * cell;
    const double wholeRows = std::ceil((S1 - S0) / ds) + 1,
                 wholeCols = std::ceil((T1 - T0) / dt) + 1;
    const double coarsen = std::max(1.0, std::sqrt(wholeRows * wholeCols / kMaxFaceCells));
    ds *= coarsen;
    dt = std::max(dt * coarsen, (T1 - T0) / 65000);  // prefix counts are 16-bit
    // The table: the lattice rows and columns around the part of the box that matters.
    double t0, t1, s0, s1;
    if (!faceExtent(box, center_, xMajor, sign, t0, t1, s0, s1)) return;
    face.s0 = S0;
    face.t0 = T0;
    face.invDs = 1 / ds;
    face.invDt = 1 / dt;
    face.rowLo = std::max(0, floorToInt((s0 - S0) / ds) - 1);
    face.colLo = std::max(0, floorToInt((t0 - T0) / dt) - 1);
    const int rowHi = std::min(ceilToInt((S1 - S0) / ds), ceilToInt((s1 - S0) / ds) + 1);
    const int colHi = std::min(ceilToInt((T1 - T0) / dt), ceilToInt((t1 - T0) / dt) + 1);
    if (rowHi < face.rowLo || colHi < face.colLo) return;
    face.rows = rowHi - face.rowLo + 1;
    face.cols = colHi - face.colLo + 1;
    face.prefix.resize(size_t(face.rows) * (face.cols + 1));  // each row written below
    // Along a row the sample point moves linearly in mask cells: q = c + t (e_major + s e_minor).
    const Rect &b = mask.bounds();
    const double scale = mask.scale();
    const uint8_t *cells = mask.cellData();
    const size_t width = size_t(mask.width());
    auto tAt = [&](int c) { return T0 + double(face.colLo + c) * dt; };
    for (int k = 0; k < face.rows; ++k) {
        const double s = S0 + double(face.rowLo + k) * ds;
        const double ux = xMajor ? sign : s, uy = xMajor ? s : sign;  // canvas step per unit t
        uint16_t *row = &face.prefix[size_t(k) * (face.cols + 1)];
        // Only the columns where this row's line crosses the mask are sampled.
        double tIn = tAt(0) - 0.5 * dt, tOut = tAt(face.cols) - 0.5 * dt;
        for (const auto &[o, u, lo, hi] : {std::tuple{center_.x, ux, b.x, b.x + b.width},
                                           {center_.y, uy, b.y, b.y + b.height}}) {
            if (u == 0) {
                if (o < lo || o >= hi) tOut = tIn;
                continue;
            }
            const double e0 = (lo - o) / u, e1 = (hi - o) / u;
            tIn = std::max(tIn, std::min(e0, e1));
            tOut = std::min(tOut, std::max(e0, e1));
        }
        const double first = tAt(0) - 0.5 * dt;
        int cIn = std::clamp(floorToInt((tIn - first) / dt) - 1, 0, face.cols);
        int cOut = std::clamp(ceilToInt((tOut - first) / dt) + 1, cIn, face.cols);
        // Sample c's position in mask cells.
        const double ox = (center_.x - b.x) * scale, oy = (center_.y - b.y) * scale;
        const double sx = ux * scale, sy = uy * scale;
        auto inBounds = [&](int c) {
            const double t = tAt(c);
            const double x = ox + t * sx, y = oy + t * sy;
            return x >= 0 && y >= 0 && x < mask.width() && y < mask.height();
        };
        // The samples inside the mask are an interval of columns: trim the ends so the loop
        // needs no bounds tests (outside samples count as empty either way).
        while (cIn < cOut && !inBounds(cIn)) ++cIn;
        while (cOut > cIn && !inBounds(cOut - 1)) --cOut;
        std::fill(row, row + cIn + 1, uint16_t(0));  // before the line enters the mask
        uint16_t count = 0;
        for (int c = cIn; c < cOut; ++c) {
            const double t = tAt(c);
            const size_t x = size_t(ox + t * sx), y = size_t(oy + t * sy);
            count = uint16_t(count + cells[y * width + x]);
            row[c + 1] = count;
        }
        std::fill(row + cOut + 1, row + face.cols + 1, count);
    }
}

}  // namespace dlls
