#include "render/shadows/hard_shadows.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include "render/base/footprint.h"
#include "render/base/sampler.h"
#include "render/shadows/field_shadow_pass.h"
#include "render/shadows/radial_sweep.h"
#include "render/shadows/shadow_sweep.h"

namespace dlls {

HardShadows::HardShadows(const TileWindow &region, int tileSize) : tileSize_(tileSize) {
    reset(region);
}

void HardShadows::reset(const TileWindow &region) {
    region_ = region;
    touched_ = {region.x0, region.y0, region.x0, region.y0};
    passes_ = 0;
    meanPasses_ = 0;
    const size_t n =
        size_t(std::max(0, region.x1 - region.x0)) * std::max(0, region.y1 - region.y0);
    occlusion_.assign(n, 0.0f);
    low_.assign(n, 255);
    high_.assign(n, 0);
    shadowed_.assign(n, 0);
    shadowTiles_.clear();
}

void HardShadows::passPoint(const Light &light, int n, double &ox, double &oy, Vector2 &disk) {
    // R_4 (Roberts) from the centre: pass 0 is the pixel centre and the emitter centre. The
    // same 4-D points with or without blur, so the passes are continuous as k -> 0. Passes
    // 8-15 put the emitter point on the rim instead (at the R_4 sub-pixel offsets): interior
    // points can leave a penumbra's outer fringe unseen (measured: up to 18 % of the emitter
    // hidden where 8 R_4 points all saw light, on the overhead spot's bottle), while a pixel no
    // rim point sees shadowed has less than 1.2 % of the emitter hidden (a chord missing eight
    // points 45 degrees apart). From pass 16 on, R_4 continues where it stopped.
    static constexpr double g4 = 1.16730397826141868425;
    auto frac = [](double v) { return v - std::floor(v); };
    ox = frac(0.5 + n / g4);
    oy = frac(0.5 + n / (g4 * g4));
    if (!light.hasBlur()) {
        disk = {0, 0};
        return;
    }
    if (isRimPass(light, n)) {
        const double angle = 2 * M_PI * (n - kRimPassesFrom + 0.5) / kRimPasses;
        disk = {std::cos(angle), std::sin(angle)};
        return;
    }
    const int m = n < kRimPassesFrom ? n : n - kRimPasses;
    disk = concentricDisk(frac(0.5 + m / (g4 * g4 * g4)), frac(0.5 + m / (g4 * g4 * g4 * g4)));
}

double HardShadows::penumbraWidthPixels(const Light &light, const OccluderSet &occluders,
                                        double scale) {
    if (!light.hasBlur()) return 0;
    const double k = std::max(light.params.blurA, light.params.blurB);
    return 2 * k * light.oneMinusAlphaE * occluders.tallestTop() / light.gelHeight * scale;
}

namespace {

struct PassObject {
    const Occluder *occluder;
    Rect shadow;                          // the object's shadow box for this pass (canvas)
    TileWindow pixels;                    // its pixels in the region
    std::unique_ptr<ShadowSweep> sweep;   // parallel rays (or a fan too narrow to matter)
    std::unique_ptr<RadialSweep> radial;  // rays fanning out from an emitter point
    // A shaped top has no one height to sweep: each pixel's ray meets its solid exactly
    // (the path a pass takes only when the field would exceed its budget).
    bool exact = false;
    Vector2 slope;  // the rays' w of slope(p) = w - a p
};

struct Pass {
    bool inMean = true;
    double ox = 0.5, oy = 0.5;
    Vector2 kappa;
    std::vector<PassObject> objects;
};

// The receiver points whose ray (slope w - a p) meets the box `b` at a height in [z0, z1]:
// p = (q - z w) / (1 - z a), extreme at the box corners and at z0, z1.
Rect shadowBox(const Rect &b, Vector2 w, double a, double z0, double z1) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (double z : {z0, z1})
        for (double qx : {b.x, b.x + b.width})
            for (double qy : {b.y, b.y + b.height}) {
                const double d = 1 - z * a;
                const double px = (qx - z * w.x) / d, py = (qy - z * w.y) / d;
                x0 = std::min(x0, px);
                y0 = std::min(y0, py);
                x1 = std::max(x1, px);
                y1 = std::max(y1, py);
            }
    return {x0, y0, x1 - x0, y1 - y0};
}

// Multiplies v[q] by o's transmittance where the canvas point (x0 + q dx, y)'s ray of slope
// w - a p meets o's solid (its exact test: the outline and the shaped top).
void exactRow(const Occluder &o, Vector2 w, double a, double x0, double dx, double y, int n,
              float *v) {
    const double z0 = std::max(o.bottom, 0.0), z1 = o.top;
    for (int q = 0; q < n; ++q) {
        if (v[q] == 0) continue;
        const Point2 p{x0 + q * dx, y};
        const Vector2 sigma = w - (p - Point2{0, 0}) * a;
        const Point2 from = p + sigma * z0, to = p + sigma * z1;
        if (o.mask->segmentHits(from, to) && o.reliefHits(from, to, z0, z1, 0))
            v[q] *= float(o.transmittance());
    }
}

}  // namespace

