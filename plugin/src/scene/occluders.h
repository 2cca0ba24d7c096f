// occluders.h: the raised objects as masks that keep their outlines to a sub-pixel, and the
// exact shadow-segment test against them.
//
// A mask has cells at mask resolution: empty, full, or crossed by the outline, and then
// split into sub-cells holding half-planes fitted to Cairo's anti-aliased coverage
// (scene/edge_cells.h), so the outline is kept to a few hundredths of a cell rather than
// rounded to whole cells (a union of cells swept along a ray sticks out of the true outline
// by up to half a cell). A binary view (the 0.5 contour of each cell's coverage) serves the
// sweeps of the hard-shadow passes, which sample cell centres and so carry no outward bias.
//
// An object occupying z in [b, b + h] with shape S blocks the ray from receiver point p (at
// height hr) with slope sigma iff the segment {p + (z - hr) sigma : z in [max(b, hr), b + h]}
// meets S. The segment is clipped to the object's bounds, so the cost stays bounded however
// long shadows grow (alpha_s -> 0), its end point is tested first (most blocked rays end
// inside the shape), and it is walked on an 8x8-block grid that skips empty blocks and stops
// at full ones, with two reciprocals for the clip and both levels of the walk.

#pragma once

#include <cairo.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "scene/edge_cells.h"
#include "scene/occluder_index.h"
#include "scene/packed_edge_cells.h"
#include "scene/relief.h"
#include "scene/scene.h"

namespace dlls {

class OccluderMask {
  public:
    // Draws the shape's coverage into `cr` for a grid of `grid.scale` pixels per canvas unit,
    // pixel (x0, y0) at the surface origin.
    using DrawShape = std::function<void(cairo_t *cr, const PixelGrid &grid, int x0, int y0)>;

    // Rasterizes object `index` of `scene` at `maskScale` cells per canvas unit. Without
    // `outlines` only the binary view is built (all the sweeps read; the exact tests then see
    // whole cells).
    OccluderMask(const Scene &scene, size_t index, double maskScale, bool outlines = true);
    // The shape `draw` draws, which lies inside `inkBounds`.
    OccluderMask(const Rect &inkBounds, double maskScale, const DrawShape &draw,
                 bool outlines = true);

    // True when the canvas-space segment a -> b meets the shape.
    bool segmentHits(Point2 a, Point2 b) const;
    bool inside(Point2 p) const;
    // Whether the piece of a -> b inside cell (i, j) meets the shape (a test's brute force).
    bool cellMeetsSegment(int i, int j, Point2 a, Point2 b) const;

    const Rect &bounds() const { return bounds_; }
    double scale() const { return scale_; }  // mask cells per canvas unit
    // The binary view: the 0.5 contour of each cell's coverage.
    bool cellAt(int i, int j) const { return cells_[size_t(j) * width_ + i] != 0; }
    const uint8_t *cellData() const { return cells_.data(); }  // row-major, 1 = inside
    // The binary view at canvas point p (false outside the mask).
    bool binaryAt(Point2 p) const {
        const double x = (p.x - bounds_.x) * scale_, y = (p.y - bounds_.y) * scale_;
        if (!(x >= 0 && y >= 0 && x < width_ && y < height_)) return false;
        return cellAt(int(x), int(y));
    }
    int width() const { return width_; }
    int height() const { return height_; }
    size_t edgeCells() const { return edges_.size(); }  // cells kept with their outline
    size_t bytes() const;  // what the mask holds

  private:
    enum Block : uint8_t { kEmpty = 0, kMixed = 1, kFull = 2 };
    static constexpr int kBlock = 8;

