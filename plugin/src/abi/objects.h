// objects.h: the objects behind dlls_scene and dlls_gel.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "abi/handles.h"
#include "image/gel.h"
#include "image/pixel_view.h"
#include "render/light_set.h"
#include "render/scene_caches.h"
#include "scene/occluders.h"
#include "scene/scene.h"

struct dlls_scene_t {
    explicit dlls_scene_t(std::shared_ptr<const dlls::Scene> loaded)
        : scene(loaded), caches(std::move(loaded)) {}
    std::shared_ptr<const dlls::Scene> scene;
    dlls::SceneCaches caches;  // what renders of it keep
};

// A host-owned progressive accumulation state ("dlls.progressive/1" and "/2").
struct dlls_accumulator_t {
    std::mutex mutex;  // one pass at a time per accumulator
    dlls::LightSetAccumulator lights;
};

struct dlls_gel_t {
    std::shared_ptr<const dlls::Gel> gel;
};

namespace dlls::abi {

// The object behind a handle, or throws Error(InvalidArgument) naming the argument.
dlls_scene_t &requireScene(dlls_scene handle);
dlls_gel_t *optionalGel(dlls_gel handle);

// Validates a host image view for `width` x `height` pixels in one of `formats`.
void checkView(const dlls_image_view *view, const char *name, int width, int height,
               std::initializer_list<uint32_t> formats);
int bytesPerPixel(uint32_t format);
// A checked host view, and one of the accepted DLLS_PIXEL_* formats, as the core sees them.
PixelView pixelViewOf(const dlls_image_view &view);
PixelFormat pixelFormatOf(uint32_t format);

}  // namespace dlls::abi