void HardShadows::markShadowTiles(const TileWindow &box, int tilesX) {
    for (int ty = (box.y0 - region_.y0) / tileSize_; ty <= (box.y1 - 1 - region_.y0) / tileSize_;
         ++ty)
        for (int tx = (box.x0 - region_.x0) / tileSize_;
             tx <= (box.x1 - 1 - region_.x0) / tileSize_; ++tx)
            shadowTiles_[size_t(ty) * tilesX + tx] = 1;
}

void HardShadows::touch(const TileWindow &span) {
    touched_ = emptyWindow(touched_) ? span : unite(touched_, span);
}

bool HardShadows::addPasses(const Light &light, const OccluderSet &occluders, const PixelGrid &grid,
                            int count, int threads, WorkCounters &work,
                            const std::function<bool(double)> &progress) {
    count = std::min(count, kMaxPasses - passes_);
    // Many objects walk one field (setFieldPasses); fewer sweep their own shadow boxes, which is
    // less work (the choice depends on the scene alone, never on the window, so tiles agree).
    const size_t objects = occluders.sourceSize();
    // (A profiled top has a height per cell, which only the field keeps.)
    if (fieldPasses_ &&
        (occluders.profiled() || objects >= (light.alphaE > 0 ? radialFieldFrom_ : fieldFrom_))) {
        bool cancelled = false;
        if (addFieldPasses(light, occluders, grid, count, threads, work, progress, cancelled))
            return true;
        if (cancelled) return false;
    }
    // In groups: a group's sweeps are alive together, and a lamp's radial tables can take
    // several MB per object and pass. Each pixel still sums its passes in order, so the
    // grouping changes no bit.
    constexpr int kGroup = 4;
    for (int done = 0; done < count; done += kGroup) {
        const int n = std::min(kGroup, count - done);
        std::function<bool(double)> groupProgress;
        if (progress) groupProgress = [&](double f) { return progress((done + f * n) / count); };
        if (!addPassGroup(light, occluders, grid, n, threads, work, groupProgress)) return false;
    }
    return true;
}

void HardShadows::accumulate(const float *v, size_t base, int n, bool inMean) {
    // A lit pass changes nothing (the sums start lit), so only shadowed pixels are written.
    for (int q = 0; q < n; ++q) {
        const float vi = v[q];
        if (vi == 1) continue;
        const size_t k = base + size_t(q);
        if (inMean) occlusion_[k] += 1 - vi;
        const uint8_t level = uint8_t(vi * 255 + 0.5f);
        low_[k] = std::min(low_[k], level);
        high_[k] = std::max(high_[k], level);
        ++shadowed_[k];
    }
}

int64_t HardShadows::maxFieldPixels(const TileWindow &region) {
    const int64_t pixels =
        int64_t(std::max(0, region.x1 - region.x0)) * int64_t(std::max(0, region.y1 - region.y0));
    return 4 * pixels + (int64_t(1) << 22);
}

