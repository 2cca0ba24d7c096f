#include "scene/occluders.h"

#include <algorithm>
#include <cmath>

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
            blocks_[size_t(bj) * blocksX_ + bi] = count == 0 ? kEmpty : count == total ? kFull : kMixed;
        }
    }
}

bool OccluderMask::inside(Point2 p) const {
    const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
    if (!(x >= 0 && y >= 0 && x < width_ && y < height_)) return false;
    return cell(int(x), int(y));
}

namespace {

// Clips the segment a + t (b - a), t in [0, 1], to [0, w] x [0, h] (Liang-Barsky).
bool clipSegment(double &ax, double &ay, double &bx, double &by, double w, double h) {
    double t0 = 0, t1 = 1;
    const double dx = bx - ax, dy = by - ay;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax, w - ax, ay, h - ay};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0) {
            if (q[k] < 0) return false;
        } else {
            const double t = q[k] / p[k];
            if (p[k] < 0) t0 = std::max(t0, t);
            else t1 = std::min(t1, t);
        }
    }
    if (t0 > t1) return false;
    const double nax = ax + t0 * dx, nay = ay + t0 * dy;
    bx = ax + t1 * dx;
    by = ay + t1 * dy;
    ax = nax;
    ay = nay;
    return true;
}

// Visits the cells of a unit grid crossed by the segment (Amanatides-Woo), calling
// visit(i, j, tEnter, tExit) until it returns true.
template <class Visit>
bool traverseGrid(double ax, double ay, double bx, double by, int w, int h, Visit &&visit) {
    int i = std::clamp(int(std::floor(ax)), 0, w - 1), j = std::clamp(int(std::floor(ay)), 0, h - 1);
    const int iEnd = std::clamp(int(std::floor(bx)), 0, w - 1);
    const int jEnd = std::clamp(int(std::floor(by)), 0, h - 1);
    const double dx = bx - ax, dy = by - ay;
    const int stepI = dx > 0 ? 1 : -1, stepJ = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double deltaT_I = dx != 0 ? std::abs(1 / dx) : inf;
    const double deltaT_J = dy != 0 ? std::abs(1 / dy) : inf;
    double tMaxI = dx != 0 ? ((stepI > 0 ? i + 1 - ax : ax - i) * deltaT_I) : inf;
    double tMaxJ = dy != 0 ? ((stepJ > 0 ? j + 1 - ay : ay - j) * deltaT_J) : inf;
    double t = 0;
    // The number of cells is bounded by the Manhattan length; guard against rounding loops.
    for (int guard = std::abs(iEnd - i) + std::abs(jEnd - j) + 2; guard >= 0; --guard) {
        const double tNext = std::min({tMaxI, tMaxJ, 1.0});
        if (visit(i, j, t, tNext)) return true;
        if (i == iEnd && j == jEnd) return false;
        if (tMaxI < tMaxJ) {
            i += stepI;
            t = tMaxI;
            tMaxI += deltaT_I;
        } else {
            j += stepJ;
            t = tMaxJ;
            tMaxJ += deltaT_J;
        }
        if (i < 0 || j < 0 || i >= w || j >= h || t > 1) return false;
    }
    return false;
}

}  // namespace

bool OccluderMask::traverseCells(double ax, double ay, double bx, double by, int bi, int bj) const {
    // Cell coordinates of the sub-segment within block (bi, bj).
    const int i0 = bi * kBlock, j0 = bj * kBlock;
    const int w = std::min(kBlock, width_ - i0), h = std::min(kBlock, height_ - j0);
    return traverseGrid(ax - i0, ay - j0, bx - i0, by - j0, w, h,
                        [&](int i, int j, double, double) { return cell(i0 + i, j0 + j); });
}

bool OccluderMask::segmentHits(Point2 a, Point2 b) const {
    double ax = (a.x - bounds_.x) * scale_, ay = (a.y - bounds_.y) * scale_;
    double bx = (b.x - bounds_.x) * scale_, by = (b.y - bounds_.y) * scale_;
    if (!clipSegment(ax, ay, bx, by, width_, height_)) return false;
    const double k = 1.0 / kBlock;
    const double dx = bx - ax, dy = by - ay;
    return traverseGrid(ax * k, ay * k, bx * k, by * k, blocksX_, blocksY_,
                        [&](int bi, int bj, double t0, double t1) {
                            const uint8_t state = blocks_[size_t(bj) * blocksX_ + bi];
                            if (state == kEmpty) return false;
                            if (state == kFull) return true;
                            return traverseCells(ax + t0 * dx, ay + t0 * dy, ax + t1 * dx,
                                                 ay + t1 * dy, bi, bj);
                        });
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

double OccluderSet::transmittance(Point2 p, Vector2 sigma, double receiverHeight) const {
    double v = 1;
    for (const Occluder &o : occluders_) {
        if (o.top <= receiverHeight) continue;
        const double z0 = std::max(o.bottom, receiverHeight) - receiverHeight;
        const double z1 = o.top - receiverHeight;
        const Point2 a = p + sigma * z0, b = p + sigma * z1;
        // Cheap rejection against the mask bounds before any traversal.
        const Rect &r = o.mask->bounds();
        if (std::max(a.x, b.x) < r.x || std::min(a.x, b.x) > r.x + r.width ||
            std::max(a.y, b.y) < r.y || std::min(a.y, b.y) > r.y + r.height)
            continue;
        if (o.mask->segmentHits(a, b)) {
            v *= o.transmittance;
            if (v == 0) return 0;
        }
    }
    return v;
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
