#include "render/shadows/occluder_field.h"

#include <algorithm>
#include <limits>

#include "render/base/footprint.h"

namespace dlls {
namespace {

constexpr int kBandRows = 16;

}  // namespace

OccluderField::OccluderField(const OccluderSet &set, const PixelGrid &grid, const TileWindow &box,
                             int threads)
    : box_(box) {
    const size_t w = size_t(std::max(0, box.x1 - box.x0)), h = size_t(std::max(0, box.y1 - box.y0));
    tallest_.assign(w * h, kNone);
    first_.assign(w * h + 1, 0);
    if (w == 0 || h == 0) return;
    const std::vector<Occluder> &occluders = set.occluders();
    // Each occluder's pixels in the box (its mask's bounds), once.
    std::vector<TileWindow> pixels(occluders.size());
    for (size_t o = 0; o < occluders.size(); ++o)
        pixels[o] = pixelsCovering(occluders[o].mask->bounds(), grid, box);
    // (A profiled top differs from pixel to pixel: not one run's height.)
    auto resting = [&](const Occluder &o) {
        return o.bottom <= 0 && o.transmittance() <= 0 && !o.relief;
    };
    // Visits the covered pixel centres of every occluder meeting rows [y0, y1), in scene order.
    auto stamp = [&](int y0, int y1, auto &&visit) {
        for (size_t o = 0; o < occluders.size(); ++o) {
            const TileWindow &p = pixels[o];
            const int j0 = std::max(p.y0, y0), j1 = std::min(p.y1, y1);
            if (p.x0 >= p.x1 || j0 >= j1) continue;
            const OccluderMask &mask = *occluders[o].mask;
            for (int j = j0; j < j1; ++j)
                for (int i = p.x0; i < p.x1; ++i)
                    if (const Point2 centre = grid.canvasFromPixel(i + 0.5, j + 0.5);
                        mask.binaryAt(centre))
                        visit(uint32_t(o), index(i, j), centre);
        }
    };
    // Counts (at k + 1), and the tallest resting opaque occluder per pixel.
    parallelTiles(
        {0, box.y0, 1, box.y1}, kBandRows, threads,
        [&](const TileWindow &t) {
            stamp(t.y0, t.y1, [&](uint32_t o, size_t k, Point2) {
                if (!resting(occluders[o])) {
                    ++first_[k + 1];
                    return;
                }
                const uint32_t held = tallest_[k];
                if (held == kNone || occluders[o].top > occluders[held].top) tallest_[k] = o;
            });
        },
        nullptr);
    for (size_t k = 1; k < first_.size(); ++k) first_[k] += first_[k - 1];
    entries_.resize(first_.back());
    if (set.profiled()) tops_.resize(first_.back());
    std::vector<uint32_t> cursor(first_.begin(), first_.end() - 1);
    parallelTiles(
        {0, box.y0, 1, box.y1}, kBandRows, threads,
        [&](const TileWindow &t) {
            stamp(t.y0, t.y1, [&](uint32_t o, size_t k, Point2 centre) {
                if (resting(occluders[o])) return;
                if (!tops_.empty())
                    tops_[cursor[k]] = occluders[o].relief
                                           ? float(occluders[o].relief->heightAt(centre))
                                           : std::numeric_limits<float>::quiet_NaN();
                entries_[cursor[k]++] = o;
            });
        },
        nullptr);
}

}  // namespace dlls
