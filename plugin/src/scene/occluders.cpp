#include "scene/occluders.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace dlls {

OccluderMask::OccluderMask(const Scene &scene, size_t index, double maskScale) : scale_(maskScale) {
    const Rect &b = scene.objects().at(index).bounds;
    const double x0 = std::floor(b.x * maskScale), y0 = std::floor(b.y * maskScale);
    const double x1 = std::ceil((b.x + b.width) * maskScale);
    const double y1 = std::ceil((b.y + b.height) * maskScale);
    width_ = std::max(1, int(x1 - x0));
    height_ = std::max(1, int(y1 - y0));
    bounds_ = {x0 / maskScale, y0 / maskScale, width_ / maskScale, height_ / maskScale};

    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_A8, width_, height_);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(surface);
        throw Error(ErrorCode::OutOfMemory, "cannot allocate an occluder mask");
    }
    cairo_t *cr = cairo_create(surface);
    const PixelGrid grid{{0, 0}, maskScale};
    try {
        scene.drawObjectShape(index, cr, grid, int(x0), int(y0));
    } catch (...) {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
        throw;
    }
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    const unsigned char *data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    cells_.resize(size_t(width_) * height_);
    for (int j = 0; j < height_; ++j)
        for (int i = 0; i < width_; ++i)
            cells_[size_t(j) * width_ + i] = data[j * stride + i] >= 128 ? 1 : 0;  // 0.5 contour
    cairo_surface_destroy(surface);

    blocksX_ = (width_ + kBlock - 1) / kBlock;
    blocksY_ = (height_ + kBlock - 1) / kBlock;
    blocks_.assign(size_t(blocksX_) * blocksY_, kEmpty);
    for (int bj = 0; bj < blocksY_; ++bj) {
        for (int bi = 0; bi < blocksX_; ++bi) {
            int count = 0, total = 0;
            for (int j = bj * kBlock; j < std::min(height_, (bj + 1) * kBlock); ++j)
                for (int i = bi * kBlock; i < std::min(width_, (bi + 1) * kBlock); ++i) {
                    count += cell(i, j);
                    ++total;
                }
            blocks_[size_t(bj) * blocksX_ + bi] = count == 0       ? kEmpty
                                                  : count == total ? kFull
                                                                   : kMixed;
        }
    }
}

bool OccluderMask::inside(Point2 p) const {
    const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
    if (!(x >= 0 && y >= 0 && x < width_ && y < height_)) return false;
    return cell(int(x), int(y));
}

namespace {

// One axis of a grid walk along x(t) = a + t d: the parameter at which x next crosses a
// multiple of `step`, and the parameter between crossings. inv = 1 / d (+-inf when d = 0, and
// then the axis never crosses).
struct AxisWalk {
    double tNext, tDelta;
    int dir;
    AxisWalk(double a, double d, double inv, int cell, double step) {
        if (d == 0) {
            tNext = tDelta = std::numeric_limits<double>::infinity();
            dir = 0;
            return;
        }
        dir = d > 0 ? 1 : -1;
        tNext = ((cell + (d > 0)) * step - a) * inv;
        tDelta = step * std::abs(inv);
    }
};

}  // namespace

