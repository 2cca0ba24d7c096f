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
#include "render/base/work_counters.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

class SceneCaches {
  public:
    explicit SceneCaches(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {}
    const Scene &scene() const { return *scene_; }

    // Occluder masks per mask scale (with or without sub-pixel outlines), built on first use and
    // shared by later renders (a light gesture never re-rasterizes the SVG); the kMaskSets most
    // recently used scales are kept (a zooming host would otherwise keep every zoom's masks).
    // Counts a rasterization per object built.
    std::shared_ptr<const OccluderSet> occluders(double maskScale, bool outlines,
                                                 WorkCounters &work) const;
    static constexpr size_t kMaskSets = 4;
    // `set` (one of occluders()') with its tinted objects transmitting one channel, kept while
    // `set` is (so accumulators see the same set pass after pass).
    std::shared_ptr<const OccluderSet> channelOccluders(
        const std::shared_ptr<const OccluderSet> &set, int channel) const;
    // `set` with only the objects `casts` marks; the kMaxSubsets most recent are kept.
    static constexpr size_t kMaxSubsets = 256;
    std::shared_ptr<const OccluderSet> subsetOccluders(
        const std::shared_ptr<const OccluderSet> &set, const std::vector<bool> &casts) const;
    // The coverage of the marked objects and data-receives regions over a window (row-major,
    // tight), of the most recent views.
    std::shared_ptr<const std::vector<float>> coverage(const PixelGrid &grid,
                                                       const TileWindow &window,
                                                       const std::vector<bool> &objects,
                                                       const std::vector<bool> &regions) const;
    // Each data-receives region's own coverage over a view's window (the two most recent views),
    // drawn once: the lights of a set skip different regions, and from a view's second mask on
    // each composites the ones it skips from these instead of drawing them again from the full
    // document (4096 regions under 16 lights had been 16 x 3840 librsvg draws). Null when the
    // regions' boxes together exceed kRegionCoverageCells per window pixel (coverage() then draws
    // them per light).
    struct RegionCoverage {
        int x0, y0, width, height;  // within the window
        std::vector<uint8_t> a8;    // row-major, tight
    };
    static constexpr int64_t kRegionCoverageCells = 8;
    std::shared_ptr<const std::vector<RegionCoverage>> regionCoverage(
        const PixelGrid &grid, const TileWindow &window) const;
    // The art layers of the most recently composited views (a few), for the same reason.
    std::shared_ptr<const ArtLayers> artLayers(const PixelGrid &grid, int x0, int y0, int x1,
                                               int y1, WorkCounters &work) const;

  private:
    std::shared_ptr<const Scene> scene_;
    // A view: the pixel grid and the window of it.
    struct ViewKey {
        double ox, oy, scale;
        int x0, y0, x1, y1;
        bool operator==(const ViewKey &) const = default;
    };
    static ViewKey viewKey(const PixelGrid &grid, int x0, int y0, int x1, int y1) {
        return {grid.origin.x, grid.origin.y, grid.scale, x0, y0, x1, y1};
    }
    // Entries most recent first (a few each: a linear search is the cheapest lookup).
    template <class Key, class Value>
    using Recent = std::list<std::pair<Key, Value>>;
    mutable std::mutex mutex_;
    // By mask scale and whether the masks keep sub-pixel outlines.
    struct MaskKey {
        double scale;
        bool outlines;
        bool operator==(const MaskKey &) const = default;
    };
    mutable Recent<MaskKey, std::shared_ptr<const OccluderSet>> occluders_;
    mutable Recent<ViewKey, std::shared_ptr<const ArtLayers>> art_;
    // Derived sets by their source's OccluderSet::id() (never its address: a freed set's
    // address is soon another's).
    mutable std::map<std::pair<uint64_t, int>, std::shared_ptr<const OccluderSet>> channels_;
    mutable Recent<std::pair<uint64_t, std::vector<bool>>, std::shared_ptr<const OccluderSet>>
        subsets_;
    // Drops the derived sets whose source is no longer kept.
    void pruneDerived() const;
    struct CoverageKey {
        ViewKey view;
        std::vector<bool> objects, regions;
        bool operator==(const CoverageKey &) const = default;
    };
    mutable Recent<CoverageKey, std::shared_ptr<const std::vector<float>>> coverage_;
    mutable Recent<ViewKey, std::shared_ptr<const std::vector<RegionCoverage>>> regionCoverage_;
    mutable Recent<ViewKey, bool> regionViews_;  // views whose regions coverage() has drawn
};

}  // namespace dlls