    // The outline's sub-cells of cell (i, j); false when the cell is empty or full.
    bool edgeCell(int i, int j, EdgeCellView &view) const {
        const size_t b = size_t(j / kBlock) * blocksX_ + size_t(i / kBlock);
        const uint64_t bits = edgeBits_[b];
        const int bit = (j % kBlock) * kBlock + i % kBlock;
        if (!((bits >> bit) & 1)) return false;
        const uint64_t below = bit ? bits & (~uint64_t(0) >> (64 - bit)) : 0;
        view = {&edges_, edgeBase_[b] + size_t(__builtin_popcountll(below))};
        return true;
    }
    // Whether the piece t in [ta, tb] of `ray` meets cell (i, j).
    bool cellMeets(int i, int j, const CellRay &ray, double ta, double tb) const;
    bool insideCell(int i, int j, double x, double y) const;  // (x, y) in cell units
    // oneBand: the whole mask in one raster (one draw), instead of bands of rows.
    void build(const Rect &inkBounds, const DrawShape &draw, bool outlines, bool oneBand = false);

    Rect bounds_;       // canvas-space rectangle the mask covers
    double scale_ = 1;  // mask cells per canvas unit
    int width_ = 0, height_ = 0, blocksX_ = 0, blocksY_ = 0;
    std::vector<uint8_t> cells_;      // 1 = coverage >= 1/2
    std::vector<uint8_t> blocks_;     // Block per 8x8 block (exact states)
    std::vector<uint64_t> edgeBits_;  // per block: which of its cells the outline crosses
    std::vector<uint32_t> edgeBase_;  // per block: its first cell in edges_
    PackedEdgeCells edges_;           // block by block, cells row-major within a block
};

struct Occluder {
    uint32_t object = 0;  // index in the scene's objects
    double bottom = 0, top = 0;  // top: the highest point (of a profiled top too)
    // Per channel (linear RGB): 1 - opacity, data-transmittance's grey or colour; the three
    // equal unless the object is tinted (never in a channel's set, forChannel).
    std::array<double, 3> channels{0, 0, 0};
    // What a scalar test multiplies by (sets that are not tinted: every channel's).
    double transmittance() const { return channels[0]; }
    std::shared_ptr<const OccluderMask> mask;
    // A profiled top (scene/relief.h); null for a flat prism. The solid is then the points over
    // the mask at heights in [bottom, relief->heightAt(x)].
    std::shared_ptr<const Relief> relief;
    // Whether the ray piece a -> b (heights za -> zb) meets the solid, given that a -> b meets
    // the mask; `skip`: the march ignores the first `skip` canvas units from a (a receiver on
    // this object's own surface does not shadow itself).
    bool reliefHits(Point2 a, Point2 b, double za, double zb, double skip) const;
};

// The objects that a bundle of rays can reach (by their masks' bounds), in scene order.
struct OccluderCandidates {
    bool all = true;  // test every object (the default, and the answer to unbounded rays)
    std::vector<uint32_t> index;
};

// Rays as columns: from (x[k], y[k]) on the receiver with slope (slopeX[k], slopeY[k]).
struct RayColumns {
    const double *x, *y, *slopeX, *slopeY;
    const bool *active;  // rays to trace
};

class OccluderSet {
  public:
    // outlines: masks with sub-pixel outlines (exact tests); without, the sweeps' binary view
    // alone (draft and preview).
    OccluderSet(const Scene &scene, double maskScale, bool outlines = true);

