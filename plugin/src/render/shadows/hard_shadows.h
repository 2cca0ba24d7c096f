// hard_shadows.h: visibility as an average of hard-shadow passes (accumulated hard shadows,
// after Heckbert & Herf), one pass per point of a 4-D low-discrepancy set over (pixel area x
// emitter ellipse).
//
// Pass n tests, for every pixel, the ray from one sub-pixel position toward one emitter point.
// With a distant emitter (alpha_e = 0) all rays of a pass are parallel and each object's
// shadow comes from one ShadowSweep (O(1) per pixel); with a finite emitter the rays fan out
// from the emitter point and each object's shadow comes from one RadialSweep (also O(1)). Work is
// confined to each object's shadow bounding box for that pass; pixels outside every box stay lit
// without being touched. Passes extend: adding passes continues the same sequence, so the
// estimate after K passes never depends on how the passes were grouped.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/parallel.h"
#include "light/light.h"
#include "render/base/work_counters.h"
#include "render/shadows/field_shadow_pass.h"
#include "render/shadows/occluder_field.h"
#include "render/shadows/sweep_buffers.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

class HardShadows {
  public:
    HardShadows(const TileWindow &region, int tileSize = 32);
    // Forgets every pass and covers `region` (reusing the buffers: a drag resets per frame).
    void reset(const TileWindow &region);
    static constexpr int kMaxPasses = 4096;

    // Adds passes [passes(), passes() + count). Returns false when progress() cancelled; the
    // sums are then partial and the object must be discarded.
    bool addPasses(const Light &light, const OccluderSet &occluders, const PixelGrid &grid,
                   int count, int threads, WorkCounters &work,
                   const std::function<bool(double)> &progress = nullptr);

    // Whether passes over many objects walk one occluder field (the default) or sweep each
    // object (the path smaller scenes take; tests compare the two): parallel rays from
    // kFieldObjects objects on, converging rays (a lamp) from kRadialFieldObjects on (their
    // field's lines agree among passes more than the sweeps do, so final's classification finds
    // fewer edges: they serve only where sweeping every object would cost too much).
    // fieldFrom: the object count from which both walk the field.
    static constexpr size_t kFieldObjects = 64, kRadialFieldObjects = 4096;
    // The farthest, in field cells, an object may lie from a lamp pass's centre for the field
    // (its lines are spaced by that distance: about eight lines per cell of it in all).
    static constexpr double kMaxRadialLineSpan = double(1 << 22);
    void setFieldPasses(bool on, size_t fieldFrom) {
        fieldPasses_ = on;
        fieldFrom_ = radialFieldFrom_ = fieldFrom;
    }
    void setFieldPasses(bool on) { fieldPasses_ = on; }

    int passes() const { return passes_; }
    // Passes in the mean visibility: all but the rim passes of a blurred light (those find
    // fringes; they would weight the emitter's edge eight times too much).
    int meanPasses() const { return meanPasses_; }
    const TileWindow &region() const { return region_; }
    // Mean visibility over the passes (1 where no pass found a shadow).
    float visibility(int i, int j) const {
        return meanPasses_ ? 1 - occlusion_[index(i, j)] / float(meanPasses_) : 1.0f;
    }
    // True when the passes disagree at (i, j): the pixel is in a penumbra or on an edge.
    bool mixed(int i, int j) const {
        const size_t k = index(i, j);
        const int n = shadowed_[k];
        return (n > 0 && n < passes_) || (n > 0 && low_[k] < high_[k]);
    }
    // The pixels that some pass did shadow work on, as a bounding window (maybe empty).
    const TileWindow &touched() const { return touched_; }
    // Tiles of the region inside some pass's shadow box.
    uint64_t shadowTileCount() const {
        return uint64_t(std::count(shadowTiles_.begin(), shadowTiles_.end(), uint8_t(1)));
    }

    // Largest displacement of a shadow edge, in pixels, between two emitter points.
    static double penumbraWidthPixels(const Light &light, const OccluderSet &occluders,
                                      double scale);
    // The n-th point of the pass sequence: sub-pixel offset and unit-disk emitter point
    // (passes [kRimPassesFrom, kRimPassesFrom + kRimPasses) lie on the emitter's rim).
    static constexpr int kRimPassesFrom = 8, kRimPasses = 8;
    static bool isRimPass(const Light &light, int n) {
        return light.hasBlur() && n >= kRimPassesFrom && n < kRimPassesFrom + kRimPasses;
    }
    static void passPoint(const Light &light, int n, double &ox, double &oy, Vector2 &disk);

    // Cells of occluder field a pass may sample, at most, at one cell per pixel
    // (times the cells per pixel of a finer field; beyond it, a pass falls back to one sweep
    // per object): the region's pixels four times over, and 4 M more.
    static int64_t maxFieldPixels(const TileWindow &region);

  private:
    // Passes [passes(), passes() + count) through one occluder field over the region
    // (render/shadows/field_shadow_pass.h), whatever the number of objects. False when the field
    // would exceed maxFieldPixels (nothing is added then) or progress() cancelled.
    bool addFieldPasses(const Light &light, const OccluderSet &occluders, const PixelGrid &grid,
                        int count, int threads, WorkCounters &work,
                        const std::function<bool(double)> &progress, bool &cancelled);
    // Marks the shadow tiles `box` (region pixels) meets; grows touched() to hold `span`.
    void markShadowTiles(const TileWindow &box, int tilesX);
    void touch(const TileWindow &span);
    // Adds one pass's transmittances v[0, n) of the region pixels from index `base` on.
    void accumulate(const float *v, size_t base, int n, bool inMean);
    // Passes [passes(), passes() + count) with all their sweeps built at once.
    bool addPassGroup(const Light &light, const OccluderSet &occluders, const PixelGrid &grid,
                      int count, int threads, WorkCounters &work,
                      const std::function<bool(double)> &progress);
    size_t index(int i, int j) const {
        return size_t(j - region_.y0) * size_t(region_.x1 - region_.x0) + size_t(i - region_.x0);
    }
    TileWindow region_;
    TileWindow touched_;
    int passes_ = 0, meanPasses_ = 0;
    int tileSize_;
    std::vector<float> occlusion_;     // sum over the mean's passes of 1 - V
    std::vector<uint8_t> low_, high_;  // min and max of V over shadowed passes (1/255 units)
    std::vector<uint16_t> shadowed_;   // passes with V < 1
    std::vector<uint8_t> shadowTiles_;
    // The last call's sweep tables, one set per sweep it built (render/shadows/sweep_buffers.h).
    std::vector<SweepBuffers> sweepBuffers_;
    // The occluder field of the last field passes, kept while the objects and the grid
    // stay (the passes of a drag's frames reuse it while it covers what they need).
    std::shared_ptr<const OccluderField> field_;
    uint64_t fieldSet_ = 0;
    PixelGrid fieldGrid_;
    std::vector<float> passVisibility_;  // one pass's transmittance over the region
    FieldPassBuffers fieldPassBuffers_;
    bool fieldPasses_ = true;
    size_t fieldFrom_ = kFieldObjects, radialFieldFrom_ = kRadialFieldObjects;
};

}  // namespace dlls
