#include "render/scene_caches.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/deep_stack.h"
#include "image/cairo_image.h"
#include "image/color.h"

namespace dlls {
namespace {

// The value `recent` keeps for `key`, moved to the front; null when it keeps none.
template <class Key, class Value>
const Value *findRecent(std::list<std::pair<Key, Value>> &recent, const Key &key) {
    for (auto it = recent.begin(); it != recent.end(); ++it)
        if (it->first == key) {
            recent.splice(recent.begin(), recent, it);
            return &recent.front().second;
        }
    return nullptr;
}

// Keeps `value` for `key` as the most recent of at most `most`; true when the oldest went.
template <class Key, class Value>
bool keepRecent(std::list<std::pair<Key, Value>> &recent, Key key, Value value, size_t most) {
    recent.emplace_front(std::move(key), std::move(value));
    if (recent.size() <= most) return false;
    recent.pop_back();
    return true;
}

}  // namespace

std::shared_ptr<const OccluderSet> SceneCaches::occluders(double maskScale, bool outlines,
                                                          WorkCounters &work) const {
    std::lock_guard lock(mutex_);
    // Masks with outlines serve a caller that needs only the binary view too.
    for (const MaskKey key : {MaskKey{maskScale, true}, MaskKey{maskScale, outlines}})
        if (const auto *kept = findRecent(occluders_, key)) return *kept;
    auto set = std::make_shared<const OccluderSet>(*scene_, maskScale, outlines);
    work.rasterizations += scene_->objects().size();
    // (A render still using an evicted set holds its own reference.)
    if (keepRecent(occluders_, MaskKey{maskScale, outlines}, set, kMaskSets)) pruneDerived();
    return set;
}

std::shared_ptr<const OccluderSet> SceneCaches::channelOccluders(
    const std::shared_ptr<const OccluderSet> &set, int channel) const {
    std::lock_guard lock(mutex_);
    auto &slot = channels_[{set->id(), channel}];
    if (!slot) slot = set->forChannel(channel);
    return slot;
}

std::shared_ptr<const OccluderSet> SceneCaches::subsetOccluders(
    const std::shared_ptr<const OccluderSet> &set, const std::vector<bool> &casts) const {
    std::lock_guard lock(mutex_);
    // Bounded: a host cycling through exclusions would otherwise grow the scene without end (a
    // render holds its own references; a later one rebuilds what it needs).
    std::pair<uint64_t, std::vector<bool>> key{set->id(), casts};
    if (const auto *kept = findRecent(subsets_, key)) return *kept;
    auto subset = set->subset(casts);
    if (keepRecent(subsets_, std::move(key), subset, kMaxSubsets)) pruneDerived();
    return subset;
}

void SceneCaches::pruneDerived() const {
    std::vector<uint64_t> sources;
    for (const auto &[key, set] : occluders_) sources.push_back(set->id());
    std::erase_if(subsets_, [&](const auto &entry) {
        return std::find(sources.begin(), sources.end(), entry.first.first) == sources.end();
    });
    for (const auto &[key, set] : subsets_) sources.push_back(set->id());
    std::erase_if(channels_, [&](const auto &entry) {
        return std::find(sources.begin(), sources.end(), entry.first.first) == sources.end();
    });
}

namespace {

// Cairo's OVER of an opaque source under coverage a onto an A8 pixel d, in its 8-bit arithmetic
// (pixman's un8 multiply): what drawing the region onto the pixel would give.
uint8_t over(uint8_t a, uint8_t d) {
    const uint32_t t = uint32_t(d) * (255u - a) + 128u;
    return uint8_t(a + ((t + (t >> 8)) >> 8));
}

}  // namespace

std::shared_ptr<const std::vector<SceneCaches::RegionCoverage>> SceneCaches::regionCoverage(
    const PixelGrid &grid, const TileWindow &window) const {
    constexpr size_t kViews = 2;
    const ViewKey key = viewKey(grid, window.x0, window.y0, window.x1, window.y1);
    {
        std::lock_guard lock(mutex_);
        if (const auto *kept = findRecent(regionCoverage_, key)) return *kept;
    }
    const int w = window.x1 - window.x0, h = window.y1 - window.y0;
    const int64_t budget = kRegionCoverageCells * int64_t(w) * h;
    auto regions = std::make_shared<std::vector<RegionCoverage>>();
    int64_t cells = 0;
    bool fits = true;
    runOnDeepStack([&] {  // (one move onto librsvg's deep stack for all regions)
        for (size_t r = 0; r < scene_->regions().size() && fits; ++r) {
            // Recorded once, then replayed into a raster of its ink box only.
            cairo_surface_t *record = cairo_recording_surface_create(CAIRO_CONTENT_ALPHA, nullptr);
            cairo_t *cr = cairo_create(record);
            scene_->drawRegion(r, cr, grid, window.x0, window.y0);
            cairo_destroy(cr);
            double bx, by, bw, bh;
            cairo_recording_surface_ink_extents(record, &bx, &by, &bw, &bh);
            const int x0 = std::max(0, int(std::floor(bx))), y0 = std::max(0, int(std::floor(by)));
            const int x1 = std::min(w, int(std::ceil(bx + bw))),
                      y1 = std::min(h, int(std::ceil(by + bh)));
            RegionCoverage region{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0), {}};
            cells += int64_t(region.width) * region.height;
            fits = cells <= budget;
            if (fits && region.width > 0 && region.height > 0) {
                CairoImage a8(CAIRO_FORMAT_A8, region.width, region.height);
                a8.draw([&](cairo_t *c) {
                    cairo_set_source_surface(c, record, -x0, -y0);
                    cairo_paint(c);
                });
                region.a8.resize(size_t(region.width) * region.height);
                for (int j = 0; j < region.height; ++j)
                    std::memcpy(&region.a8[size_t(j) * region.width],
                                a8.data() + size_t(j) * a8.stride(), size_t(region.width));
            }
            cairo_surface_destroy(record);
            regions->push_back(std::move(region));
        }
    });
    std::shared_ptr<const std::vector<RegionCoverage>> result;
    if (fits) result = std::move(regions);
    std::lock_guard lock(mutex_);
    keepRecent(regionCoverage_, key, result, kViews);
    return result;
}

