// cache_keys.h: what each of RenderState's caches depends on, as a value compared with the one
// the cache was built for (render_state.h). A gesture invalidates a cache only when it changes
// a field of its key.
//
//   F0 (the filtered gel)  <- gel, texture rect and its rotation, blur, pixel grid, footprint
//   hard-shadow passes     <- objects, shadow direction, alpha_s, blur, alpha_e, gel height,
//                             the rect only when alpha_e > 0 (the fan's apex), grid, seed
//   Gbar and g (geometry)  <- the central slope, alpha_e, gel height, tau, the blur axes, the
//                             rect's centre, grid, footprint
// Per light parameter, the light table says the same (light_fields.def's `feeds`), and
// CacheKeys.EachFieldFeedsTheCachesTheTableSays holds these keys to it.
#pragma once

#include <cstdint>

#include "core/parallel.h"
#include "image/gel.h"
#include "light/light.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

struct GelKey {
    uint64_t gel;  // Gel::id(), 0: white
    double cx, cy, w, h, rotation, blurA, blurB, angle, ox, oy, scale;
    int x0, y0, x1, y1;
    bool operator==(const GelKey &) const = default;
};

struct ShadowKey {
    uint64_t occluders;  // OccluderSet::id()
    double sx, sy, alphaS, blurA, blurB, angle, alphaE, gelHeight, cx, cy, ox, oy, scale;
    int x0, y0, x1, y1;
    uint64_t seed;
    bool operator==(const ShadowKey &) const = default;
};

struct GeometryKey {
    double sx, sy, cx, cy, alphaE, gelHeight, tan2, ax, ay, bx, by, ox, oy, scale;
    int x0, y0, x1, y1;
    bool operator==(const GeometryKey &) const = default;
};

inline GelKey gelKeyFor(const Light &l, const Gel *gel, const PixelGrid &grid,
                        const TileWindow &footprint) {
    const LightParams &p = l.params;
    return {gel ? gel->id() : 0, l.textureCenter.x, l.textureCenter.y, l.textureSize.x,
            l.textureSize.y,     p.gelRotationDeg,  p.blurA,           p.blurB,
            p.blurAngleDeg,      grid.origin.x,     grid.origin.y,     grid.scale,
            footprint.x0,        footprint.y0,      footprint.x1,      footprint.y1};
}

// grid: the layer's (the output grid or a coarser one); grown: the window it covers.
inline ShadowKey shadowKeyFor(const Light &l, const OccluderSet &occluders, const PixelGrid &grid,
                              const TileWindow &grown, uint64_t seed) {
    const LightParams &p = l.params;
    const bool fan = l.alphaE > 0;  // the rect moves the fan's apex only then
    return {occluders.id(),
            l.shadowDir.x,
            l.shadowDir.y,
            p.alphaS,
            p.blurA,
            p.blurB,
            p.blurAngleDeg,
            l.alphaE,
            l.gelHeight,
            fan ? l.textureCenter.x : 0,
            fan ? l.textureCenter.y : 0,
            grid.origin.x,
            grid.origin.y,
            grid.scale,
            grown.x0,
            grown.y0,
            grown.x1,
            grown.y1,
            seed};
}

inline GeometryKey geometryKeyFor(const Light &l, const PixelGrid &grid,
                                  const TileWindow &footprint) {
    return {l.centerSlope.x, l.centerSlope.y, l.textureCenter.x, l.textureCenter.y, l.alphaE,
            l.gelHeight,     l.onePlusTan2,   l.kernelAxisA.x,   l.kernelAxisA.y,   l.kernelAxisB.x,
            l.kernelAxisB.y, grid.origin.x,   grid.origin.y,     grid.scale,        footprint.x0,
            footprint.y0,    footprint.x1,    footprint.y1};
}

}  // namespace dlls
