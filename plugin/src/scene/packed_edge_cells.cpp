#include "scene/packed_edge_cells.h"

namespace dlls {

void PackedEdgeCells::add(const EdgeCell &cell) {
    static_assert(kSubcells * kSubcells <= 16, "a cell's sub-cells are 16-bit masks");
    Cell packed;
    packed.firstPlane = uint32_t(planes_.size());
    for (size_t s = 0; s < cell.size(); ++s) {
        const SubcellShape &shape = cell[s];
        const auto bit = uint16_t(1u << s);
        // A constant half-plane holds all of the sub-cell or none (contains: 0 <= d).
        if (shape.mode == SubcellShape::kOne && shape.a.nx == 0 && shape.a.ny == 0) {
            if (shape.a.d >= 0) packed.full |= bit;
            continue;
        }
        packed.crossed |= bit;
        planes_.push_back(shape.a);
        if (shape.mode == SubcellShape::kOne) continue;
        packed.twoLines |= bit;
        if (shape.mode == SubcellShape::kEither) packed.either |= bit;
        planes_.push_back(shape.b);
    }
    cells_.push_back(packed);
}

}  // namespace dlls