bool HardShadows::addFieldPasses(const Light &light, const OccluderSet &occluders,
                                 const PixelGrid &grid, int count, int threads, WorkCounters &work,
                                 const std::function<bool(double)> &progress, bool &cancelled) {
    if (count <= 0 || emptyWindow(region_)) return true;
    struct FieldPass {
        bool inMean = true;
        PassRays rays;
        TileWindow span{0, 0, 0, 0};  // the pixels some object may shadow in this pass
    };
    std::vector<FieldPass> passes(static_cast<size_t>(count));
    std::vector<PassRays> rays;
    // A fan whose rays over the objects' whole extent stay within a twentieth of a field cell
    // of parallel is walked as parallel, with its slope at the extent's centre (so alpha_e -> 0
    // is continuous; the extent, not the window, decides, so tiles agree).
    const PixelGrid fieldGrid = fieldGridFor(occluders, grid);
    const Rect &extent = occluders.extent();
    const double top = occluders.tallestTop();
    const Point2 middle = extent.center();
    double convergence = light.alphaE / light.gelHeight;
    if (top * convergence * std::hypot(extent.width, extent.height) * fieldGrid.scale < 0.05)
        convergence = 0;
    for (int k = 0; k < count; ++k) {
        FieldPass &pass = passes[size_t(k)];
        Vector2 disk;
        passPoint(light, passes_ + k, pass.rays.ox, pass.rays.oy, disk);
        pass.inMean = !isRimPass(light, passes_ + k);
        const Point2 at = convergence > 0 || light.alphaE == 0 ? Point2{0, 0} : middle;
        pass.rays.slope = light.slope(at, light.kappaFromDisk(disk));
        pass.rays.convergence = convergence;
        rays.push_back(pass.rays);
        // Converging lines are spaced by the farthest an object lies from their centre: a
        // centre near the view with objects far beyond it would ask for more lines than the
        // window has pixels; such a pass sweeps each object instead.
        if (convergence > 0) {
            const Point2 c{pass.rays.slope.x / convergence, pass.rays.slope.y / convergence};
            const double far =
                std::max({std::abs(extent.x - c.x), std::abs(extent.x + extent.width - c.x),
                          std::abs(extent.y - c.y), std::abs(extent.y + extent.height - c.y)});
            if (far * fieldGrid.scale / (1 - top * convergence) > kMaxRadialLineSpan) return false;
        }
    }
    const TileWindow box = fieldBoxFor(occluders, fieldGrid, grid, region_, rays);
    const double density = fieldGrid.scale / grid.scale;  // field cells per pixel, per axis
    if (double(box.x1 - box.x0) * double(box.y1 - box.y0) >
        double(maxFieldPixels(region_)) * std::max(1.0, density * density))
        return false;
    const bool reuse = field_ && fieldSet_ == occluders.id() &&
                       fieldGrid_.scale == fieldGrid.scale && field_->box().x0 <= box.x0 &&
                       field_->box().y0 <= box.y0 && field_->box().x1 >= box.x1 &&
                       field_->box().y1 >= box.y1;
    if (!reuse && !emptyWindow(box)) {
        // Built for shadows of this length in any direction when that fits: a drag that turns
        // the shadows reuses it frame after frame.
        double longest = 0;
        for (const PassRays &r : rays) longest = std::max(longest, length(r.slope));
        PassRays turned[2];
        turned[0].slope = {longest, longest};
        turned[1].slope = {-longest, -longest};
        const TileWindow anyDirection =
            fieldBoxFor(occluders, fieldGrid, grid, region_, {turned[0], turned[1]});
        const bool fits =
            convergence == 0 &&
            double(anyDirection.x1 - anyDirection.x0) * double(anyDirection.y1 - anyDirection.y0) <=
                double(maxFieldPixels(region_)) * std::max(1.0, density * density);
        field_ = std::make_shared<const OccluderField>(occluders, fieldGrid,
                                                       fits ? anyDirection : box, threads);
        fieldSet_ = occluders.id();
        fieldGrid_ = fieldGrid;
        ++work.shadowSweeps;
    }

    const int tilesX = (region_.x1 - region_.x0 + tileSize_ - 1) / tileSize_;
    const int tilesY = (region_.y1 - region_.y0 + tileSize_ - 1) / tileSize_;
    shadowTiles_.resize(size_t(tilesX) * tilesY, 0);
    TileWindow span{region_.x1, region_.y1, region_.x0, region_.y0};
    for (FieldPass &pass : passes) {
        TileWindow &own = pass.span;
        own = {region_.x1, region_.y1, region_.x0, region_.y0};
        for (const Occluder &o : occluders.occluders()) {
            const Rect shadow = shadowBox(o.mask->bounds(), pass.rays.slope, pass.rays.convergence,
                                          o.bottom, o.top);
            const TileWindow b = pixelsCovering(shadow, grid, region_);
            if (emptyWindow(b)) continue;
            own = unite(own, b);
            markShadowTiles(b, tilesX);
        }
        span = unite(span, own);
    }
    for (const FieldPass &pass : passes) meanPasses_ += pass.inMean;
    passes_ += count;
    work.hardPasses += uint64_t(count);
    if (span.x0 >= span.x1) return true;  // no pass casts anything here
    touch(span);
    for (int k = 0; k < count; ++k) {
        const FieldPass &pass = passes[size_t(k)];
        if (pass.span.x0 >= pass.span.x1 || !field_) continue;
        // Only the receivers some object can shadow in this pass.
        const TileWindow &receivers = pass.span;
        const int width = receivers.x1 - receivers.x0;
        passVisibility_.resize(size_t(width) * size_t(receivers.y1 - receivers.y0));
        fieldShadowPass(*field_, fieldGrid_, occluders, grid, receivers, pass.rays, threads,
                        fieldPassBuffers_, passVisibility_.data());
        parallelTiles(
            {0, receivers.y0, 1, receivers.y1}, 16, threads,
            [&](const TileWindow &t) {
                for (int j = t.y0; j < t.y1; ++j) {
                    accumulate(&passVisibility_[size_t(j - receivers.y0) * size_t(width)],
                               index(receivers.x0, j), width, pass.inMean);
                }
            },
            nullptr);
        if (progress && progress(double(k + 1) / count)) {
            cancelled = true;
            return false;
        }
    }
    return true;
}