bool OccluderMask::segmentHits(Point2 a, Point2 b) const {
    // In cell units. Two reciprocals serve the clip and both levels of the walk, which all
    // share the parameter t of the segment a + t (b - a).
    const double ax = (a.x - bounds_.x) * scale_, ay = (a.y - bounds_.y) * scale_;
    const double dx = (b.x - a.x) * scale_, dy = (b.y - a.y) * scale_;
    const double inf = std::numeric_limits<double>::infinity();
    const double invDx = dx != 0 ? 1 / dx : inf, invDy = dy != 0 ? 1 / dy : inf;
    // Liang-Barsky clip to [0, w] x [0, h].
    double t0 = 0, t1 = 1;
    auto clip = [&](double origin, double d, double inv, double size) {
        if (d == 0) return origin >= 0 && origin <= size;
        const double tA = -origin * inv, tB = (size - origin) * inv;
        t0 = std::max(t0, std::min(tA, tB));
        t1 = std::min(t1, std::max(tA, tB));
        return t0 <= t1;
    };
    if (!clip(ax, dx, invDx, width_) || !clip(ay, dy, invDy, height_)) return false;

    // The cell holding the point at t, nudged into the grid (the clip may land on its far edge).
    auto cellAtT = [&](double t, double origin, double d, int size) {
        return std::clamp(int(origin + t * d), 0, size - 1);
    };
    // Most segments that hit end inside the shape (a ray into a tall object's side): test the
    // last cell before walking.
    if (cells_[size_t(cellAtT(t1, ay, dy, height_)) * width_ + cellAtT(t1, ax, dx, width_)])
        return true;
    int ci = cellAtT(t0, ax, dx, width_), cj = cellAtT(t0, ay, dy, height_);
    int bi = ci / kBlock, bj = cj / kBlock;
    AxisWalk blockX(ax, dx, invDx, bi, kBlock), blockY(ay, dy, invDy, bj, kBlock);
    double t = t0;
    // Manhattan length in blocks bounds the walk (a guard against rounding loops).
    for (int guard = (width_ + height_) / kBlock + 4; guard > 0; --guard) {
        const double tExit = std::min({blockX.tNext, blockY.tNext, t1});
        const uint8_t state = blocks_[size_t(bj) * blocksX_ + bi];
        if (state == kFull) return true;
        if (state == kMixed) {
            // The cells of this block the segment crosses in [t, tExit].
            const int i0 = bi * kBlock, j0 = bj * kBlock;
            const int i1 = std::min(width_, i0 + kBlock) - 1,
                      j1 = std::min(height_, j0 + kBlock) - 1;
            ci = std::clamp(cellAtT(t, ax, dx, width_), i0, i1);
            cj = std::clamp(cellAtT(t, ay, dy, height_), j0, j1);
            AxisWalk cellX(ax, dx, invDx, ci, 1), cellY(ay, dy, invDy, cj, 1);
            for (int steps = 2 * kBlock + 2; steps > 0; --steps) {
                if (cells_[size_t(cj) * width_ + ci]) return true;
                if (cellX.tNext < cellY.tNext) {
                    if (cellX.tNext > tExit) break;
                    ci += cellX.dir;
                    cellX.tNext += cellX.tDelta;
                } else {
                    if (cellY.tNext > tExit) break;
                    cj += cellY.dir;
                    cellY.tNext += cellY.tDelta;
                }
                if (ci < i0 || ci > i1 || cj < j0 || cj > j1) break;
            }
        }
        if (tExit >= t1) return false;
        if (blockX.tNext < blockY.tNext) {
            bi += blockX.dir;
            t = blockX.tNext;
            blockX.tNext += blockX.tDelta;
        } else {
            bj += blockY.dir;
            t = blockY.tNext;
            blockY.tNext += blockY.tDelta;
        }
        if (bi < 0 || bj < 0 || bi >= blocksX_ || bj >= blocksY_) return false;
    }
    return false;
}

OccluderSet::OccluderSet(const Scene &scene, double maskScale) : maskScale_(maskScale) {
    for (size_t i = 0; i < scene.objects().size(); ++i) {
        const SceneObject &o = scene.objects()[i];
        Occluder occluder;
        occluder.bottom = o.elevation;
        occluder.top = o.top();
        occluder.transmittance = 1 - o.opacity;
        occluder.mask = std::make_shared<OccluderMask>(scene, i, maskScale);
        occluders_.push_back(std::move(occluder));
    }
}

namespace {

// The heights above the receiver that object o spans, or nothing when o is below it.
bool spanAbove(const Occluder &o, double receiverHeight, double &z0, double &z1) {
    if (o.top <= receiverHeight) return false;
    z0 = std::max(o.bottom, receiverHeight) - receiverHeight;
    z1 = o.top - receiverHeight;
    return true;
}

// The segment of the ray through object o, or nothing when o is below the receiver.
bool segmentThrough(const Occluder &o, Point2 p, Vector2 sigma, double receiverHeight, Point2 &a,
                    Point2 &b) {
    double z0, z1;
    if (!spanAbove(o, receiverHeight, z0, z1)) return false;
    a = p + sigma * z0;
    b = p + sigma * z1;
    return true;
}

// Whether the box [x0, x1] x [y0, y1] lies beside r.
bool besideRect(const Rect &r, double x0, double x1, double y0, double y1) {
    return x1 < r.x || x0 > r.x + r.width || y1 < r.y || y0 > r.y + r.height;
}

}  // namespace

