// shadow_layer.h: hard-shadow passes on one grid (the output grid, or a coarser one), kept while
// the light, objects and view they were made for stay (render/base/cache_keys.h). A tinted light's
// passes run once per channel, each on the objects transmitting that channel alone.
#pragma once

#include <functional>
#include <memory>
#include <optional>

#include "render/base/cache_keys.h"
#include "render/base/render_inputs.h"
#include "render/shadows/hard_shadows.h"

namespace dlls {

class ShadowLayer {
  public:
    // factor: the layer's grid is the output's, this many times coarser.
    explicit ShadowLayer(int factor) : factor_(factor) {}

    // Brings the layer to the light and view of `in` for `objects` (those the key names),
    // covering the window grown by `halo` cells: true when it starts over (its passes are
    // dropped; the buffers are reset when the next passes are added). tinted: one set of
    // passes per channel.
    bool sync(const RenderInputs &in, const OccluderSet &objects, int halo, bool tinted);
    // Brings every channel to `total` passes, channel c's on objectsOf(c); progress(c, f) for
    // channel c's share. Returns false when nothing was missing. Throws Error(Cancelled) when
    // progress asks (the layer then starts over next time).
    bool addPasses(const RenderInputs &in, int total,
                   const std::function<const OccluderSet &(int)> &objectsOf,
                   const std::function<std::function<bool(double)>(int)> &progressOf,
                   WorkCounters &work);
    // Drops everything (a light without objects).
    void clear();

    bool exists() const { return bool(shadows_); }
    // Passes are in and current.
    bool active() const { return shadows_ && !stale_ && shadows_->passes() > 0; }
    int passes() const { return shadows_ ? shadows_->passes() : 0; }
    // Channel c's passes (0, 1, 2; every channel's when not tinted).
    const HardShadows &channel(int c) const {
        return c == 1 && green_ ? *green_ : c == 2 && blue_ ? *blue_ : *shadows_;
    }
    const HardShadows &shadows() const { return *shadows_; }
    bool tinted() const { return bool(green_); }
    int factor() const { return factor_; }
    const TileWindow &region() const { return region_; }

  private:
    std::optional<ShadowKey> key_;
    std::unique_ptr<HardShadows> shadows_;       // every channel's, or a tinted light's red
    std::unique_ptr<HardShadows> green_, blue_;  // a tinted light's (else null)
    PixelGrid grid_;
    TileWindow region_{0, 0, 0, 0};
    int factor_;
    bool stale_ = true;  // the key changed; buffers are reset on first use (lazily)
};

}  // namespace dlls
