#include "scene/occluders.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>

#include "core/deep_stack.h"
#include "core/error.h"
#include "core/generation.h"
#include "image/cairo_image.h"

namespace dlls {

OccluderMask::OccluderMask(const Scene &scene, size_t index, double maskScale, bool outlines)
    : scale_(maskScale) {
    // A filtered object is drawn once, at cell resolution: librsvg computes the whole filter
    // for every band and at every sub-cell resolution (a raised turbulence took 150 s, flat
    // 0.6 s). Its exact tests then read whole cells.
    const SceneObject &o = scene.objects().at(index);
    build(
        o.bounds,
        [&](cairo_t *cr, const PixelGrid &grid, int x0, int y0) {
            scene.drawObjectShape(index, cr, grid, x0, y0);
        },
        outlines && !o.filtered, o.filtered);
}

OccluderMask::OccluderMask(const Rect &inkBounds, double maskScale, const DrawShape &draw,
                           bool outlines)
    : scale_(maskScale) {
    build(inkBounds, draw, outlines);
}

namespace {

// Cell rows rasterized per band (a whole number of blocks): bounds the transient raster.
constexpr int kBandRows = 64;

}  // namespace

void OccluderMask::build(const Rect &inkBounds, const DrawShape &draw, bool outlines,
                         bool oneBand) {
    const double s = scale_;
    // One empty cell of margin: the outline never meets the raster's border.
    const double x0 = std::floor(inkBounds.x * s) - 1, y0 = std::floor(inkBounds.y * s) - 1;
    const double x1 = std::ceil((inkBounds.x + inkBounds.width) * s) + 1;
    const double y1 = std::ceil((inkBounds.y + inkBounds.height) * s) + 1;
    width_ = std::max(1, int(x1 - x0));
    height_ = std::max(1, int(y1 - y0));
    bounds_ = {x0 / s, y0 / s, width_ / s, height_ / s};
    blocksX_ = (width_ + kBlock - 1) / kBlock;
    blocksY_ = (height_ + kBlock - 1) / kBlock;
    cells_.assign(size_t(width_) * height_, 0);
    blocks_.assign(size_t(blocksX_) * blocksY_, kEmpty);
    edgeBits_.assign(blocks_.size(), 0);
    edgeBase_.assign(blocks_.size(), 0);

    const int k = outlines ? kSubcells : 1;
    // Outline cells kept at most: eight times the bounding box's perimeter (a convex outline
    // crosses about one perimeter's worth), so memory follows the outline, not the area of a
    // shape that is all detail (a fine hatch); beyond it the mask keeps whole cells.
    const size_t maxEdges = std::max<size_t>(4096, 16 * size_t(width_ + height_));
    bool overflow = false;
    const int rasterWidth = width_ * k;
    const PixelGrid fine{{0, 0}, s * k};
    const int bandRows = oneBand ? height_ : kBandRows;
    for (int band = 0; band < height_; band += bandRows) {
        const int rows = std::min(bandRows, height_ - band);
        // The band's sub-cell rows and one more above and below (the gradients look there).
        CairoImage a8(CAIRO_FORMAT_A8, rasterWidth, rows * k + 2);
        a8.draw([&](cairo_t *cr) {
            cairo_font_options_t *font = cairo_font_options_create();
            cairo_font_options_set_hint_style(font, CAIRO_HINT_STYLE_NONE);  // true outlines
            cairo_font_options_set_hint_metrics(font, CAIRO_HINT_METRICS_OFF);
            cairo_font_options_set_antialias(font, CAIRO_ANTIALIAS_GRAY);
            cairo_set_font_options(cr, font);
            cairo_font_options_destroy(font);
            draw(cr, fine, int(x0) * k, (int(y0) + band) * k - 1);
        });
        const CoverageRaster raster{a8.data(), rasterWidth, rows * k + 2, a8.stride()};
        for (int bj = band / kBlock; bj < (band + rows + kBlock - 1) / kBlock; ++bj)
            for (int bi = 0; bi < blocksX_; ++bi) {
                const size_t b = size_t(bj) * blocksX_ + bi;
                edgeBase_[b] = uint32_t(edges_.size());
                int full = 0, empty = 0, total = 0;
                for (int j = bj * kBlock; j < std::min(height_, (bj + 1) * kBlock); ++j)
                    for (int i = bi * kBlock; i < std::min(width_, (bi + 1) * kBlock); ++i) {
                        const int ry = (j - band) * k + 1;  // the raster row of sub-row 0
                        int sum = 0, opaque = 0, clear = 0;
                        for (int v = 0; v < k; ++v)
                            for (int u = 0; u < k; ++u) {
                                const uint8_t a =
                                    raster.data[size_t(ry + v) * raster.stride + size_t(i * k + u)];
                                sum += a;
                                opaque += a == 255;
                                clear += a == 0;
                            }
                        const bool half = 2 * sum >= 255 * k * k;
                        cells_[size_t(j) * width_ + i] = half;
                        ++total;
                        if (!outlines) {  // the binary view alone: whole cells
                            full += half;
                            empty += !half;
                        } else if (opaque == k * k) {
                            ++full;
                        } else if (clear == k * k) {
                            ++empty;
                        } else if (edges_.size() >= maxEdges) {
                            overflow = true;  // settled below: the binary view alone
                        } else {
                            EdgeCell cell;
                            for (int v = 0; v < k; ++v)
                                for (int u = 0; u < k; ++u)
                                    cell[size_t(v) * k + u] = raster.fit(i * k + u, ry + v);
                            edges_.add(cell);
                            edgeBits_[b] |= uint64_t(1) << ((j % kBlock) * kBlock + i % kBlock);
                        }
                    }
                blocks_[b] = empty == total ? kEmpty : full == total ? kFull : kMixed;
            }
    }
    if (!overflow) {
        edges_.shrinkToFit();
        return;
    }
    // More outline than the budget: whole cells throughout (as without outlines), so the
    // shape is one consistent view.
    edges_.clear();
    std::fill(edgeBits_.begin(), edgeBits_.end(), 0);
    for (int bj = 0; bj < blocksY_; ++bj)
        for (int bi = 0; bi < blocksX_; ++bi) {
            int inside = 0, total = 0;
            for (int j = bj * kBlock; j < std::min(height_, (bj + 1) * kBlock); ++j)
                for (int i = bi * kBlock; i < std::min(width_, (bi + 1) * kBlock); ++i) {
                    inside += cellAt(i, j);
                    ++total;
                }
            blocks_[size_t(bj) * blocksX_ + bi] = inside == 0       ? kEmpty
                                                  : inside == total ? kFull
                                                                    : kMixed;
        }
}

bool OccluderMask::insideCell(int i, int j, double x, double y) const {
    if (EdgeCellView e; edgeCell(i, j, e)) {
        constexpr int k = kSubcells;
        const double u = std::clamp((x - i) * k, 0.0, double(k)),
                     v = std::clamp((y - j) * k, 0.0, double(k));
        const int si = std::min(int(u), k - 1), sj = std::min(int(v), k - 1);
        return e[size_t(sj) * k + si].contains(u - si, v - sj);
    }
    return cellAt(i, j);
}

bool OccluderMask::cellMeets(int i, int j, const CellRay &ray, double ta, double tb) const {
    if (EdgeCellView e; edgeCell(i, j, e)) return segmentMeetsEdgeCell(e, ray, i, j, ta, tb);
    return cellAt(i, j);
}

size_t OccluderMask::bytes() const {
    return cells_.capacity() + blocks_.capacity() + edgeBits_.capacity() * sizeof(uint64_t) +
           edgeBase_.capacity() * sizeof(uint32_t) + edges_.bytes();
}

bool OccluderMask::cellMeetsSegment(int i, int j, Point2 a, Point2 b) const {
    const double ax = (a.x - bounds_.x) * scale_, ay = (a.y - bounds_.y) * scale_;
    const double dx = (b.x - a.x) * scale_, dy = (b.y - a.y) * scale_;
    double t0 = 0, t1 = 1;
    for (const auto &[o, d, lo] : {std::tuple{ax, dx, double(i)}, {ay, dy, double(j)}}) {
        if (d == 0) {
            if (o < lo || o > lo + 1) return false;
            continue;
        }
        const double tA = (lo - o) / d, tB = (lo + 1 - o) / d;
        t0 = std::max(t0, std::min(tA, tB));
        t1 = std::min(t1, std::max(tA, tB));
    }
    const double inf = std::numeric_limits<double>::infinity();
    const CellRay ray{ax, ay, dx, dy, dx != 0 ? 1 / dx : inf, dy != 0 ? 1 / dy : inf};
    return t0 <= t1 && cellMeets(i, j, ray, t0, t1);
}

bool OccluderMask::inside(Point2 p) const {
    const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
    if (!(x >= 0 && y >= 0 && x < width_ && y < height_)) return false;
    return insideCell(int(x), int(y), x, y);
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
    const CellRay ray{ax, ay, dx, dy, invDx, invDy};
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
    // end point before walking.
    if (insideCell(cellAtT(t1, ax, dx, width_), cellAtT(t1, ay, dy, height_), ax + t1 * dx,
                   ay + t1 * dy))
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
            // The cells of this block the segment crosses in [t, tExit], each with the piece
            // of the segment inside it.
            const int i0 = bi * kBlock, j0 = bj * kBlock;
            const int i1 = std::min(width_, i0 + kBlock) - 1,
                      j1 = std::min(height_, j0 + kBlock) - 1;
            ci = std::clamp(cellAtT(t, ax, dx, width_), i0, i1);
            cj = std::clamp(cellAtT(t, ay, dy, height_), j0, j1);
            AxisWalk cellX(ax, dx, invDx, ci, 1), cellY(ay, dy, invDy, cj, 1);
            double tCell = t;
            for (int steps = 2 * kBlock + 2; steps > 0; --steps) {
                const double tOut = std::min({cellX.tNext, cellY.tNext, tExit});
                if (cellMeets(ci, cj, ray, tCell, tOut)) return true;
                if (cellX.tNext < cellY.tNext) {
                    if (cellX.tNext > tExit) break;
                    tCell = cellX.tNext;
                    ci += cellX.dir;
                    cellX.tNext += cellX.tDelta;
                } else {
                    if (cellY.tNext > tExit) break;
                    tCell = cellY.tNext;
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

OccluderSet::OccluderSet(const Scene &scene, double maskScale, bool outlines)
    : maskScale_(maskScale), id_(nextGeneration()) {
    // The height fields share one budget of cells, at twice the masks' resolution at most
    // (a dome's normals follow the distance to the outline, whose cells they show as facets:
    // half the cell, half the facets).
    double profiledArea = 0;
    for (const SceneObject &o : scene.objects())
        if (o.profile.fromDistance()) profiledArea += o.bounds.width * o.bounds.height;
    const double reliefScale =
        profiledArea > 0
            ? std::min(2 * maskScale, std::sqrt(double(kMaxReliefCells) / profiledArea))
            : maskScale;
    // (One move onto librsvg's deep stack for all objects, not one per object and band.)
    runOnDeepStack([&] {
        for (size_t i = 0; i < scene.objects().size(); ++i) {
            const SceneObject &o = scene.objects()[i];
            Occluder occluder;
            occluder.object = uint32_t(i);
            occluder.bottom = o.elevation;
            occluder.top = o.top();
            // (A grey data-transmittance is one transmittance, like an opacity.)
            for (int c = 0; c < 3; ++c)
                occluder.channels[size_t(c)] =
                    o.tinted ? o.transmittance[size_t(c)] : 1 - o.opacity;
            occluder.mask = std::make_shared<OccluderMask>(scene, i, maskScale, outlines);
            if (!o.profile.flat()) {
                const OccluderMask &mask = *occluder.mask;
                occluder.relief = std::make_shared<const Relief>(
                    o.profile, o.elevation, o.height, mask.bounds(), reliefScale,
                    [&](Point2 p) { return mask.inside(p); });
            }
            occluders_.push_back(std::move(occluder));
        }
    });
    buildIndex();
}

void OccluderSet::buildIndex() {
    std::vector<Rect> bounds;
    bounds.reserve(occluders_.size());
    tallestTop_ = 0;
    tinted_ = profiled_ = false;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Occluder &o : occluders_) {
        const Rect &b = o.mask->bounds();
        bounds.push_back(b);
        tallestTop_ = std::max(tallestTop_, o.top);
        tinted_ = tinted_ || o.channels[0] != o.channels[1] || o.channels[1] != o.channels[2];
        profiled_ = profiled_ || o.relief;
        x0 = std::min(x0, b.x), y0 = std::min(y0, b.y);
        x1 = std::max(x1, b.x + b.width), y1 = std::max(y1, b.y + b.height);
    }
    extent_ = occluders_.empty() ? Rect{} : Rect{x0, y0, x1 - x0, y1 - y0};
    index_ = OccluderIndex(bounds);
}

std::shared_ptr<const OccluderSet> OccluderSet::forChannel(int c) const {
    auto set = std::make_shared<OccluderSet>(*this);
    set->id_ = nextGeneration();
    set->sourceSize_ = sourceSize();
    for (Occluder &occluder : set->occluders_) {
        occluder.channels.fill(occluder.channels[size_t(c)]);
    }
    // Glass that passes this channel whole (#ff9040's red) hides nothing in it: left out, its
    // rays are not traced (the same values: it multiplied them by 1).
    std::erase_if(set->occluders_, [](const Occluder &o) { return o.transmittance() >= 1; });
    set->buildIndex();
    return set;
}

std::shared_ptr<const OccluderSet> OccluderSet::subset(const std::vector<bool> &casts) const {
    auto set = std::make_shared<OccluderSet>(*this);
    set->id_ = nextGeneration();
    std::erase_if(set->occluders_,
                  [&](const Occluder &o) { return o.object >= casts.size() || !casts[o.object]; });
    set->sourceSize_ = 0;
    set->buildIndex();
    return set;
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

// How far from its start a ray ignores object o: a receiver on o's own surface (above its
// bottom) would otherwise meet the surface it lies on.
double selfSkip(const Occluder &o, double receiverHeight) {
    return o.relief && receiverHeight > o.bottom ? 1.5 * o.relief->cellSize() : 0.0;
}

// Whether the ray piece a -> b of object o's span above the receiver meets o.
bool meets(const Occluder &o, Point2 a, Point2 b, double z0, double z1, double receiverHeight) {
    if (!o.mask->segmentHits(a, b)) return false;
    return !o.relief || o.reliefHits(a, b, z0 + receiverHeight, z1 + receiverHeight,
                                     selfSkip(o, receiverHeight));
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
        double z0, z1;
        spanAbove(o, receiverHeight, z0, z1);
        if (meets(o, a, b, z0, z1, receiverHeight)) {
            v *= o.transmittance();
            if (v == 0) return 0;
        }
    }
    return v;
}

template <typename Heights, typename Passes, typename Multiply>
void OccluderSet::forEachHit(int count, const RayColumns &rays, Heights heightOf,
                             const OccluderCandidates &candidates, Passes &&passes,
                             Multiply &&multiply) const {
    // Object by object (the scene order of the single-ray form, so the products agree): the
    // segments and the bounds test for all rays in one loop, then the walks of the rays that
    // still pass some light.
    auto heightAt = [&](int k) {
        if constexpr (std::is_same_v<Heights, double>)
            return heightOf;
        else
            return heightOf[k];
    };
    constexpr int kMax = 64;
    double ax[kMax], ay[kMax], bx[kMax], by[kMax], z0[kMax], z1[kMax];
    bool near[kMax];
    for (int k0 = 0; k0 < count; k0 += kMax) {
        const int n = std::min(kMax, count - k0);
        const double *x = rays.x + k0, *y = rays.y + k0;
        const double *sx = rays.slopeX + k0, *sy = rays.slopeY + k0;
        const bool *active = rays.active + k0;
        const bool all = candidates.all;
        const size_t objects = all ? occluders_.size() : candidates.index.size();
        for (size_t m = 0; m < objects; ++m) {
            const Occluder &o = occluders_[all ? m : candidates.index[m]];
            const Rect &r = o.mask->bounds();
            if constexpr (std::is_same_v<Heights, double>) {
                // One receiver height: one span for every ray.
                double s0, s1;
                if (!spanAbove(o, heightOf, s0, s1)) continue;
                for (int k = 0; k < n; ++k) {
                    near[k] = true;
                    z0[k] = s0;
                    z1[k] = s1;
                }
            } else {
                bool anyAbove = false;
                for (int k = 0; k < n; ++k) {
                    near[k] = spanAbove(o, heightOf[k0 + k], z0[k], z1[k]);
                    anyAbove = anyAbove || near[k];
                }
                if (!anyAbove) continue;
            }
            for (int k = 0; k < n; ++k) {
                if (!near[k]) continue;
                ax[k] = x[k] + sx[k] * z0[k];
                ay[k] = y[k] + sy[k] * z0[k];
                bx[k] = x[k] + sx[k] * z1[k];
                by[k] = y[k] + sy[k] * z1[k];
                near[k] = !besideRect(r, std::min(ax[k], bx[k]), std::max(ax[k], bx[k]),
                                      std::min(ay[k], by[k]), std::max(ay[k], by[k]));
            }
            for (int k = 0; k < n; ++k)
                if (near[k] && active[k] && passes(k0 + k) &&
                    meets(o, {ax[k], ay[k]}, {bx[k], by[k]}, z0[k], z1[k], heightAt(k0 + k)))
                    multiply(k0 + k, o);
        }
    }
}

void OccluderSet::transmittance(int count, const RayColumns &rays, double receiverHeight,
                                const OccluderCandidates &candidates, double *v) const {
    for (int k = 0; k < count; ++k)
        if (rays.active[k]) v[k] = 1;
    forEachHit(
        count, rays, receiverHeight, candidates, [&](int k) { return v[k] != 0; },
        [&](int k, const Occluder &o) { v[k] *= o.transmittance(); });
}

void OccluderSet::transmittance(int count, const RayColumns &rays, double receiverHeight,
                                const OccluderCandidates &candidates, double *const v[3]) const {
    double *r = v[0], *g = v[1], *b = v[2];
    if (!tinted_) {
        transmittance(count, rays, receiverHeight, candidates, r);
        for (int k = 0; k < count; ++k)
            if (rays.active[k]) g[k] = b[k] = r[k];
        return;
    }
    channelTransmittance(count, rays, receiverHeight, candidates, v);
}

void OccluderSet::transmittanceFrom(int count, const RayColumns &rays, const double *heights,
                                    const OccluderCandidates &candidates,
                                    double *const v[3]) const {
    channelTransmittance(count, rays, heights, candidates, v);
}

template <typename Heights>
void OccluderSet::channelTransmittance(int count, const RayColumns &rays, Heights heightOf,
                                       const OccluderCandidates &candidates,
                                       double *const v[3]) const {
    double *r = v[0], *g = v[1], *b = v[2];
    for (int k = 0; k < count; ++k)
        if (rays.active[k]) r[k] = g[k] = b[k] = 1;
    forEachHit(
        count, rays, heightOf, candidates,
        [&](int k) { return r[k] != 0 || g[k] != 0 || b[k] != 0; },
        [&](int k, const Occluder &o) {
            r[k] *= o.channels[0];
            g[k] *= o.channels[1];
            b[k] *= o.channels[2];
        });
}

OccluderCandidates OccluderSet::candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin,
                                           Vector2 sigmaMax, double receiverHeight) const {
    OccluderCandidates c;
    candidates(pMin, pMax, sigmaMin, sigmaMax, receiverHeight, c);
    return c;
}

void OccluderSet::candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax,
                             double receiverHeight, OccluderCandidates &c) const {
    candidates(pMin, pMax, sigmaMin, sigmaMax, receiverHeight, receiverHeight, c);
}

void OccluderSet::candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax,
                             double lowest, double highest, OccluderCandidates &c) const {
    c.index.clear();
    // The objects whose bins the rays pass, then each by its own heights and bounds: a ray
    // from height h spans [max(b, h) - h, t - h] above it, within [max(b, highest) - highest,
    // t - lowest] for every h in [lowest, highest].
    c.all = !index_.query(pMin, pMax, sigmaMin, sigmaMax, tallestTop_ - lowest, c.index);
    if (c.all) {
        c.index.clear();
        return;
    }
    size_t kept = 0;
    for (const uint32_t k : c.index) {
        // Every ray's segment lies in the box of these two: rounding is monotone in each
        // operand, and the rays' segments are computed the same way (z >= 0).
        const Occluder &o = occluders_[k];
        if (o.top <= lowest) continue;
        const double z0 = std::max(o.bottom, highest) - highest, z1 = o.top - lowest;
        const Point2 lowA = pMin + sigmaMin * z0, lowB = pMin + sigmaMin * z1;
        const Point2 highA = pMax + sigmaMax * z0, highB = pMax + sigmaMax * z1;
        if (besideRect(occluders_[k].mask->bounds(), std::min(lowA.x, lowB.x),
                       std::max(highA.x, highB.x), std::min(lowA.y, lowB.y),
                       std::max(highA.y, highB.y)))
            continue;
        c.index[kept++] = k;
    }
    c.index.resize(kept);
}

double maskScaleFor(const Scene &scene, double outputScale, int64_t outputPixels) {
    double scale = std::max(outputScale, 1.0), area = 0;
    for (const auto &o : scene.objects()) {
        const double side = std::max(o.bounds.width, o.bounds.height);
        scale = std::min(scale, (kMaxMaskSide - 2) / side);
        area += o.bounds.width * o.bounds.height;
    }
    // All masks share one budget, which follows the output: many large objects, or objects
    // far larger than the output, are masked more coarsely, never beyond it.
    const double budget = std::min(double(kMaxMaskCells),
                                   std::max(double(kMinMaskBudget), 16.0 * double(outputPixels)));
    if (area > 0) scale = std::min(scale, std::sqrt(budget / area));
    return scale;
}

}  // namespace dlls
