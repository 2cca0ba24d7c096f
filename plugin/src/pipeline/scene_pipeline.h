// scene_pipeline.h: a scene's render from start to finish, the one call every render of the
// ABI makes. It attaches the objects the level reads (render/scene_render.h), prepares the
// lights (per-light masks, channel sets), renders them (one call at a level, or one
// progressive pass of an accumulator), composites, and delivers E and the composite into the
// host's buffers, reporting progress on the way (a render 80 %, the composite the rest).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "image/pixel_view.h"
#include "render/light_set.h"
#include "render/scene_caches.h"
#include "render/scene_render.h"

namespace dlls {

enum class CompositeMode {
    UnderArt,  // raised objects painted unlit over the lit backdrop
    LightArt,  // raised objects lit at their own tops
    LightMap,  // the light alone, to multiply over the design
    Brighten   // where the light exceeds the design, for a color-dodge (RGBA8 sRGB only)
};

struct SceneRenderRequest {
    Quality quality = Quality::Final;
    PixelGrid grid;
    TileWindow window{0, 0, 0, 0};
    int threads = 1;
    uint64_t seed = 0;
    int sampleCap = 0;  // 0: the level's default
    CompositeMode compositeMode = CompositeMode::UnderArt;
    // The host's window-sized buffers (at least one): E as RgbF32 or RgbaF32, the composite
    // as RgbaF32 or Rgba8Srgb.
    std::optional<PixelView> irradiance, composite;
    std::function<bool(double)> progress;  // [optional] fraction done; true cancels
};

struct SceneRenderResult {
    PassReport report;
    WorkCounters work;
    int samples = 0;       // reference: the most per pixel; else per penumbra pixel
    double gelHeight = 0;  // the first light's (0 without lights)
};

// One call at the request's level; nothing is kept.
SceneRenderResult renderScene(const SceneCaches &caches, RenderLights lights,
                              const SceneRenderRequest &request);
// One bounded progressive pass (draft and preview: that level, converged); the accumulator
// keeps each light's state between passes.
SceneRenderResult renderScenePass(LightSetAccumulator &accumulator, const SceneCaches &caches,
                                  RenderLights lights, const SceneRenderRequest &request);

}  // namespace dlls