std::shared_ptr<const std::vector<float>> SceneCaches::coverage(
    const PixelGrid &grid, const TileWindow &window, const std::vector<bool> &objects,
    const std::vector<bool> &regions) const {
    constexpr size_t kViews = 8;  // a few views of a few lights
    const ViewKey view = viewKey(grid, window.x0, window.y0, window.x1, window.y1);
    CoverageKey key{view, objects, regions};
    {
        std::lock_guard lock(mutex_);
        if (const auto *kept = findRecent(coverage_, key)) return *kept;
    }
    // Regions are drawn per light the first time a view needs them (one light skipping a few of
    // many regions draws those few); from a view's second mask on, each region once.
    const bool anyRegion = std::find(regions.begin(), regions.end(), true) != regions.end();
    bool again = false;
    if (anyRegion) {
        std::lock_guard lock(mutex_);
        again = findRecent(regionViews_, view) != nullptr;
        if (!again) keepRecent(regionViews_, view, true, 4);
    }
    const auto drawn = again ? regionCoverage(grid, window) : nullptr;
    const int w = window.x1 - window.x0, h = window.y1 - window.y0;
    CairoImage a8(CAIRO_FORMAT_A8, w, h);
    a8.draw([&](cairo_t *cr) {
        for (size_t o = 0; o < objects.size(); ++o)
            if (objects[o]) scene_->drawObjectShape(o, cr, grid, window.x0, window.y0);
        if (anyRegion && !drawn)  // (first use of the view, or regions too large to keep)
            for (size_t r = 0; r < regions.size(); ++r)
                if (regions[r]) scene_->drawRegion(r, cr, grid, window.x0, window.y0);
    });
    unsigned char *pixels = cairo_image_surface_get_data(a8.surface());
    const int stride = a8.stride();
    if (drawn)
        for (size_t r = 0; r < regions.size(); ++r) {
            if (!regions[r]) continue;
            const RegionCoverage &c = (*drawn)[r];
            for (int j = 0; j < c.height; ++j) {
                unsigned char *row = pixels + size_t(c.y0 + j) * stride + size_t(c.x0);
                const uint8_t *from = &c.a8[size_t(j) * c.width];
                for (int i = 0; i < c.width; ++i) row[i] = over(from[i], row[i]);
            }
        }
    auto result = std::make_shared<const std::vector<float>>(coverageOf(a8, w, h));
    std::lock_guard lock(mutex_);
    keepRecent(coverage_, std::move(key), result, kViews);
    return result;
}

std::shared_ptr<const ArtLayers> SceneCaches::artLayers(const PixelGrid &grid, int x0, int y0,
                                                        int x1, int y1, WorkCounters &work) const {
    constexpr size_t kViews = 2;  // an editor's view and one export, say
    const ViewKey key = viewKey(grid, x0, y0, x1, y1);
    {
        std::lock_guard lock(mutex_);
        if (const auto *kept = findRecent(art_, key)) return *kept;
    }
    // Rasterized outside the lock (the Scene serializes librsvg itself).
    auto layers = std::make_shared<const ArtLayers>(
        rasterizeArtLayers(*scene_, grid, x0, y0, x1, y1, {1, 1, 1}));
    work.rasterizations += 2;
    std::lock_guard lock(mutex_);
    keepRecent(art_, key, layers, kViews);
    return layers;
}

}  // namespace dlls
