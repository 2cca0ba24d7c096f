// occluder_field.h: the raised objects over a box of a pixel grid, one field for all of them.
//
// Per pixel, what covers its centre (each object's binary mask, sampled there): the tallest
// opaque object resting on the canvas, which alone decides what those objects shadow along
// any ray (a resting object hides the receivers from its foot to its top's reach, so a taller
// one over the same pixel hides a superset), and then every other object over the pixel
// (floating, partial or profiled ones), in scene order, a profiled one with its top over the
// pixel (its relief sampled there). The hard-shadow passes walk this field along
// the light's lines (render/shadows/field_shadow_pass.h), so their cost is the pixels of the box,
// not the number of objects.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/parallel.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {

class OccluderField {
  public:
    static constexpr uint32_t kNone = ~uint32_t(0);
    // Samples the occluders of `set` (indices into set.occluders()) at the pixel centres of
    // `box` (pixels of `grid`).
    OccluderField(const OccluderSet &set, const PixelGrid &grid, const TileWindow &box,
                  int threads);

    const TileWindow &box() const { return box_; }
    bool contains(int i, int j) const {
        return i >= box_.x0 && i < box_.x1 && j >= box_.y0 && j < box_.y1;
    }
    // (i, j) in box(): the tallest opaque resting occluder over the pixel, or kNone.
    uint32_t tallestOpaque(int i, int j) const { return tallest_[index(i, j)]; }
    // (i, j) in box(): the other occluders over the pixel, in scene order.
    std::span<const uint32_t> others(int i, int j) const {
        const size_t k = index(i, j);
        return {entries_.data() + first_[k], entries_.data() + first_[k + 1]};
    }
    bool hasOthers() const { return !entries_.empty(); }
    // (i, j) in box(): the tops of others(i, j) over the pixel, for the profiled ones (NaN for
    // the flat ones: their own top); empty when no occluder is profiled.
    std::span<const float> otherTops(int i, int j) const {
        if (tops_.empty()) return {};
        const size_t k = index(i, j);
        return {tops_.data() + first_[k], tops_.data() + first_[k + 1]};
    }
    size_t bytes() const {
        return tallest_.size() * 4 + first_.size() * 4 + entries_.size() * 4 + tops_.size() * 4;
    }

  private:
    size_t index(int i, int j) const {
        return size_t(j - box_.y0) * size_t(box_.x1 - box_.x0) + size_t(i - box_.x0);
    }
    TileWindow box_;
    std::vector<uint32_t> tallest_;  // per pixel
    std::vector<uint32_t> first_;    // per pixel, its first entry in entries_; one more at the end
    std::vector<uint32_t> entries_;
    std::vector<float> tops_;  // per entry (profiled sets only)
};

}  // namespace dlls
