// occluder_index.h: which objects a bundle of shadow rays can reach, found through a grid of
// bins over the objects' bounds instead of a scan of every object.
//
// An exact segment test is cheap; deciding which objects to test was not: with more than a
// few dozen objects every ray was tested against all of them, so a penumbra sample cost grew
// with the document. The bins hold each object's index wherever its bounds reach; a query
// walks the bins under the bundle's segments slab by slab in height (a long, oblique shadow
// ray visits the bins along it, not the bins of its bounding box) and returns the objects
// found, in scene order, so products of transmittances multiply in the same order as before.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace dlls {

class OccluderIndex {
  public:
    OccluderIndex() = default;
    // bounds[k]: object k's canvas bounds.
    explicit OccluderIndex(const std::vector<Rect> &bounds);

    // Appends to `out` (sorted, without repeats) the objects whose bounds may meet a segment
    // {p + z sigma : z in [0, zMax]} with p in [pMin, pMax] and sigma in [sMin, sMax] (per
    // axis). Conservative: every object whose bounds meet such a segment is listed. Returns
    // false when the query cannot be bounded (non-finite input): the caller tests every object.
    bool query(Point2 pMin, Point2 pMax, Vector2 sMin, Vector2 sMax, double zMax,
               std::vector<uint32_t> &out) const;

    size_t bins() const { return size_t(columns_) * size_t(rows_); }
    size_t entries() const { return entries_.size(); }

  private:
    Rect area_;               // the union of the bounds
    double binSide_ = 1;      // canvas units
    int columns_ = 0, rows_ = 0;
    std::vector<uint32_t> first_;    // per bin, its first entry; one more at the end
    std::vector<uint32_t> entries_;  // object indices, bin by bin, ascending within a bin
};

}  // namespace dlls
