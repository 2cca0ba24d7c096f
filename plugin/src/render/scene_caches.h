// scene_caches.h: what a loaded scene keeps between renders: occluder masks per resolution,
// their per-channel and per-light variants, coverage of masked objects and regions, and the
// art layers of the last views. Thread-safe; every result is shared, never changed.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "composite/composite.h"
#include "core/parallel.h"
#include "render/work_counters.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

class SceneCaches {
  public:
    explicit SceneCaches(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {}
    const Scene &scene() const { return *scene_; }

    // Occluder masks per mask scale (with or without sub-pixel outlines), built on first use and
    // shared by later renders (a light gesture never re-rasterizes the SVG). Counts a rasterization
    // per object built.
    std::shared_ptr<const OccluderSet> occluders(double maskScale, bool outlines,
                                                 WorkCounters &work) const;
    // `set` (one of occluders()') with its tinted objects transmitting one channel, kept as
    // long as the scene (so accumulators see the same set pass after pass).
    std::shared_ptr<const OccluderSet> channelOccluders(
        const std::shared_ptr<const OccluderSet> &set, int channel) const;
    // `set` with only the objects `casts` marks, kept as long as the scene.
    std::shared_ptr<const OccluderSet> subsetOccluders(
        const std::shared_ptr<const OccluderSet> &set, const std::vector<bool> &casts) const;
    // The coverage of the marked objects and data-receives regions over a window (row-major,
    // tight), of the most recent views.
    std::shared_ptr<const std::vector<float>> coverage(const PixelGrid &grid,
                                                       const TileWindow &window,
                                                       const std::vector<bool> &objects,
                                                       const std::vector<bool> &regions) const;
    // The art layers of the most recently composited views (a few), for the same reason.
    std::shared_ptr<const ArtLayers> artLayers(const PixelGrid &grid, int x0, int y0, int x1,
                                               int y1, WorkCounters &work) const;

  private:
    std::shared_ptr<const Scene> scene_;
    struct ArtKey {
        double ox, oy, scale;
        int x0, y0, x1, y1;
        bool operator==(const ArtKey &) const = default;
    };
    mutable std::mutex mutex_;
    // By mask scale and whether the masks keep sub-pixel outlines.
    mutable std::map<std::pair<double, bool>, std::shared_ptr<const OccluderSet>> occluders_;
    mutable std::list<std::pair<ArtKey, std::shared_ptr<const ArtLayers>>> art_;
    mutable std::map<std::pair<const OccluderSet *, int>, std::shared_ptr<const OccluderSet>>
        channels_;
    mutable std::map<std::pair<const OccluderSet *, std::vector<bool>>,
                     std::shared_ptr<const OccluderSet>>
        subsets_;
    struct CoverageKey {
        double ox, oy, scale;
        int x0, y0, x1, y1;
        std::vector<bool> objects, regions;
        bool operator==(const CoverageKey &) const = default;
    };
    mutable std::list<std::pair<CoverageKey, std::shared_ptr<const std::vector<float>>>> coverage_;
};

}  // namespace dlls
