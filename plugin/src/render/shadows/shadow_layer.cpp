#include "render/shadows/shadow_layer.h"

#include "core/error.h"
#include "render/base/footprint.h"
#include "render/base/render_inputs.h"

namespace dlls {

bool ShadowLayer::sync(const RenderInputs &in, const OccluderSet &objects, int halo, bool tinted) {
    const Light &l = in.light;
    const int factor = factor_;
    const PixelGrid grid{in.grid.origin, in.grid.scale / factor};
    const TileWindow grown{floorDiv(in.window.x0, factor) - halo,
                           floorDiv(in.window.y0, factor) - halo,
                           floorDiv(in.window.x1 + factor - 1, factor) + halo,
                           floorDiv(in.window.y1 + factor - 1, factor) + halo};
    const TileWindow region = pixelsCovering(lightFootprint(l), grid, grown);
    const ShadowKey key = shadowKeyFor(l, objects, grid, grown, in.seed);
    // The passes cover the footprint they were made for; a footprint inside it (a rect drag
    // that does not grow the light) keeps them.
    const TileWindow &old = region_;
    const bool covered = emptyWindow(region) || (region.x0 >= old.x0 && region.y0 >= old.y0 &&
                                                 region.x1 <= old.x1 && region.y1 <= old.y1);
    if (key_ && *key_ == key && covered) return false;
    key_ = key;
    grid_ = grid;
    region_ = region;
    stale_ = true;
    if (!shadows_) shadows_ = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
    if (!tinted) {
        green_.reset();
        blue_.reset();
    } else if (!green_) {
        green_ = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
        blue_ = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
    }
    return true;
}

bool ShadowLayer::addPasses(const RenderInputs &in, int total,
                            const std::function<const OccluderSet &(int)> &objectsOf,
                            const std::function<std::function<bool(double)>(int)> &progressOf,
                            WorkCounters &work) {
    if (!shadows_) return false;
    HardShadows *channels[3] = {shadows_.get(), green_.get(), blue_.get()};
    const int count = tinted() ? 3 : 1;
    if (stale_) {
        for (int c = 0; c < count; ++c) channels[c]->reset(region_);
        stale_ = false;
    }
    if (shadows_->passes() >= total) return false;
    uint64_t shadowTiles = 0;
    for (int c = 0; c < count; ++c) {
        const bool done =
            channels[c]->addPasses(in.light, objectsOf(c), grid_, total - channels[c]->passes(),
                                   in.threads, work, progressOf(c));
        if (!done) {
            key_.reset();  // a cancelled pass leaves partial sums: rebuild next time
            throw Error(ErrorCode::Cancelled, "the render was cancelled");
        }
        shadowTiles += channels[c]->shadowTileCount();
    }
    work.shadowTiles = shadowTiles;
    return true;
}

void ShadowLayer::clear() {
    const int factor = factor_;
    *this = ShadowLayer(factor);
}

}  // namespace dlls