bool HardShadows::addPassGroup(const Light &light, const OccluderSet &occluders,
                               const PixelGrid &grid, int count, int threads, WorkCounters &work,
                               const std::function<bool(double)> &progress) {
    if (count <= 0 || emptyWindow(region_)) return true;
    const bool parallelRays = light.alphaE == 0;
    const double a = light.alphaE / light.gelHeight;
    const int first = passes_;
    std::vector<Pass> passes(count);
    TileWindow span{region_.x1, region_.y1, region_.x0, region_.y0};
    const int tilesX = (region_.x1 - region_.x0 + tileSize_ - 1) / tileSize_;
    const int tilesY = (region_.y1 - region_.y0 + tileSize_ - 1) / tileSize_;
    shadowTiles_.resize(size_t(tilesX) * tilesY, 0);
    struct Build {
        PassObject *object;
        Vector2 slope;
    };
    std::vector<Build> builds;
    for (int k = 0; k < count; ++k) {
        Pass &pass = passes[k];
        Vector2 disk;
        passPoint(light, first + k, pass.ox, pass.oy, disk);
        pass.inMean = !isRimPass(light, first + k);
        meanPasses_ += pass.inMean;
        pass.kappa = light.kappaFromDisk(disk);
        // slope(p) = w - a p
        const Vector2 w = light.slope({0, 0}, pass.kappa);
        pass.objects.reserve(occluders.occluders().size());
        for (const Occluder &o : occluders.occluders()) {
            const Rect shadow = shadowBox(o.mask->bounds(), w, a, o.bottom, o.top);
            const TileWindow box = pixelsCovering(shadow, grid, region_);
            if (emptyWindow(box)) continue;
            pass.objects.push_back({&o, shadow, box, nullptr, nullptr, false, {}});
            span = unite(span, box);
            markShadowTiles(box, tilesX);
        }
        for (PassObject &po : pass.objects) builds.push_back({&po, w});
    }
    passes_ += count;
    work.hardPasses += uint64_t(count);
    if (span.x0 >= span.x1) return true;  // no pass casts anything here
    touch(span);
    if (sweepBuffers_.size() < builds.size()) sweepBuffers_.resize(builds.size());
    parallelTiles(
        {0, 0, 1, int(builds.size())}, 1, threads,
        [&](const TileWindow &t) {
            for (int b = t.y0; b < t.y1; ++b) {
                PassObject &po = *builds[b].object;
                const Occluder &o = *po.occluder;
                const Rect pixels{grid.origin.x + po.pixels.x0 / grid.scale,
                                  grid.origin.y + po.pixels.y0 / grid.scale,
                                  (po.pixels.x1 - po.pixels.x0) / grid.scale,
                                  (po.pixels.y1 - po.pixels.y0) / grid.scale};
                const Vector2 w = builds[b].slope;
                if (o.relief) {
                    po.exact = true;
                    po.slope = w;
                    continue;
                }
                // A fan whose rays over the whole shadow box stay within a twentieth of a mask
                // cell of parallel is swept as parallel (also keeps alpha_e -> 0 continuous).
                // The test and the slope use the whole box, not the region's part of it, so
                // any window split gives the same answer.
                const Rect &shadow = po.shadow;
                const double diagonal = std::hypot(shadow.width, shadow.height);
                if (parallelRays || o.top * a * diagonal * o.mask->scale() < 0.05) {
                    const Point2 mid{shadow.x + shadow.width / 2, shadow.y + shadow.height / 2};
                    const Vector2 v = w - (mid - Point2{0, 0}) * a;
                    // The canvas cells this pass's segments from the object's pixels reach.
                    const double z0 = o.bottom, z1 = o.top;
                    const Rect reach{pixels.x + std::min(z0 * v.x, z1 * v.x),
                                     pixels.y + std::min(z0 * v.y, z1 * v.y),
                                     pixels.width + std::abs((z1 - z0) * v.x),
                                     pixels.height + std::abs((z1 - z0) * v.y)};
                    po.sweep = std::make_unique<ShadowSweep>(*o.mask, v, &reach, &sweepBuffers_[b]);
                    continue;
                }
                // Rays converge on c = w / a: segments from the box lie in the box scaled
                // about c by 1 - z a for z in [bottom, top].
                const Point2 c{w.x / a, w.y / a};
                double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
                for (const double f : {1 - o.top * a, 1 - o.bottom * a})
                    for (const double x : {pixels.x, pixels.x + pixels.width})
                        for (const double y : {pixels.y, pixels.y + pixels.height}) {
                            const double qx = c.x + (x - c.x) * f, qy = c.y + (y - c.y) * f;
                            x0 = std::min(x0, qx);
                            y0 = std::min(y0, qy);
                            x1 = std::max(x1, qx);
                            y1 = std::max(y1, qy);
                        }
                const Rect reach{x0, y0, x1 - x0, y1 - y0};
                po.radial = std::make_unique<RadialSweep>(*o.mask, c, a, &reach, &sweepBuffers_[b]);
            }
        },
        nullptr);
    work.shadowSweeps += builds.size();

    const int spanWidth = span.x1 - span.x0;
    const bool finished = parallelTiles(
        {0, span.y0, 1, span.y1}, 4, threads,
        [&](const TileWindow &t) {
            std::vector<float> v(static_cast<size_t>(spanWidth));
            for (int j = t.y0; j < t.y1; ++j) {
                for (const Pass &pass : passes) {
                    // The columns this pass's objects can shadow on row j.
                    int lo = span.x1, hi = span.x0;
                    for (const PassObject &po : pass.objects)
                        if (j >= po.pixels.y0 && j < po.pixels.y1) {
                            lo = std::min(lo, po.pixels.x0);
                            hi = std::max(hi, po.pixels.x1);
                        }
                    if (lo >= hi) continue;
                    std::fill(v.begin() + (lo - span.x0), v.begin() + (hi - span.x0), 1.0f);
                    for (const PassObject &po : pass.objects) {
                        if (j < po.pixels.y0 || j >= po.pixels.y1) continue;
                        const Occluder &o = *po.occluder;
                        const double y = grid.origin.y + (j + pass.oy) / grid.scale;
                        float *row = &v[size_t(po.pixels.x0 - span.x0)];
                        const int n = po.pixels.x1 - po.pixels.x0;
                        const double x0 = grid.origin.x + (po.pixels.x0 + pass.ox) / grid.scale;
                        // Rows beyond the sweep's lines are rejected inside; stay in range:
                        // |coordinates| < 1e9 holds for any window of the pixel budget.
                        if (po.exact)
                            exactRow(o, po.slope, parallelRays ? 0.0 : a, x0, 1 / grid.scale, y, n,
                                     row);
                        else if (po.sweep)
                            po.sweep->hitRow(x0, 1 / grid.scale, y, n, o.bottom, o.top,
                                             float(o.transmittance()), row);
                        else
                            po.radial->hitRow(x0, 1 / grid.scale, y, n, o.bottom, o.top,
                                              float(o.transmittance()), row);
                    }
                    accumulate(&v[size_t(lo - span.x0)], index(lo, j), hi - lo, pass.inMean);
                }
            }
        },
        progress);
    for (size_t b = 0; b < builds.size(); ++b) {
        PassObject &po = *builds[b].object;
        if (po.sweep) po.sweep->release(sweepBuffers_[b]);
        if (po.radial) po.radial->release(sweepBuffers_[b]);
    }
    return finished;
}

}  // namespace dlls
