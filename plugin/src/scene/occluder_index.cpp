#include "scene/occluder_index.h"

#include <algorithm>
#include <cmath>

namespace dlls {
namespace {

constexpr int kMaxBinsPerSide = 4096;
constexpr int kMaxSlabs = 1024;

// The bins [b0, b1] an interval [lo, hi] of one axis covers (empty when b0 > b1).
void binRange(double lo, double hi, double origin, double side, int bins, int &b0, int &b1) {
    const double f0 = std::floor((lo - origin) / side), f1 = std::floor((hi - origin) / side);
    b0 = f0 < 0 ? 0 : f0 >= bins ? bins : int(f0);
    b1 = f1 < 0 ? -1 : f1 >= bins ? bins - 1 : int(f1);
}

}  // namespace

OccluderIndex::OccluderIndex(const std::vector<Rect> &bounds) {
    if (bounds.empty()) return;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Rect &b : bounds) {
        x0 = std::min(x0, b.x);
        y0 = std::min(y0, b.y);
        x1 = std::max(x1, b.x + b.width);
        y1 = std::max(y1, b.y + b.height);
    }
    area_ = {x0, y0, x1 - x0, y1 - y0};
    const double longest = std::max({area_.width, area_.height, 1e-300});
    // About one bin per object, square, at most kMaxBinsPerSide a side; coarser while large
    // objects would repeat in too many bins (memory stays a few entries per object and bin).
    binSide_ = std::max(std::sqrt(area_.width * area_.height / double(bounds.size())),
                        longest / kMaxBinsPerSide);
    if (!(binSide_ > 0)) binSide_ = longest;
    const size_t n = bounds.size();
    auto countEntries = [&] {
        columns_ = std::clamp(int(std::ceil(area_.width / binSide_)), 1, kMaxBinsPerSide);
        rows_ = std::clamp(int(std::ceil(area_.height / binSide_)), 1, kMaxBinsPerSide);
        size_t total = 0;
        for (const Rect &b : bounds) {
            int i0, i1, j0, j1;
            binRange(b.x, b.x + b.width, area_.x, binSide_, columns_, i0, i1);
            binRange(b.y, b.y + b.height, area_.y, binSide_, rows_, j0, j1);
            if (i0 <= i1 && j0 <= j1) total += size_t(i1 - i0 + 1) * size_t(j1 - j0 + 1);
        }
        return total;
    };
    size_t total = countEntries();
    while (total > 8 * n + bins() && binSide_ < longest) {
        binSide_ *= 2;
        total = countEntries();
    }
    first_.assign(bins() + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            for (size_t b = 1; b < first_.size(); ++b) first_[b] += first_[b - 1];
            entries_.resize(total);
        }
        for (size_t k = 0; k < n; ++k) {
            const Rect &b = bounds[k];
            int i0, i1, j0, j1;
            binRange(b.x, b.x + b.width, area_.x, binSide_, columns_, i0, i1);
            binRange(b.y, b.y + b.height, area_.y, binSide_, rows_, j0, j1);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i) {
                    const size_t bin = size_t(j) * columns_ + size_t(i);
                    // Counting pass: sizes at bin + 1; filling pass: first_[bin] is the cursor.
                    if (pass == 0)
                        ++first_[bin + 1];
                    else
                        entries_[first_[bin]++] = uint32_t(k);
                }
        }
    }
    // The filling pass advanced each bin's start to the next bin's: shift back.
    for (size_t b = first_.size() - 1; b > 0; --b) first_[b] = first_[b - 1];
    first_[0] = 0;
}

bool OccluderIndex::query(Point2 pMin, Point2 pMax, Vector2 sMin, Vector2 sMax, double zMax,
                          std::vector<uint32_t> &out) const {
    const size_t start = out.size();
    if (std::isnan(zMax)) return false;
    if (bins() == 0 || zMax <= 0) return true;  // nothing to reach
    for (double v : {pMin.x, pMin.y, pMax.x, pMax.y, sMin.x, sMin.y, sMax.x, sMax.y, zMax})
        if (!std::isfinite(v)) return false;
    const double reach =
        zMax * std::max({std::abs(sMin.x), std::abs(sMax.x), std::abs(sMin.y), std::abs(sMax.y)});
    const int slabs = int(std::clamp(std::ceil(reach / binSide_), 1.0, double(kMaxSlabs)));
    int lastI0 = 1, lastI1 = 0, lastJ0 = 1, lastJ1 = 0;  // the previous slab's bins (none)
    for (int s = 0; s < slabs; ++s) {
        const double za = zMax * s / slabs, zb = s + 1 == slabs ? zMax : zMax * (s + 1) / slabs;
        // p + z sigma over the slab, per axis: extreme at the ends of both ranges (z >= 0).
        double lx = pMin.x + std::min(za * sMin.x, zb * sMin.x);
        double hx = pMax.x + std::max(za * sMax.x, zb * sMax.x);
        double ly = pMin.y + std::min(za * sMin.y, zb * sMin.y);
        double hy = pMax.y + std::max(za * sMax.y, zb * sMax.y);
        // Widened past rounding: the callers' own segment ends may differ by an ulp.
        const double padX = 1e-9 * (std::abs(lx) + std::abs(hx)) + 1e-6 * binSide_;
        const double padY = 1e-9 * (std::abs(ly) + std::abs(hy)) + 1e-6 * binSide_;
        lx -= padX, hx += padX, ly -= padY, hy += padY;
        int i0, i1, j0, j1;
        binRange(lx, hx, area_.x, binSide_, columns_, i0, i1);
        binRange(ly, hy, area_.y, binSide_, rows_, j0, j1);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                if (i >= lastI0 && i <= lastI1 && j >= lastJ0 && j <= lastJ1) continue;
                const size_t bin = size_t(j) * columns_ + size_t(i);
                out.insert(out.end(), entries_.begin() + first_[bin],
                           entries_.begin() + first_[bin + 1]);
            }
        if (i0 <= i1 && j0 <= j1) lastI0 = i0, lastI1 = i1, lastJ0 = j0, lastJ1 = j1;
    }
    std::sort(out.begin() + std::ptrdiff_t(start), out.end());
    out.erase(std::unique(out.begin() + std::ptrdiff_t(start), out.end()), out.end());
    return true;
}

}  // namespace dlls
