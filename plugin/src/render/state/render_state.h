// render_state.h: the state the fast quality levels and progressive refinement build, over
// caches that each gesture invalidates only as far as it must: the unshadowed light's parts,
// two ShadowLayers of hard-shadow passes (render/shadows/shadow_layer.h: full resolution and
// coarse), a PenumbraSampler (render/sampling/penumbra_sampler.h: the marked pixels and their
// samples), a RatioWriter (ratio_writer.h: the held ratio over E0, row by row) and a
// ProgressiveScheduler (progressive_scheduler.h: advance()'s timed passes). Its public steps
// are what the levels and the scheduler compose (the levels are functions side by side,
// render/levels/quality_levels.h, the reference among them; the state never calls them); its
// own files: render_state.cpp (the caches) and composition.cpp (the writes, kept or band by
// band).
//
//   E(p) = E0(p) R(p),  E0 = I_c N Gbar(p) F0(p)  (render/unshadowed/geometry_field.h,
//   gel_filter.h)
//
// R is the shadow ratio (Heitz et al. 2018: analytic unshadowed light times a stochastic
// shadow ratio, so noise appears only inside shadows):
//   draft      R = one hard-shadow pass (pixel centre, emitter centre) on a half-resolution
//              grid, interpolated
//   preview    R = mean of 8 hard-shadow passes over pixel area x emitter,
//              on the half-resolution grid, interpolated
//   final      16 full-resolution passes (8 interior emitter points, 8 on its rim) classify
//              pixels; where they disagree (penumbrae, edges; dilated) R = sum f G V / sum f G
//              over per-pixel samples with exact segment tests, the reference estimator's own
//              samples; elsewhere R is the (unanimous) passes' value
//   progressive  pass 1 = preview (or, when it would overrun the pass, the draft's one pass and
//              the rest of the preview next), then 16 full-resolution passes + classification, then
//              bounded batches of penumbra samples per 32 x 32 tile until, from 64 samples on,
//              each tile's error estimate (the change of its estimate since half as many
//              samples, scaled by the N^-3/4 convergence of QMC on an edge) is below 1/4 of an
//              8-bit level; once every tile has an estimate, batches go to the tiles whose
//              samples remove the most squared error
//
// Cache keys: render/base/cache_keys.h.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "image/gel.h"
#include "light/light.h"
#include "render/base/cache_keys.h"
#include "render/base/quality.h"
#include "render/base/render_inputs.h"
#include "render/base/work_counters.h"
#include "render/sampling/penumbra_sampler.h"
#include "render/sampling/penumbra_sums.h"
#include "render/shadows/hard_shadows.h"
#include "render/shadows/shadow_layer.h"
#include "render/state/progressive_scheduler.h"
#include "render/state/ratio_writer.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/gel_filter.h"
#include "render/unshadowed/geometry_field.h"
#include "render/unshadowed/unshadowed_image.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

inline constexpr int kPreviewPasses = 8, kClassifyPasses = 16;
// Draft and preview take their hard-shadow passes on a grid this many times coarser and
// interpolate the visibility bilinearly (shadow edges soften by about one output pixel).
inline constexpr int kCoarseFactor = 2;
// Shadows whose penumbra is narrower than this many output pixels are previewed as a final with
// fewer passes and samples (kPreviewPasses full-resolution passes classify, the edge pixels take
// kSharpPreviewSamples exact samples): their edges are sharp, and the coarse grid would spread
// each over two pixels and misplace it by up to a mask cell (10 % relative RMSE on small blocks
// under a hard sun, against 5 %).
inline constexpr double kSharpPenumbraPixels = 1;
inline constexpr int kSharpPreviewSamples = 16;

