#include "render/radial_sweep.h"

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

RadialSweep::RadialSweep(const OccluderMask &mask, Point2 center, double a, const Rect *relevant)
    : center_(center), a_(a) {
    Rect box = mask.bounds();
    if (relevant) {
        const double x0 = std::max(box.x, relevant->x), y0 = std::max(box.y, relevant->y);
        const double x1 = std::min(box.x + box.width, relevant->x + relevant->width);
        const double y1 = std::min(box.y + box.height, relevant->y + relevant->height);
        if (!(x0 < x1 && y0 < y1)) return;  // no segment reaches the shape
        box = {x0, y0, x1 - x0, y1 - y0};
    }
    centerInside_ = mask.inside(center);
    buildFace(faces_[0], true, 1, box, mask);
    buildFace(faces_[1], true, -1, box, mask);
    buildFace(faces_[2], false, 1, box, mask);
    buildFace(faces_[3], false, -1, box, mask);
}

size_t RadialSweep::cells() const {
    size_t n = 0;
    for (const Face &f : faces_) n += size_t(f.rows) * f.cols;
    return n;
}

void RadialSweep::buildFace(Face &face, bool xMajor, double sign, const Rect &box,
                            const OccluderMask &mask) {
    // The box in face coordinates, clipped to the face's cone |n| <= m.
    std::vector<Vertex> poly;
    for (const auto &[x, y] : {std::pair{box.x, box.y},
                               {box.x + box.width, box.y},
                               {box.x + box.width, box.y + box.height},
                               {box.x, box.y + box.height}}) {
        const double rx = x - center_.x, ry = y - center_.y;
        poly.push_back(xMajor ? Vertex{sign * rx, ry} : Vertex{sign * ry, rx});
    }
    poly = clipToCone(clipToCone(poly, 1), -1);
    if (poly.size() < 3) return;
    double t0 = 1e300, t1 = 0, s0 = 1, s1 = -1;
    for (const Vertex &v : poly) {
        t0 = std::min(t0, v.m);
        t1 = std::max(t1, v.m);
        if (v.m > 0) {
            s0 = std::min(s0, v.n / v.m);
            s1 = std::max(s1, v.n / v.m);
        }
    }
    t0 = std::max(0.0, t0);
    if (!(t1 > t0) || !(s1 >= s0)) return;
    // Lines one cell apart at the far end; half-cell steps along them (the run ends are where
    // nearest-cell resampling costs most).
    const double cell = 1 / mask.scale();
    double ds = cell / t1, dt = 0.5 * cell;
    const double rows = std::ceil((s1 - s0) / ds) + 1, cols = std::ceil((t1 - t0) / dt) + 1;
    const double coarsen = std::max(1.0, std::sqrt(rows * cols / kMaxFaceCells));
    ds *= coarsen;
    dt = std::max(dt * coarsen, (t1 - t0) / 65000);  // prefix counts are 16-bit
    face.rows = int(std::ceil((s1 - s0) / ds)) + 1;
    face.cols = int(std::ceil((t1 - t0) / dt)) + 1;
    face.s0 = s0 - 0.5 * ds;
    face.t0 = t0 - 0.5 * dt;
    face.invDs = 1 / ds;
    face.invDt = 1 / dt;
    face.prefix.assign(size_t(face.rows) * (face.cols + 1), 0);
    // Along a row the sample point moves linearly in mask cells: q = c + t (e_major + s e_minor).
    const Rect &b = mask.bounds();
    const double scale = mask.scale();
    for (int k = 0; k < face.rows; ++k) {
        const double s = face.s0 + (k + 0.5) * ds;
        const double ux = xMajor ? sign : s, uy = xMajor ? s : sign;  // canvas step per unit t
        uint16_t *row = &face.prefix[size_t(k) * (face.cols + 1)];
        // Only the columns where this row's line crosses the mask are sampled.
        double tIn = face.t0, tOut = face.t0 + face.cols * dt;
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
        const int cIn = std::clamp(int(std::floor((tIn - face.t0) / dt)) - 1, 0, face.cols);
        const int cOut = std::clamp(int(std::ceil((tOut - face.t0) / dt)) + 1, cIn, face.cols);
        uint16_t count = 0;
        for (int c = cIn; c < cOut; ++c) {
            const double t = face.t0 + (c + 0.5) * dt;
            const double mx = (center_.x + t * ux - b.x) * scale,
                         my = (center_.y + t * uy - b.y) * scale;
            if (mx >= 0 && my >= 0 && mx < mask.width() && my < mask.height() &&
                mask.cellAt(int(mx), int(my)))
                ++count;
            row[c + 1] = count;
        }
        std::fill(row + cOut + 1, row + face.cols + 1, count);  // zeros before cIn stay
    }
}

}  // namespace dlls
