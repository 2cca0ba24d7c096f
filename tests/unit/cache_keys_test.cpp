// The light table's `feeds` column (light/light_fields.def) against the cache keys
// (render/base/cache_keys.h): a change of each field changes exactly the keys of the caches the
// table says it feeds, for a sun and for a lamp.
#include <gtest/gtest.h>

#include "light/light.h"
#include "light/light_fields.h"
#include "render/base/cache_keys.h"
#include "render/base/footprint.h"
#include "scene/occluders.h"
#include "test_scene.h"

namespace dlls {
namespace {

// A valid value of the field other than `v` (the table's domains hold it).
double changed(const LightField &f, double v) {
    const std::string name = f.name;
    if (name == "normalization") return v == 0 ? 1 : 0;
    if (name == "alpha_s") return v * 0.9;
    if (name == "alpha_e") return v + 0.1;
    if (f.unit == std::string("deg")) return v + 10;
    return v == 0 ? 3 : v * 1.1;
}

struct Keys {
    GelKey gel;
    GeometryKey geometry;
    ShadowKey shadows;
    double scale;
};

Keys keysOf(const LightParams &p, const OccluderSet &objects) {
    const Light l = Light::derive(p);
    const PixelGrid grid{{0, 0}, 1.5};
    const TileWindow window{0, 0, 160, 120};
    const TileWindow footprint = pixelsCovering(lightFootprint(l), grid, window);
    return {gelKeyFor(l, nullptr, grid, footprint), geometryKeyFor(l, grid, footprint),
            shadowKeyFor(l, objects, grid, window, 0), p.intensity * l.normalizationFactor};
}

TEST(CacheKeys, EachFieldFeedsTheCachesTheTableSays) {
    const auto scene =
        testing::sceneFrom("<rect x='40' y='30' width='20' height='20' data-height='8'/>");
    const OccluderSet objects(*scene, 1.0, false);
    using namespace field_feeds;
    for (const double alphaE : {0.0, 0.3}) {
        LightParams base;
        base.textureRect = {10, 20, 120, 80};
        base.shadowDir = {1, 0.5};
        base.alphaS = 0.7;
        base.blurA = 4;
        base.blurB = 2;
        base.blurAngleDeg = 20;
        base.alphaE = alphaE;
        base.gelHeight = 40;
        const Keys before = keysOf(base, objects);
        for (const LightField &f : lightFields()) {
            LightParams p = base;
            f.set(p, changed(f, f.get(base)));
            const Keys after = keysOf(p, objects);
            const bool lamp = alphaE > 0;
            SCOPED_TRACE(std::string(f.name) + (lamp ? ", lamp" : ", sun"));
            EXPECT_EQ(!(after.gel == before.gel), bool(f.feeds & GelFilter));
            EXPECT_EQ(!(after.geometry == before.geometry), bool(f.feeds & Geometry));
            EXPECT_EQ(!(after.shadows == before.shadows),
                      bool(f.feeds & Shadows) || (lamp && (f.feeds & LampShadows)));
            if (f.feeds & Scale) {
                EXPECT_NE(after.scale, before.scale);
            }
            if (f.feeds == None) {
                EXPECT_EQ(after.scale, before.scale);
            }
        }
    }
}

}  // namespace
}  // namespace dlls
