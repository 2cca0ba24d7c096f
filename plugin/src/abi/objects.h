// objects.h: the objects behind dlls_scene and dlls_gel.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "abi/handles.h"
#include "image/gel.h"
#include "scene/occluders.h"
#include "scene/scene.h"

struct dlls_scene_t {
    std::shared_ptr<const dlls::Scene> scene;

    // Occluder masks per mask scale, built on first use and shared by later renders (a light
    // gesture never re-rasterizes the SVG).
    std::shared_ptr<const dlls::OccluderSet> occluders(double maskScale) const {
        std::lock_guard lock(mutex_);
        auto &slot = cache_[maskScale];
        if (!slot) slot = std::make_shared<dlls::OccluderSet>(*scene, maskScale);
        return slot;
    }

private:
    mutable std::mutex mutex_;
    mutable std::map<double, std::shared_ptr<const dlls::OccluderSet>> cache_;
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

}  // namespace dlls::abi
