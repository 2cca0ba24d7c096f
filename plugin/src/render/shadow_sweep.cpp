#include "render/shadow_sweep.h"

#include <algorithm>

namespace dlls {

ShadowSweep::ShadowSweep(const OccluderMask &mask, Vector2 slope)
    : origin_{mask.bounds().x, mask.bounds().y}, scale_(mask.scale()) {
    const Vector2 d = slope * scale_;
    transposed_ = std::abs(d.y) > std::abs(d.x);
    const double along = transposed_ ? d.y : d.x, across = transposed_ ? d.x : d.y;
    step_ = along;
    slopeRatio_ = along != 0 ? across / along : 0;
    columns_ = transposed_ ? mask.height() : mask.width();
    const int crossSize = transposed_ ? mask.width() : mask.height();
    auto inside = [&](int column, int cross) {
        return transposed_ ? mask.cellAt(cross, column) : mask.cellAt(column, cross);
    };
    // Column c is shifted by R(c) = round((c + 1/2) m): line k holds cells (c, k + R(c)).
    std::vector<int> shift(columns_);
    int minShift = 0, maxShift = 0;
    for (int c = 0; c < columns_; ++c) {
        shift[c] = int(std::floor((c + 0.5) * slopeRatio_ + 0.5));
        minShift = c == 0 ? shift[c] : std::min(minShift, shift[c]);
        maxShift = c == 0 ? shift[c] : std::max(maxShift, shift[c]);
    }
    kMin_ = -maxShift;
    lines_ = crossSize - 1 - minShift - kMin_ + 1;
    prefix_.assign(size_t(lines_) * (columns_ + 1), 0);
    for (int k = 0; k < lines_; ++k) {
        uint16_t *row = &prefix_[size_t(k) * (columns_ + 1)];
        uint16_t count = 0;
        for (int c = 0; c < columns_; ++c) {
            const int cross = k + kMin_ + shift[c];
            if (cross >= 0 && cross < crossSize && inside(c, cross)) ++count;
            row[c + 1] = count;
        }
    }
}

}  // namespace dlls