// What a light's unshadowed irradiance E0 is made of in one view: the gel filter (or its
// coarser stand-in while the full one is built), the geometry field, and E0 itself.
struct UnshadowedParts {
    std::optional<GelKey> gelKey;
    // The buffers of the filter a gesture replaces, for the next (declared before gel: the
    // filter gives them back when destroyed).
    FilteredGel::Storage gelStorage;
    std::unique_ptr<FilteredGel> gel;      // the filter E0 uses now
    std::unique_ptr<FilteredGel> fullGel;  // the full-resolution filter being built
    std::optional<GeometryKey> geometryKey;
    std::unique_ptr<GeometryField> geometry;
    // Builds of gel and geometry so far: E0 is current while both and the scale match.
    uint64_t gelBuilds = 0, geometryBuilds = 0;
    struct Key {
        uint64_t gel, geometry;
        double scale;
        bool operator==(const Key &) const = default;
    };
    std::optional<Key> unshadowedKey;
    UnshadowedImage unshadowed;
};

class RenderState {
  public:
    RenderState() : e0_(std::make_unique<UnshadowedParts>()) {}

    // One bounded progressive pass; writes the current estimate. (One call at a level is the
    // level's own function, render/levels/quality_levels.h, composing the steps below.)
    PassReport advance(const RenderInputs &in, float *out, int64_t rowFloats, WorkCounters &work) {
        return scheduler_.pass(*this, in, out, rowFloats, work);
    }

    // The steps the levels compose, in the order a level takes them.
    //
    // How a changed gel filter starts: at full resolution now, or with a coarser stand-in
    // (twice coarser for draft, four times for a progressive pass's first image) until
    // refineGel() completes the full one.
    // (None: no filter is kept; a oneShot call filters band by band.)
    enum class GelStart { Full, Preview, FirstLook, None };
    // Brings the caches to the light and view of `in` (each only as far as it changed).
    void sync(const RenderInputs &in, WorkCounters &work, GelStart gelStart);
    bool hasOccluders(const RenderInputs &in) const {
        return in.occluders && !in.occluders->empty();
    }
    // Shadows whose penumbra is narrower than kSharpPenumbraPixels (a preview takes final's
    // procedure for them).
    bool sharpShadows(const RenderInputs &in) const {
        return hasOccluders(in) &&
               HardShadows::penumbraWidthPixels(in.light, *in.occluders, in.grid.scale) <
                   kSharpPenumbraPixels;
    }
    // Brings the coarse (draft, preview) or the full-resolution layer to `total` hard-shadow
    // passes, each channel's on its own objects when the light's objects are tinted.
    void addCoarsePasses(const RenderInputs &in, int total, WorkCounters &work) {
        addHardPasses(coarse_, in, total, work);
    }
    void addFinePasses(const RenderInputs &in, int total, WorkCounters &work) {
        addHardPasses(fine_, in, total, work);
    }
    // Marks the pixels where the full-resolution passes disagree (once per set of passes).
    void classify(const RenderInputs &in);
    // Up to `cap` samples per marked pixel (adaptive: a bounded batch within `budget`, the
    // tiles with the most error first). e0Image: [oneShot final] the window's E0, already
    // written (rowFloats apart), weighting the error estimate when no gel filter is kept.
    void samplePenumbra(const RenderInputs &in, int cap, int budget, bool adaptive,
                        WorkCounters &work, const float *e0Image = nullptr, int64_t e0RowFloats = 0,
                        double progressFrom = 0.5);
    // A level's last step: E0 times the ratio the state holds, kept or band by band.
    PassReport writeLevel(const RenderInputs &in, Quality level, float *out, int64_t rowFloats);
    // A oneShot final's two writes: E0 band by band first (samples read it), progress from
    // `from` to `to`; then the held ratio applied to it in place.
    void writeUnshadowed(const RenderInputs &in, Quality level, float *out, int64_t rowFloats,
                         double from, double to);
    PassReport applyRatio(const RenderInputs &in, float *out, int64_t rowFloats);
    PassReport report() const;

