// composition.cpp: RenderState's writes: E = E0 R row by row (the passes' visibility, the
// coarse grid's interpolation, the penumbra ratio), and oneShot renders band by band.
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

RenderState::HeldRatio RenderState::heldRatio() const {
    // The full-resolution passes show once they can classify (16), the coarse ones before.
    if (fine_.active() && penumbra_.classified()) return HeldRatio::Fine;
    return coarse_.active() ? HeldRatio::Coarse : HeldRatio::None;
}

const RatioWriter &RenderState::planWrite(const TileWindow &fp) const {
    const HeldRatio held = heldRatio();
    writer_.plan(held == HeldRatio::Fine ? &fine_ : nullptr, &penumbra_,
                 held == HeldRatio::Coarse ? &coarse_ : nullptr, fp);
    return writer_;
}

void RenderState::write(const RenderInputs &in, const UnshadowedImage &e0, float *out,
                        int64_t rowFloats) const {
    planWrite(e0.window())
        .writeRows(in, &e0, e0.window(), in.window.y0, in.window.y1, out, rowFloats);
}

namespace {

// Rows per band of a oneShot render: at least 64, and four kernel reaches (the rows a band's
// filter reads beyond its own are then at most half of them).
int oneShotBandRows(const Light &light, const PixelGrid &grid) {
    const double reach = std::max(light.params.blurA, light.params.blurB) * grid.scale;
    const double rows = std::clamp(4 * reach, 64.0, 1024.0);
    return int(std::ceil(rows / 32)) * 32;
}

}  // namespace

void RenderState::writeBanded(const RenderInputs &in, Quality level, float *out, int64_t rowFloats,
                              bool shadows, double from, double to) {
    const Light &l = in.light;
    const TileWindow &win = in.window;
    const TileWindow fp = pixelsCovering(lightFootprint(l), in.grid, win);
    const RatioWriter none;  // (no ratio: E0 alone)
    const RatioWriter &plan = shadows ? planWrite(fp) : none;
    const UnshadowedImage dark;  // rows beside the footprint
    if (emptyWindow(fp)) {
        plan.writeRows(in, &dark, dark.window(), win.y0, win.y1, out, rowFloats);
        return;
    }
    const GeometryField geometry(l, in.grid, fp, in.threads);
    const float scale = float(l.params.intensity * l.normalizationFactor);
    // Draft may use the coarser gel stand-in, as renderLevel's does.
    const FilteredGel::Mode mode =
        level == Quality::Draft ? FilteredGel::Mode::Preview : FilteredGel::Mode::Immediate;
    const int band = oneShotBandRows(l, in.grid);
    FilteredGel::Storage storage;  // one band's buffers, reused by the next
    for (int y0 = win.y0; y0 < win.y1; y0 += band) {
        const int y1 = std::min(win.y1, y0 + band);
        const TileWindow rows{fp.x0, std::max(fp.y0, y0), fp.x1, std::min(fp.y1, y1)};
        if (emptyWindow(rows)) {
            plan.writeRows(in, &dark, dark.window(), y0, y1, out, rowFloats);
            continue;
        }
        const FilteredGel gel(l, in.gel, in.grid, rows, in.threads, mode, &storage);
        UnshadowedImage e0;
        e0.prepare(gel, geometry, scale, in.threads);
        plan.writeRows(in, &e0, e0.window(), y0, y1, out, rowFloats);
        checkpoint(in, from + (to - from) * double(y1 - win.y0) / double(win.y1 - win.y0));
    }
}

}  // namespace dlls
