#include "render/render_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/coarse_taps.h"
#include "render/footprint.h"
#include "render/geometry_field.h"
#include "render/irradiance.h"
#include "render/quality_levels.h"
#include "render/render_state_internal.h"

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
        if (syncLayer(fine_, in, *in.occluders, 1, halo)) {
            classified_ = false;
            tiles_.clear();
            resetSamples = true;
        }
        if (syncLayer(coarse_, in, coarseSetOf(in), kCoarseFactor, 2)) resetSamples = true;
    } else if (fine_.shadows || coarse_.shadows) {
        fine_ = {};
        coarse_ = {};
        classified_ = false;
        tiles_.clear();
        resetSamples = true;
    }
    if (resetSamples) {
        for (PenumbraTile &t : tiles_) t = {std::move(t.pixels), 0, 0, 0, false};
        std::fill(slotSamples_.begin(), slotSamples_.end(), 0);
        pass_ = 0;
        converged_ = false;
    }
}

bool RenderState::syncLayer(ShadowLayer &layer, const RenderInputs &in,
                            const OccluderSet &occluders, int factor, int halo) {
    const Light &l = in.light;
    const PixelGrid grid{in.grid.origin, in.grid.scale / factor};
    const TileWindow grown{floorDiv(in.window.x0, factor) - halo,
                           floorDiv(in.window.y0, factor) - halo,
                           floorDiv(in.window.x1 + factor - 1, factor) + halo,
                           floorDiv(in.window.y1 + factor - 1, factor) + halo};
    const TileWindow region = pixelsCovering(lightFootprint(l), grid, grown);
    const ShadowKey key = shadowKeyFor(l, occluders, grid, grown, in.seed);
    // The passes cover the footprint they were made for; a footprint inside it (a rect drag
    // that does not grow the light) keeps them.
    const TileWindow &old = layer.region;
    const bool covered = emptyWindow(region) || (region.x0 >= old.x0 && region.y0 >= old.y0 &&
                                                 region.x1 <= old.x1 && region.y1 <= old.y1);
    if (layer.key && *layer.key == key && covered) return false;
    layer.key = key;
    layer.grid = grid;
    layer.factor = factor;
    layer.region = region;
    layer.stale = true;
    if (!layer.shadows)
        layer.shadows = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
    if (!in.channelOccluders[0]) {
        layer.green.reset();
        layer.blue.reset();
    } else if (!layer.green) {
        layer.green = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
        layer.blue = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
    }
    return true;
}

void RenderState::addHardPasses(ShadowLayer &layer, const RenderInputs &in, int total,
                                WorkCounters &work) {
    if (!layer.shadows) return;
    HardShadows *channels[3] = {layer.shadows.get(), layer.green.get(), layer.blue.get()};
    const int count = layer.tinted() ? 3 : 1;
    if (layer.stale) {
        for (int c = 0; c < count; ++c) channels[c]->reset(layer.region);
        layer.stale = false;
    }
    if (layer.shadows->passes() >= total) return;
    if (&layer == &fine_) classified_ = false;  // the passes it classified change
    const bool coarse = &layer == &coarse_;
    uint64_t shadowTiles = 0;
    for (int c = 0; c < count; ++c) {
        const OccluderSet &objects = layer.tinted() ? channelSetOf(in, coarse, c)
                                     : coarse       ? coarseSetOf(in)
                                                    : *in.occluders;
        const double from = 0.1 + 0.4 * c / count, to = 0.1 + 0.4 * (c + 1) / count;
        const bool done =
            channels[c]->addPasses(in.light, objects, layer.grid, total - channels[c]->passes(),
                                   in.threads, work, stage(in, from, to));
        if (!done) {
            layer.key.reset();  // a cancelled pass leaves partial sums: rebuild next time
            throw Error(ErrorCode::Cancelled, "the render was cancelled");
        }
        shadowTiles += channels[c]->shadowTileCount();
    }
    work.shadowTiles = shadowTiles;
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
    r.hardPasses = fine_.active()     ? fine_.shadows->passes()
                   : coarse_.active() ? coarse_.shadows->passes()
                                      : 0;
    for (const PenumbraTile &t : tiles_) {
        r.penumbraSamples = std::max(r.penumbraSamples, t.samples);
        r.penumbraPixels += t.pixels.size();
        r.estimatedError = std::max(r.estimatedError, t.error);
    }
    r.converged = converged_;
    return r;
}

PassReport RenderState::renderLevel(const RenderInputs &in, Quality level, float *out,
                                    int64_t rowFloats, WorkCounters &work) {
    return levelRender(level)(*this, in, out, rowFloats, work);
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

}  // namespace dlls
