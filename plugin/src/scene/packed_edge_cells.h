// packed_edge_cells.h: a mask's outline cells stored by what they hold. An EdgeCell as fitted
// is sixteen two-line sub-cell shapes (448 bytes), most of them full or empty; packed, a cell
// keeps which sub-cells are full and which the outline crosses (12 bytes), and only the
// crossed ones' half-planes (12 bytes each, two for a corner). Reading a sub-cell back gives
// the shape that was fitted there, or one that contains the same points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/edge_cells.h"

namespace dlls {

class PackedEdgeCells {
  public:
    void add(const EdgeCell &cell);
    size_t size() const { return cells_.size(); }
    void clear() {
        cells_ = {};
        planes_ = {};
    }
    size_t bytes() const {
        return cells_.capacity() * sizeof(Cell) + planes_.capacity() * sizeof(HalfPlane);
    }
    void shrinkToFit() {
        cells_.shrink_to_fit();
        planes_.shrink_to_fit();
    }
    // Sub-cell s (row-major) of cell c.
    SubcellShape subcell(size_t c, size_t s) const {
        const Cell &cell = cells_[c];
        const uint32_t bit = uint32_t(1) << s;
        if (!(cell.crossed & bit))
            return {cell.full & bit ? kFullSubcell : kEmptySubcell, {}, SubcellShape::kOne};
        const uint32_t before = cell.crossed & (bit - 1);
        const size_t k = cell.firstPlane + size_t(__builtin_popcount(before)) +
                         size_t(__builtin_popcount(cell.twoLines & before));
        if (!(cell.twoLines & bit)) return {planes_[k], {}, SubcellShape::kOne};
        return {planes_[k], planes_[k + 1],
                cell.either & bit ? SubcellShape::kEither : SubcellShape::kBoth};
    }

  private:
    struct Cell {
        uint16_t full = 0, crossed = 0;      // per sub-cell
        uint16_t twoLines = 0, either = 0;  // crossed sub-cells with two lines; their mode
        uint32_t firstPlane = 0;             // the first crossed sub-cell's in planes_
    };
    std::vector<Cell> cells_;
    std::vector<HalfPlane> planes_;
};

// One packed cell, indexed like an EdgeCell.
struct EdgeCellView {
    const PackedEdgeCells *cells;
    size_t index;
    SubcellShape operator[](size_t s) const { return cells->subcell(index, s); }
};

}  // namespace dlls