double OccluderSet::transmittance(Point2 p, Vector2 sigma, double receiverHeight) const {
    double v = 1;
    for (const Occluder &o : occluders_) {
        Point2 a, b;
        if (!segmentThrough(o, p, sigma, receiverHeight, a, b)) continue;
        // Cheap rejection against the mask bounds before any traversal.
        if (besideRect(o.mask->bounds(), std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y),
                       std::max(a.y, b.y)))
            continue;
        if (o.mask->segmentHits(a, b)) {
            v *= o.transmittance;
            if (v == 0) return 0;
        }
    }
    return v;
}

void OccluderSet::transmittance(int count, const RayColumns &rays, double receiverHeight,
                                const OccluderCandidates &candidates, double *v) const {
    // Object by object (the scene order of the single-ray form, so the products agree): the
    // segments and the bounds test for all rays in one loop, then the walks.
    constexpr int kMax = 64;
    double ax[kMax], ay[kMax], bx[kMax], by[kMax];
    bool near[kMax];
    for (int k0 = 0; k0 < count; k0 += kMax) {
        const int n = std::min(kMax, count - k0);
        const double *x = rays.x + k0, *y = rays.y + k0;
        const double *sx = rays.slopeX + k0, *sy = rays.slopeY + k0;
        const bool *active = rays.active + k0;
        double *out = v + k0;
        for (int k = 0; k < n; ++k)
            if (active[k]) out[k] = 1;
        const bool all = candidates.all;
        const size_t objects = all ? occluders_.size() : candidates.count;
        for (size_t m = 0; m < objects; ++m) {
            const Occluder &o = occluders_[all ? m : candidates.index[m]];
            double z0, z1;
            if (!spanAbove(o, receiverHeight, z0, z1)) continue;
            const Rect &r = o.mask->bounds();
            for (int k = 0; k < n; ++k) {
                ax[k] = x[k] + sx[k] * z0;
                ay[k] = y[k] + sy[k] * z0;
                bx[k] = x[k] + sx[k] * z1;
                by[k] = y[k] + sy[k] * z1;
                near[k] = !besideRect(r, std::min(ax[k], bx[k]), std::max(ax[k], bx[k]),
                                      std::min(ay[k], by[k]), std::max(ay[k], by[k]));
            }
            for (int k = 0; k < n; ++k)
                if (near[k] && active[k] && out[k] != 0 &&
                    o.mask->segmentHits({ax[k], ay[k]}, {bx[k], by[k]}))
                    out[k] *= o.transmittance;
        }
    }
}

OccluderCandidates OccluderSet::candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin,
                                           Vector2 sigmaMax, double receiverHeight) const {
    OccluderCandidates c;
    if (occluders_.size() > c.index.size()) return c;  // too many to list: test all
    c.all = false;
    for (size_t k = 0; k < occluders_.size(); ++k) {
        // Every ray's segment lies in the box of these two: rounding is monotone in each
        // operand, and the rays' segments are computed the same way (z >= 0).
        Point2 lowA, lowB, highA, highB;
        if (!segmentThrough(occluders_[k], pMin, sigmaMin, receiverHeight, lowA, lowB)) continue;
        segmentThrough(occluders_[k], pMax, sigmaMax, receiverHeight, highA, highB);
        if (besideRect(occluders_[k].mask->bounds(), std::min(lowA.x, lowB.x),
                       std::max(highA.x, highB.x), std::min(lowA.y, lowB.y),
                       std::max(highA.y, highB.y)))
            continue;
        c.index[c.count++] = uint16_t(k);
    }
    return c;
}

double maskScaleFor(const Scene &scene, double outputScale) {
    double scale = std::max(outputScale, 1.0);
    for (const auto &o : scene.objects()) {
        const double side = std::max(o.bounds.width, o.bounds.height);
        scale = std::min(scale, (kMaxMaskSide - 2) / side);
    }
    return scale;
}

}  // namespace dlls