    // What the progressive scheduler reads and marks besides the steps above.
    // The full-resolution and coarse passes, the penumbra sampler.
    const ShadowLayer &fineLayer() const { return fine_; }
    const ShadowLayer &coarseLayer() const { return coarse_; }
    const PenumbraSampler &penumbra() const { return penumbra_; }
    // One bounded unit toward the full-resolution gel filter (the gel-pixel averaging, or a
    // few bands of the convolution); swaps it in when complete.
    void refineGel(const RenderInputs &in, WorkCounters &work);
    // The gel filter is a coarser stand-in (draft, first look) for the full-resolution one.
    bool gelIsStandIn() const { return e0_->gel && e0_->gel->standIn(); }
    // E0 kept (materialised); keep it (when it is the same as the last call's), or only bring
    // it up to date (currentUnshadowed).
    bool unshadowedStored() const { return e0_->unshadowed.materialised(); }
    void storeUnshadowed(const RenderInputs &in) { unshadowedFor(in, true); }
    const UnshadowedImage &currentUnshadowed(const RenderInputs &in) {
        return unshadowedFor(in, false);
    }
    // E0 times the held ratio over the window.
    void write(const RenderInputs &in, const UnshadowedImage &e0, float *out,
               int64_t rowFloats) const;
    // Whether the estimate is final; a progressive pass counts itself and says when it
    // converged.
    bool converged() const { return converged_; }
    void beginPass() { ++pass_; }
    void markConverged(bool converged) { converged_ = converged; }

  private:
    // Brings the layer to `total` passes, each channel's on its own objects when the light's
    // objects are tinted.
    void addHardPasses(ShadowLayer &layer, const RenderInputs &in, int total, WorkCounters &work);
    // Gbar and g for the current light and view, rebuilt only when they change (a progressive
    // pass runs many penumbra batches against the same light).
    const GeometryField &geometryFor(const RenderInputs &in);
    // E0 for the current gel filter, geometry and intensity (recomposed only when they change).
    // store: keep E0 when it is the same as in the previous call with store (a later pass over
    // one light); write-time calls only bring it up to date.
    const UnshadowedImage &unshadowedFor(const RenderInputs &in, bool store);
    // The shadow ratio the state holds for the current light, best first: the classified
    // full-resolution passes (with their penumbra samples), else the coarse passes, else none
    // (lit). Every level and every progressive pass writes this one, so a state never writes
    // worse than it holds (a preview after a final of the same light shows the final's).
    enum class HeldRatio { None, Coarse, Fine };
    HeldRatio heldRatio() const;
    // The writer of the ratio the state holds, set up for one write (in writer_, whose buffers
    // a drag's frames reuse).
    const RatioWriter &planWrite(const TileWindow &fp) const;
    // A oneShot call: E0 band by band (see RenderInputs::oneShot), times the shadow ratio
    // unless `shadows` is false (final applies it after sampling, which reads E0).
    // Progress rises from `from` to `to` over the bands.
    void writeBanded(const RenderInputs &in, Quality level, float *out, int64_t rowFloats,
                     bool shadows, double from, double to);
    // The objects the coarse grid's passes test (the coarse masks when the caller has them).
    const OccluderSet &coarseSetOf(const RenderInputs &in) const {
        return in.coarseOccluders ? *in.coarseOccluders : *in.occluders;
    }
    // A tinted light's objects transmitting channel c, of the fine or the coarse grid.
    const OccluderSet &channelSetOf(const RenderInputs &in, bool coarse, int c) const {
        const auto &set = in.channelCoarseOccluders[size_t(c)];
        return coarse && set ? *set : *in.channelOccluders[size_t(c)];
    }

    mutable RatioWriter writer_;
    std::unique_ptr<UnshadowedParts> e0_;  // E0's parts
    ShadowLayer fine_{1}, coarse_{kCoarseFactor};
    PenumbraSampler penumbra_;  // (classified by fine_'s passes as they are)
    int pass_ = 0;
    bool converged_ = false;
    ProgressiveScheduler scheduler_;  // advance()'s timings
};

}  // namespace dlls
