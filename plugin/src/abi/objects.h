// objects.h: the objects behind dlls_scene and dlls_gel.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "abi/handles.h"
#include "composite/composite.h"
#include "image/gel.h"
#include "render/light_set.h"
#include "scene/occluders.h"
#include "scene/scene.h"

struct dlls_scene_t {
    std::shared_ptr<const dlls::Scene> scene;

    // Occluder masks per mask scale (with or without sub-pixel outlines), built on first use and
    // shared by later renders (a light gesture never re-rasterizes the SVG). Counts a rasterization
    // per object built.
    std::shared_ptr<const dlls::OccluderSet> occluders(double maskScale, bool outlines,
                                                       dlls::WorkCounters &work) const;
    // `set` (one of occluders()') with its tinted objects transmitting one channel, kept as
    // long as the scene (so accumulators see the same set pass after pass).
    std::shared_ptr<const dlls::OccluderSet> channelOccluders(
        const std::shared_ptr<const dlls::OccluderSet> &set, int channel) const;
    // `set` with only the objects `casts` marks, kept as long as the scene.
    std::shared_ptr<const dlls::OccluderSet> subsetOccluders(
        const std::shared_ptr<const dlls::OccluderSet> &set, const std::vector<bool> &casts) const;
    // The coverage of the marked objects and data-receives regions over a window (row-major,
    // tight), of the most recent views.
    std::shared_ptr<const std::vector<float>> coverage(const dlls::PixelGrid &grid,
                                                       const dlls::TileWindow &window,
                                                       const std::vector<bool> &objects,
                                                       const std::vector<bool> &regions) const;
    // The art layers of the most recently composited views (a few), for the same reason.
    std::shared_ptr<const dlls::ArtLayers> artLayers(const dlls::PixelGrid &grid, int x0, int y0,
                                                     int x1, int y1,
                                                     dlls::WorkCounters &work) const;

  private:
    struct ArtKey {
        double ox, oy, scale;
        int x0, y0, x1, y1;
        bool operator==(const ArtKey &) const = default;
    };
    mutable std::mutex mutex_;
    // By mask scale and whether the masks keep sub-pixel outlines.
    mutable std::map<std::pair<double, bool>, std::shared_ptr<const dlls::OccluderSet>> occluders_;
    mutable std::list<std::pair<ArtKey, std::shared_ptr<const dlls::ArtLayers>>> art_;
    mutable std::map<std::pair<const dlls::OccluderSet *, int>,
                     std::shared_ptr<const dlls::OccluderSet>>
        channels_;
    mutable std::map<std::pair<const dlls::OccluderSet *, std::vector<bool>>,
                     std::shared_ptr<const dlls::OccluderSet>>
        subsets_;
    struct CoverageKey {
        double ox, oy, scale;
        int x0, y0, x1, y1;
        std::vector<bool> objects, regions;
        bool operator==(const CoverageKey &) const = default;
    };
    mutable std::list<std::pair<CoverageKey, std::shared_ptr<const std::vector<float>>>> coverage_;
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

}  // namespace dlls::abi
