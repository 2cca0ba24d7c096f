// occluders.h: the raised objects as binary masks (the 0.5 contour of their coverage,
// rasterized at mask resolution) and the exact shadow-segment test against them.
//
// An object occupying z in [b, b + h] with shape S blocks the ray from receiver point p (at
// height hr) with slope sigma iff the segment {p + (z - hr) sigma : z in [max(b, hr), b + h]}
// meets S. The segment is clipped to the object's bounds, so the cost stays bounded however
// long shadows grow (alpha_s -> 0), its last cell is tested first (most blocked rays end
// inside the shape), and it is walked on an 8x8-block grid that skips empty blocks and stops
// at full ones, with two reciprocals for the clip and both levels of the walk.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "scene/scene.h"

namespace dlls {

class OccluderMask {
  public:
    // Rasterizes object `index` of `scene` at `maskScale` pixels per canvas unit.
    OccluderMask(const Scene &scene, size_t index, double maskScale);

    // True when the canvas-space segment a -> b touches an inside cell.
    bool segmentHits(Point2 a, Point2 b) const;
    bool inside(Point2 p) const;

    const Rect &bounds() const { return bounds_; }
    double scale() const { return scale_; }  // mask cells per canvas unit
    bool cellAt(int i, int j) const { return cell(i, j); }
    const uint8_t *cellData() const { return cells_.data(); }  // row-major, 1 = inside
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    enum Block : uint8_t { kEmpty = 0, kMixed = 1, kFull = 2 };
    static constexpr int kBlock = 8;

    bool cell(int i, int j) const { return cells_[size_t(j) * width_ + i] != 0; }

    Rect bounds_;       // canvas-space rectangle the mask covers
    double scale_ = 1;  // mask pixels per canvas unit
    int width_ = 0, height_ = 0, blocksX_ = 0, blocksY_ = 0;
    std::vector<uint8_t> cells_;   // 1 = inside
    std::vector<uint8_t> blocks_;  // Block per 8x8 block
};

struct Occluder {
    double bottom = 0, top = 0;
    double transmittance = 0;  // 1 - opacity
    std::shared_ptr<const OccluderMask> mask;
};

// The objects that a bundle of rays can reach (by their masks' bounds), in scene order.
struct OccluderCandidates {
    bool all = true;  // more objects than fit: test every one
    uint32_t count = 0;
    std::array<uint16_t, 32> index{};
};

// Rays as columns: from (x[k], y[k]) on the receiver with slope (slopeX[k], slopeY[k]).
struct RayColumns {
    const double *x, *y, *slopeX, *slopeY;
    const bool *active;  // rays to trace
};

class OccluderSet {
  public:
    OccluderSet(const Scene &scene, double maskScale);

    // Fraction of light passing all objects along the ray from (p, receiverHeight) with slope
    // sigma. Objects entirely below the receiver do not count.
    double transmittance(Point2 p, Vector2 sigma, double receiverHeight = 0) const;
    // The same for `count` rays, testing only `candidates` (from candidates(): the result is
    // the single-ray one bit for bit); v[k] is set for the active rays.
    void transmittance(int count, const RayColumns &rays, double receiverHeight,
                       const OccluderCandidates &candidates, double *v) const;
    // The objects rays from points in [pMin, pMax] with slopes in [sigmaMin, sigmaMax] (per
    // axis) can reach.
    OccluderCandidates candidates(Point2 pMin, Point2 pMax, Vector2 sigmaMin, Vector2 sigmaMax,
                                  double receiverHeight) const;

    bool empty() const { return occluders_.empty(); }
    const std::vector<Occluder> &occluders() const { return occluders_; }
    double maskScale() const { return maskScale_; }

  private:
    std::vector<Occluder> occluders_;
    double maskScale_;
};

// The mask resolution for a render at `outputScale`: at least the output resolution, capped so
// that no mask exceeds kMaxMaskSide pixels per side.
inline constexpr int kMaxMaskSide = 8192;
double maskScaleFor(const Scene &scene, double outputScale);

}  // namespace dlls
