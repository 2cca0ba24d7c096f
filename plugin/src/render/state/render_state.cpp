#include "render/state/render_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/base/footprint.h"
#include "render/sampling/irradiance.h"
#include "render/state/render_state_internal.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

using namespace render_state_detail;

void RenderState::sync(const RenderInputs &in, WorkCounters &work, GelStart gelStart) {
    const Light &l = in.light;
    const TileWindow footprint = pixelsCovering(lightFootprint(l), in.grid, in.window);
    countTiles(in.window, footprint, work);

    const GelKey gelKey = gelKeyFor(l, in.gel.get(), in.grid, footprint);
    bool resetSamples = false;
    UnshadowedParts &e0 = *e0_;
    if (gelStart == GelStart::None) {
        // The caller filters band by band; what is kept is reset (nothing must read it).
        e0.gel.reset();
        e0.fullGel.reset();
        e0.gelKey.reset();
        e0.unshadowedKey.reset();
        if (!emptyWindow(footprint)) countGelFiltering(l, work);
    } else if (!e0.gelKey || !(*e0.gelKey == gelKey)) {
        const FilteredGel::Mode mode = gelStart == GelStart::Preview ? FilteredGel::Mode::Preview
                                       : gelStart == GelStart::FirstLook
                                           ? FilteredGel::Mode::FirstLook
                                           : FilteredGel::Mode::Immediate;
        // The old filter first, so that the new one is built in its buffers (a rect or blur
        // drag replaces the filter every frame).
        e0.unshadowedKey.reset();
        e0.gel.reset();
        e0.fullGel.reset();
        e0.gel = std::make_unique<FilteredGel>(l, in.gel, in.grid, footprint, in.threads, mode,
                                               &e0.gelStorage);
        ++e0.gelBuilds;
        if (!emptyWindow(footprint)) countGelFiltering(l, work);
        e0.gelKey = gelKey;
        resetSamples = true;  // (samples were taken under the old gel)
        checkpoint(in, 0.1);
    }
    while (gelStart == GelStart::Full && gelIsStandIn()) refineGel(in, work);

    if (hasOccluders(in)) {
        // The classification looks at neighbours: keep a halo so a pixel's level never
        // depends on where the window was cut.
        const int radius = classifyRadius(l, *in.occluders, in.grid.scale, kClassifyPasses);
        const int halo = 1 + (radius == kSampleEverywhere ? 0 : radius);
        const bool tinted = bool(in.channelOccluders[0]);
        if (fine_.sync(in, *in.occluders, halo, tinted)) {
            penumbra_.invalidate();
            resetSamples = true;
        }
        if (coarse_.sync(in, coarseSetOf(in), 2, tinted)) resetSamples = true;
    } else if (fine_.exists() || coarse_.exists()) {
        fine_.clear();
        coarse_.clear();
        penumbra_.invalidate();
        resetSamples = true;
    }
    if (resetSamples) {
        penumbra_.restart();
        pass_ = 0;
        converged_ = false;
    }
}

void RenderState::addHardPasses(ShadowLayer &layer, const RenderInputs &in, int total,
                                WorkCounters &work) {
    const bool coarse = &layer == &coarse_;
    const int channels = layer.tinted() ? 3 : 1;
    const bool added = layer.addPasses(
        in, total,
        [&](int c) -> const OccluderSet & {
            return layer.tinted() ? channelSetOf(in, coarse, c)
                   : coarse       ? coarseSetOf(in)
                                  : *in.occluders;
        },
        [&](int c) { return stage(in, 0.1 + 0.4 * c / channels, 0.1 + 0.4 * (c + 1) / channels); },
        work);
    if (added && !coarse) penumbra_.unclassify();  // the passes it classified changed
}

void RenderState::refineGel(const RenderInputs &in, WorkCounters &work) {
    if (!gelIsStandIn()) return;
    UnshadowedParts &e0 = *e0_;
    // Set up (cheap) and the first bands in one unit, so the unit's time is representative.
    if (!e0.fullGel)
        e0.fullGel = std::make_unique<FilteredGel>(in.light, in.gel, in.grid, e0.gel->window(),
                                                   in.threads, FilteredGel::Mode::Deferred);
    e0.fullGel->refine(2, in.threads);  // 64 rows: one band per thread on 2 cores
    if (!e0.fullGel->complete()) return;
    e0.gel = std::move(e0.fullGel);
    ++e0.gelBuilds;
    countGelFiltering(in.light, work);
}

const GeometryField &RenderState::geometryFor(const RenderInputs &in) {
    const Light &l = in.light;
    UnshadowedParts &e0 = *e0_;
    const TileWindow &fp = e0.gel->window();
    const GeometryKey key = geometryKeyFor(l, in.grid, fp);
    if (!e0.geometry || !(*e0.geometryKey == key)) {
        e0.geometry = std::make_unique<GeometryField>(l, in.grid, fp, in.threads);
        ++e0.geometryBuilds;
        e0.geometryKey = key;
    }
    return *e0.geometry;
}

const UnshadowedImage &RenderState::unshadowedFor(const RenderInputs &in, bool store) {
    const GeometryField &geometry = geometryFor(in);
    UnshadowedParts &e0 = *e0_;
    const UnshadowedParts::Key key{e0.gelBuilds, e0.geometryBuilds,
                                   in.light.params.intensity * in.light.normalizationFactor};
    if (!e0.unshadowedKey || !(*e0.unshadowedKey == key)) {
        e0.unshadowed.prepare(*e0.gel, geometry, float(key.scale), in.threads);
        e0.unshadowedKey = key;
    } else if (store) {
        e0.unshadowed.materialise(in.threads);  // asked again: worth storing
    }
    return e0.unshadowed;
}

PassReport RenderState::report() const {
    PassReport r;
    r.pass = pass_;
    r.hardPasses = fine_.active() ? fine_.passes() : coarse_.active() ? coarse_.passes() : 0;
    penumbra_.addTo(r);
    r.converged = converged_;
    return r;
}

PassReport RenderState::writeLevel(const RenderInputs &in, Quality level, float *out,
                                   int64_t rowFloats) {
    pass_ = std::max(pass_, 1);
    if (in.oneShot)
        writeBanded(in, level, out, rowFloats, true, 0.5, 1.0);
    else
        write(in, unshadowedFor(in, true), out, rowFloats);
    return report();
}

void RenderState::writeUnshadowed(const RenderInputs &in, Quality level, float *out,
                                  int64_t rowFloats, double from, double to) {
    pass_ = std::max(pass_, 1);
    writeBanded(in, level, out, rowFloats, false, from, to);
}

PassReport RenderState::applyRatio(const RenderInputs &in, float *out, int64_t rowFloats) {
    const TileWindow fp = pixelsCovering(lightFootprint(in.light), in.grid, in.window);
    planWrite(fp).writeRows(in, nullptr, fp, in.window.y0, in.window.y1, out, rowFloats);
    return report();
}

void RenderState::classify(const RenderInputs &in) {
    penumbra_.classify(in, fine_);
}

void RenderState::samplePenumbra(const RenderInputs &in, int cap, int budget, bool adaptive,
                                 WorkCounters &work, const float *e0Image, int64_t e0RowFloats,
                                 double progressFrom) {
    PenumbraWeights weights;
    weights.gel = e0_->gel.get();
    weights.geometry = [&]() -> const GeometryField & { return geometryFor(in); };
    weights.e0Image = e0Image;
    weights.e0RowFloats = e0RowFloats;
    penumbra_.sample(in, fine_, weights, cap, budget, adaptive, work, progressFrom);
}

}  // namespace dlls