    // Fraction of light passing all objects along the ray from (p, receiverHeight) with slope
    // sigma. Objects entirely below the receiver do not count.
    double transmittance(Point2 p, Vector2 sigma, double receiverHeight = 0) const;
    // The same for `count` rays, testing only `candidates` (from candidates(): the result is
    // the single-ray one bit for bit); v[k] is set for the active rays.
    void transmittance(int count, const RayColumns &rays, double receiverHeight,
                       const OccluderCandidates &candidates, double *v) const;
    // The same per channel, v[c][k] (the three equal in a set that is not tinted): one walk
    // of each ray for the three, ended once no channel passes.
    void transmittance(int count, const RayColumns &rays, double receiverHeight,
                       const OccluderCandidates &candidates, double *const v[3]) const;
    // The same per channel for rays from their own receiver heights, heights[k] (receivers on
    // shaped tops: each ray starts on its surface).
    void transmittanceFrom(int count, const RayColumns &rays, const double *heights,
                           const OccluderCandidates &candidates, double *const v[3]) const;
    // The objects rays from points in [pMin, pMax] with slopes in [sigmaMin, sigmaMax] (per
    // axis) can reach.
    OccluderCandidates candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax,
                                  double receiverHeight) const;
    // The same into `out`, reusing its storage (a sampler asks once per batch of rays).
    void candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax,
                    double receiverHeight, OccluderCandidates &out) const;
    // The same for receivers at heights in [lowest, highest].
    void candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax, double lowest,
                    double highest, OccluderCandidates &out) const;

    // Whether some object transmits the three channels differently (coloured shadows: the
    // hard-shadow passes then run per channel, on forChannel's sets).
    bool tinted() const { return tinted_; }
    // Whether some object has a profiled top (the hard-shadow passes then walk the field,
    // which reads each cell's own top).
    bool profiled() const { return profiled_; }
    // The same objects (the same masks) with every tinted object transmitting its channel c
    // (0, 1, 2): renders of each channel alone give coloured shadows exactly.
    std::shared_ptr<const OccluderSet> forChannel(int c) const;
    // The objects whose scene index `casts` marks (the same masks): a light's own shadows.
    std::shared_ptr<const OccluderSet> subset(const std::vector<bool> &casts) const;

    bool empty() const { return occluders_.empty(); }
    // The objects of the set forChannel made this one from (else this set's): a tinted light's
    // three channels take the same path through the passes, whatever glass each leaves out.
    size_t sourceSize() const { return sourceSize_ ? sourceSize_ : occluders_.size(); }
    // Unique to this set's contents in the process (a derived set gets its own): what caches
    // of things made from the set are keyed by, never its address.
    uint64_t id() const { return id_; }
    const std::vector<Occluder> &occluders() const { return occluders_; }
    double maskScale() const { return maskScale_; }
    // The union of the masks' bounds (empty when there are no objects) and the tallest top.
    const Rect &extent() const { return extent_; }
    double tallestTop() const { return tallestTop_; }

  private:
    void buildIndex();
    // Calls multiply(k, o) for each object o that ray k meets while passes(k), in scene order.
    // heights: one receiver height (a double) for every ray, or one per ray (const double *).
    template <typename Heights, typename Passes, typename Multiply>
    void forEachHit(int count, const RayColumns &rays, Heights heightOf,
                    const OccluderCandidates &candidates, Passes &&passes,
                    Multiply &&multiply) const;
    template <typename Heights>
    void channelTransmittance(int count, const RayColumns &rays, Heights heightOf,
                              const OccluderCandidates &candidates, double *const v[3]) const;
    std::vector<Occluder> occluders_;
    double maskScale_;
    double tallestTop_ = 0;
    Rect extent_;
    bool tinted_ = false, profiled_ = false;
    size_t sourceSize_ = 0;  // forChannel's source's size (0: none)
    OccluderIndex index_;  // over the masks' bounds
    uint64_t id_;
};

// The mask resolution for a render at `outputScale` of an output of outputPixels (the canvas at
// that scale, so that every window of it masks alike): at least the output resolution, capped so
// that no mask exceeds kMaxMaskSide pixels per side and all masks together 16 cells per output
// pixel (at least kMinMaskBudget, at most kMaxMaskCells).
inline constexpr int kMaxMaskSide = 8000;  // x kSubcells fits a Cairo surface
inline constexpr int64_t kMaxMaskCells = int64_t(1) << 27;
inline constexpr int64_t kMinMaskBudget = int64_t(1) << 22;
// Cells of all profiled objects' height fields together (at most twice the mask resolution).
inline constexpr int64_t kMaxReliefCells = int64_t(1) << 24;
double maskScaleFor(const Scene &scene, double outputScale,
                    int64_t outputPixels = int64_t(1) << 30);

}  // namespace dlls
