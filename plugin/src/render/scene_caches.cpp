#include "render/scene_caches.h"

#include <algorithm>

#include "image/color.h"

namespace dlls {

std::shared_ptr<const OccluderSet> SceneCaches::occluders(double maskScale, bool outlines,
                                                          WorkCounters &work) const {
    std::lock_guard lock(mutex_);
    // Masks with outlines serve a caller that needs only the binary view too.
    for (const MaskKey key : {MaskKey{maskScale, true}, MaskKey{maskScale, outlines}})
        for (auto it = occluders_.begin(); it != occluders_.end(); ++it)
            if (it->first == key) {
                occluders_.splice(occluders_.begin(), occluders_, it);
                return occluders_.front().second;
            }
    auto set = std::make_shared<const OccluderSet>(*scene_, maskScale, outlines);
    work.rasterizations += scene_->objects().size();
    occluders_.emplace_front(MaskKey{maskScale, outlines}, set);
    if (occluders_.size() > kMaskSets) {
        occluders_.pop_back();  // (a render still using it holds its own reference)
        pruneDerived();
    }
    return set;
}

std::shared_ptr<const OccluderSet> SceneCaches::channelOccluders(
    const std::shared_ptr<const OccluderSet> &set, int channel) const {
    std::lock_guard lock(mutex_);
    auto &slot = channels_[{set->id(), channel}];
    if (!slot) slot = set->forChannel(*scene_, channel);
    return slot;
}

std::shared_ptr<const OccluderSet> SceneCaches::subsetOccluders(
    const std::shared_ptr<const OccluderSet> &set, const std::vector<bool> &casts) const {
    std::lock_guard lock(mutex_);
    // Bounded: a host cycling through exclusions would otherwise grow the scene without end (a
    // render holds its own references; a later one rebuilds what it needs).
    const std::pair<uint64_t, std::vector<bool>> key{set->id(), casts};
    for (auto it = subsets_.begin(); it != subsets_.end(); ++it)
        if (it->first == key) {
            subsets_.splice(subsets_.begin(), subsets_, it);
            return subsets_.front().second;
        }
    auto subset = set->subset(casts);
    subsets_.emplace_front(key, subset);
    if (subsets_.size() > kMaxSubsets) {
        subsets_.pop_back();
        pruneDerived();
    }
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

std::shared_ptr<const std::vector<float>> SceneCaches::coverage(
    const PixelGrid &grid, const TileWindow &window, const std::vector<bool> &objects,
    const std::vector<bool> &regions) const {
    constexpr size_t kViews = 8;  // a few views of a few lights
    CoverageKey key{grid.origin.x, grid.origin.y, grid.scale, window.x0, window.y0,
                    window.x1,     window.y1,     objects,    regions};
    {
        std::lock_guard lock(mutex_);
        for (auto it = coverage_.begin(); it != coverage_.end(); ++it)
            if (it->first == key) {
                coverage_.splice(coverage_.begin(), coverage_, it);
                return coverage_.front().second;
            }
    }
    auto cover = std::make_shared<const std::vector<float>>(
        rasterizeCoverage(window.x1 - window.x0, window.y1 - window.y0, [&](cairo_t *cr) {
            for (size_t o = 0; o < objects.size(); ++o)
                if (objects[o]) scene_->drawObjectShape(o, cr, grid, window.x0, window.y0);
            for (size_t r = 0; r < regions.size(); ++r)
                if (regions[r]) scene_->drawRegion(r, cr, grid, window.x0, window.y0);
        }));
    std::lock_guard lock(mutex_);
    coverage_.emplace_front(std::move(key), cover);
    if (coverage_.size() > kViews) coverage_.pop_back();
    return cover;
}

std::shared_ptr<const ArtLayers> SceneCaches::artLayers(const PixelGrid &grid, int x0, int y0,
                                                        int x1, int y1, WorkCounters &work) const {
    constexpr size_t kViews = 2;  // an editor's view and one export, say
    const ArtKey key{grid.origin.x, grid.origin.y, grid.scale, x0, y0, x1, y1};
    {
        std::lock_guard lock(mutex_);
        for (auto it = art_.begin(); it != art_.end(); ++it)
            if (it->first == key) {
                art_.splice(art_.begin(), art_, it);
                return art_.front().second;
            }
    }
    // Rasterized outside the lock (the Scene serializes librsvg itself).
    auto layers = std::make_shared<const ArtLayers>(
        rasterizeArtLayers(*scene_, grid, x0, y0, x1, y1, {1, 1, 1}));
    work.rasterizations += 2;
    std::lock_guard lock(mutex_);
    art_.emplace_front(key, layers);
    if (art_.size() > kViews) art_.pop_back();
    return layers;
}

}  // namespace dlls
