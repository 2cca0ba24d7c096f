// penumbra_sampler.h: final's and progressive refinement's per-pixel samples where the
// full-resolution passes disagree. classify() marks those pixels (dilated by the gap a fringe
// can hide between emitter points) in 32 x 32 tiles on the global grid; each sample() is a
// batch of the reference estimator's own samples with exact segment tests, summed per pixel
// (render/sampling/penumbra_sums.h) in an order that depends on neither tiling nor threads.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "render/base/render_inputs.h"
#include "render/base/work_counters.h"
#include "render/sampling/penumbra_sums.h"
#include "render/shadows/shadow_layer.h"
#include "render/unshadowed/gel_filter.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

// How far classification grows the pixels where K passes disagree: over the fringe of a
// penumbra that no pass's emitter point reached (edges move at most w = penumbraWidthPixels
// over the emitter, K points leave gaps of about w / K along it; what no point saw hides less
// than about 1/K of the emitter; the rim passes bound it to a sliver), plus one pixel for the
// sweeps' digital lines. Measured on the poster with 8 interior passes: growing by w K^(-2/3)
// instead (24 % more penumbra pixels) changed no error digit.
// Beyond this, the gap between neighbouring passes' shadows is so wide that the passes say
// little: every pixel is sampled instead (bounded by the window, and window independent).
inline constexpr int kMaxClassifyRadius = 64;

// The classification's dilation radius, or kSampleEverywhere.
inline constexpr int kSampleEverywhere = -1;
inline int classifyRadius(const Light &light, const OccluderSet &occluders, double scale,
                          int passes) {
    const double w = HardShadows::penumbraWidthPixels(light, occluders, scale);
    const double radius = 1 + std::ceil(w / std::max(1, passes));
    return radius <= kMaxClassifyRadius ? int(radius) : kSampleEverywhere;
}

// What weighs a pixel's error estimate: E0 from the kept filter (gel) and geometry (asked only
// when samples are taken), or the window's E0 a one-shot final already wrote.
struct PenumbraWeights {
    const FilteredGel *gel = nullptr;
    std::function<const GeometryField &()> geometry;
    const float *e0Image = nullptr;  // (when gel is null) rows e0RowFloats apart
    int64_t e0RowFloats = 0;
};

class PenumbraSampler {
  public:
    // Marks the pixels where the layer's passes (any channel's) disagree; once per set of
    // passes (unclassify() asks again).
    void classify(const RenderInputs &in, const ShadowLayer &layer);
    // A batch of up to `cap` samples per marked pixel (adaptive: within `budget` samples, the
    // tiles without an estimate first, then those whose samples remove the most squared
    // error). Throws Error(Cancelled) when in.progress asks (the pixels are then marked anew).
    void sample(const RenderInputs &in, const ShadowLayer &layer, const PenumbraWeights &weights,
                int cap, int budget, bool adaptive, WorkCounters &work, double progressFrom);

    // The passes changed: classify again (the tiles stay until then), or forget them too.
    void unclassify() { classified_ = false; }
    void invalidate() {
        classified_ = false;
        tiles_.clear();
    }
    // The same pixels, their samples from zero (the light's gel changed).
    void restart();

    bool classified() const { return classified_; }
    bool empty() const { return tiles_.empty(); }
    bool converged() const;
    // The pixels classify() looked at: the passes' touched window grown by its dilation.
    const TileWindow &window() const { return window_; }
    // Per pixel of the layer's region (row-major): its slot, -1 outside the marked pixels.
    const int32_t *slots(size_t regionIndex) const { return &slot_[regionIndex]; }
    int samplesIn(int32_t slot) const { return slotSamples_[size_t(slot)]; }
    const PenumbraSums &sums(int32_t slot) const { return sums_[size_t(slot)]; }
    // The most samples a pixel has, the pixels, the largest tile error estimate.
    void addTo(PassReport &report) const;

  private:
    struct Tile {
        std::vector<uint32_t> pixels;  // indices into the hard-shadow region
        int samples = 0;
        double error = 0;  // RMS error estimate at errorSamples samples
        int errorSamples = 0;
        bool converged = false;
    };
    bool classified_ = false;
    TileWindow window_{0, 0, 0, 0};
    std::vector<Tile> tiles_;
    std::unique_ptr<PenumbraSums[]> sums_;  // per marked pixel
    std::vector<int32_t> slot_;             // region pixel -> sums_ slot, -1 outside penumbrae
    std::vector<int32_t> slotSamples_;      // samples in each slot's sums
    size_t cursor_ = 0;                     // round-robin start among active tiles
};

}  // namespace dlls
