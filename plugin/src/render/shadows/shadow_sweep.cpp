#include "render/shadows/shadow_sweep.h"

#include <algorithm>
#include <cmath>

namespace dlls {

ShadowSweep::ShadowSweep(const OccluderMask &mask, Vector2 slope, const Rect *relevant,
                         SweepBuffers *buffers)
    : origin_{mask.bounds().x, mask.bounds().y}, scale_(mask.scale()) {
    const Vector2 d = slope * scale_;
    transposed_ = std::abs(d.y) > std::abs(d.x);
    const double along = transposed_ ? d.y : d.x, across = transposed_ ? d.x : d.y;
    step_ = along;
    slopeRatio_ = along != 0 ? across / along : 0;
    // The cells that matter: all of them, or those inside `relevant` (a tile's segments can
    // only reach these), so a tiled render does not rebuild the whole mask per tile.
    int x0 = 0, y0 = 0, x1 = mask.width(), y1 = mask.height();
    if (relevant) {
        // Saturating (a NaN or huge box selects no cells rather than undefined ones).
        auto cell = [&](double v, double o) { return floorToInt((v - o) * scale_); };
        x0 = std::max(x0, cell(relevant->x, origin_.x) - 1);
        y0 = std::max(y0, cell(relevant->y, origin_.y) - 1);
        x1 = std::min(x1, cell(relevant->x + relevant->width, origin_.x) + 2);
        y1 = std::min(y1, cell(relevant->y + relevant->height, origin_.y) + 2);
        if (x0 >= x1 || y0 >= y1) x0 = x1 = y0 = y1 = 0;
    }
    const int colLo = transposed_ ? y0 : x0, colHi = transposed_ ? y1 : x1;
    const int crossLo = transposed_ ? x0 : y0, crossHi = transposed_ ? x1 : y1;
    columnOffset_ = colLo;
    columns_ = std::max(0, colHi - colLo);
    auto inside = [&](int column, int cross) {
        return transposed_ ? mask.cellAt(cross, column) : mask.cellAt(column, cross);
    };
    // Column c is shifted by R(c) = round((c + 1/2) m): line k holds cells (c, k + R(c)).
    std::vector<int> shift(static_cast<size_t>(columns_));
    int minShift = 0, maxShift = 0;
    for (int c = 0; c < columns_; ++c) {
        shift[size_t(c)] = floorToInt((c + colLo + 0.5) * slopeRatio_ + 0.5);
        minShift = c == 0 ? shift[0] : std::min(minShift, shift[size_t(c)]);
        maxShift = c == 0 ? shift[0] : std::max(maxShift, shift[size_t(c)]);
    }
    if (columns_ == 0 || crossHi <= crossLo) {
        lines_ = 0;
        return;
    }
    kMin_ = crossLo - maxShift;
    lines_ = (crossHi - 1 - minShift) - kMin_ + 1;
    if (buffers) prefix_ = std::move(buffers->tables[0]);
    prefix_.resize(size_t(lines_) * (columns_ + 1));
    for (int k = 0; k < lines_; ++k) {
        uint16_t *row = &prefix_[size_t(k) * (columns_ + 1)];
        uint16_t count = 0;
        row[0] = 0;
        for (int c = 0; c < columns_; ++c) {
            const int cross = k + kMin_ + shift[size_t(c)];
            if (cross >= crossLo && cross < crossHi && inside(c + colLo, cross)) ++count;
            row[c + 1] = count;
        }
    }
}

}  // namespace dlls
