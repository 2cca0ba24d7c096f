#include "render/sampling/penumbra_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/base/footprint.h"
#include "render/base/render_inputs.h"
#include "render/sampling/irradiance.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/geometry_field.h"

namespace dlls {

namespace {

inline constexpr double kTileErrorTarget = 0.25 / 255;  // per-tile RMS error estimate to stop at
inline constexpr int kMinSamplesToStop = 64;
// Fewest samples a tile takes per visit: setting up a pixel (its sampler, sums, slot, the
// objects its rays can reach) is paid per visit, and the rays are computed 16 at a time
// (overhead spot: 8 per visit gave 20.5 M samples in the first second, 32 gave 23.4 M).
inline constexpr int64_t kSamplesPerVisit = 32;
// Pixels per unit of parallel work within a batch.
inline constexpr uint32_t kChunkPixels = 128;
// QMC error at N from the change since N/2: e(N/2) - e(N) = e(N) (2^0.75 - 1) for the
// N^-0.75 rate of a discontinuous integrand.
inline constexpr double kHalvingToError = 1 / (1.6817928305074290 - 1);

// Whether a tile estimates its error on reaching n samples (each doubling from 32 on).
inline bool estimatesAt(int n) {
    return n >= 32 && (n & (n - 1)) == 0;
}

}  // namespace

void PenumbraSampler::classify(const RenderInputs &in, const ShadowLayer &layer) {
    if (!layer.exists() || classified_) return;
    const HardShadows &fine = layer.shadows();
    classified_ = true;
    tiles_.clear();
    sums_.reset();
    const TileWindow &r = fine.region();
    const int w = r.x1 - r.x0, h = r.y1 - r.y0;
    slot_.assign(size_t(std::max(0, w)) * std::max(0, h), -1);
    // A tinted light's channels: a pixel is mixed where any channel's passes disagree.
    const int channels = layer.tinted() ? 3 : 1;
    TileWindow t = fine.touched();
    for (int c = 1; c < channels; ++c) t = unite(t, layer.channel(c).touched());
    window_ = t;
    if (emptyWindow(t)) return;
    // Pixels where the passes disagree, grown by the gap a penumbra fringe can hide between
    // neighbouring emitter points (and one pixel for the sweep's digital lines).
    const int classified = classifyRadius(in.light, *in.occluders, in.grid.scale, fine.passes());
    const bool everywhere = classified == kSampleEverywhere;
    const int radius = everywhere ? 0 : classified;
    const int x0 = everywhere ? r.x0 : std::max(r.x0, t.x0 - radius);
    const int x1 = everywhere ? r.x1 : std::min(r.x1, t.x1 + radius);
    const int y0 = everywhere ? r.y0 : std::max(r.y0, t.y0 - radius);
    const int y1 = everywhere ? r.y1 : std::min(r.y1, t.y1 + radius);
    const int bw = x1 - x0, bh = y1 - y0;
    window_ = {x0, y0, x1, y1};
    std::vector<uint8_t> grown(size_t(bw) * bh, everywhere ? 1 : 0);
    if (!everywhere) {
        std::vector<int> count(size_t(bw) * bh, 0);
        // Separable square dilation by running counts: rows in parallel, then column strips.
        parallelTiles(
            {0, 0, 1, bh}, 16, in.threads,
            [&](const TileWindow &tile) {
                std::vector<uint8_t> mixed(static_cast<size_t>(bw));
                for (int j = tile.y0; j < tile.y1; ++j) {
                    std::fill(mixed.begin(), mixed.end(), uint8_t(0));
                    if (j + y0 >= t.y0 && j + y0 < t.y1)
                        for (int c = 0; c < channels; ++c) {
                            const HardShadows &passes = layer.channel(c);
                            for (int i = std::max(x0, t.x0); i < std::min(x1, t.x1); ++i)
                                mixed[size_t(i - x0)] |= uint8_t(passes.mixed(i, j + y0));
                        }
                    int run = 0;
                    for (int i = -radius; i < bw; ++i) {
                        if (i + radius < bw) run += mixed[size_t(i + radius)];
                        if (i - radius - 1 >= 0) run -= mixed[size_t(i - radius - 1)];
                        if (i >= 0) count[size_t(j) * bw + i] = run;
                    }
                }
            },
            nullptr);
        parallelTiles(
            {0, 0, bw, 1}, 256, in.threads,
            [&](const TileWindow &strip) {
                const int i0 = strip.x0, n = strip.x1 - strip.x0;
                std::vector<int> run(static_cast<size_t>(n), 0);
                for (int j = -radius; j < bh; ++j) {
                    if (j + radius < bh) {
                        const int *add = &count[size_t(j + radius) * bw + i0];
                        for (int i = 0; i < n; ++i) run[size_t(i)] += add[i] > 0;
                    }
                    if (j - radius - 1 >= 0) {
                        const int *drop = &count[size_t(j - radius - 1) * bw + i0];
                        for (int i = 0; i < n; ++i) run[size_t(i)] -= drop[i] > 0;
                    }
                    if (j >= 0)
                        for (int i = 0; i < n; ++i)
                            grown[size_t(j) * bw + i0 + i] = run[size_t(i)] > 0;
                }
            },
            nullptr);
    }
    // Tiles on the global 32-pixel grid, so adaptivity does not depend on the window origin.
    const TileWindow &win = in.window;
    const int cx0 = std::max(x0, win.x0), cx1 = std::min(x1, win.x1);
    const int cy0 = std::max(y0, win.y0), cy1 = std::min(y1, win.y1);
    if (cx0 >= cx1 || cy0 >= cy1) return;
    const int tx0 = floorDiv(cx0, kTile), ty0 = floorDiv(cy0, kTile);
    const int tilesX = floorDiv(cx1 - 1, kTile) - tx0 + 1;
    const int tilesY = floorDiv(cy1 - 1, kTile) - ty0 + 1;
    std::vector<Tile> tiles(size_t(tilesX) * tilesY);
    int32_t slots = 0;
    for (int j = cy0; j < cy1; ++j)
        for (int i = cx0; i < cx1; ++i) {
            if (!grown[size_t(j - y0) * bw + (i - x0)]) continue;
            const size_t index = size_t(j - r.y0) * w + (i - r.x0);
            slot_[index] = slots++;
            tiles[size_t(floorDiv(j, kTile) - ty0) * tilesX + (floorDiv(i, kTile) - tx0)]
                .pixels.push_back(uint32_t(index));
        }
    for (Tile &tile : tiles)
        if (!tile.pixels.empty()) tiles_.push_back(std::move(tile));
    // Uninitialized: each tile zeroes its slots on its first visit (in the parallel batches;
    // zeroing 15 doubles per penumbra pixel here took most of the classification's time).
    sums_.reset(new PenumbraSums[size_t(slots)]);
    slotSamples_.assign(size_t(slots), 0);
}

void PenumbraSampler::sample(const RenderInputs &in, const ShadowLayer &layer,
                             const PenumbraWeights &weights, int cap, int budget, bool adaptive,
                             WorkCounters &work, double progressFrom) {
    if (tiles_.empty()) return;
    std::vector<Tile *> active;
    int64_t activePixels = 0;
    for (Tile &t : tiles_)
        if (!t.converged && t.samples < cap) {
            active.push_back(&t);
            activePixels += int64_t(t.pixels.size());
        }
    if (active.empty()) return;
    if (adaptive) {
        // A bounded batch: when the budget cannot give every active tile kSamplesPerVisit
        // samples, the tiles take turns, so a wide penumbra does not make one batch unbounded.
        // Tiles without an error estimate yet go first (round robin); then the tiles whose
        // next samples remove the most squared error: for e ~ N^-3/4, d(e^2)/dN ~ e^2 / N,
        // with e the last estimate carried to the tile's current count (an estimate below the
        // target counts as the target, so no tile starves before it may stop). Measured at
        // equal sample counts against plain round robin: overhead spot penumbra 1.03 -> 0.88 %,
        // poster 0.99 -> 0.86 %.
        std::rotate(active.begin(), active.begin() + long(cursor_ % active.size()), active.end());
        auto priority = [](const Tile &t) {
            if (t.errorSamples == 0) return std::numeric_limits<double>::infinity();
            const double e = std::max(t.error, kTileErrorTarget) *
                             std::pow(double(t.errorSamples) / t.samples, 0.75);
            return e * e / t.samples;
        };
        std::vector<std::pair<double, Tile *>> ranked;
        ranked.reserve(active.size());
        for (Tile *t : active) ranked.emplace_back(priority(*t), t);
        std::stable_sort(ranked.begin(), ranked.end(),
                         [](const auto &a, const auto &b) { return a.first > b.first; });
        for (size_t k = 0; k < ranked.size(); ++k) active[k] = ranked[k].second;
        size_t taken = 0;
        int64_t pixelsTaken = 0;
        while (
            taken < active.size() &&
            (taken == 0 ||
             (pixelsTaken + int64_t(active[taken]->pixels.size())) * kSamplesPerVisit <= budget)) {
            pixelsTaken += int64_t(active[taken]->pixels.size());
            ++taken;
        }
        cursor_ += taken;
        active.resize(taken);
        activePixels = pixelsTaken;
    }
    const IrradianceEstimator estimator(in.light, in.gel.get(), in.occluders.get(), 1, in.seed);
    // The error estimate's weight per channel: E0 without its moment terms from the kept
    // filter, or the E0 already written.
    const GeometryField *geometry = weights.gel ? &weights.geometry() : nullptr;
    const TileWindow &r = layer.shadows().region();
    const int rw = r.x1 - r.x0;
    // Each tile's samples this batch, then the work in chunks of a tile's pixels (so that the
    // threads share a batch of few, unequal tiles evenly).
    struct Chunk {
        size_t tile;
        uint32_t begin, end;
        double errorSquares = 0;
        int errorCount = 0;
    };
    std::vector<int> batchOf(active.size(), 0);
    std::vector<Chunk> chunks;
    for (size_t a = 0; a < active.size(); ++a) {
        const Tile &tile = *active[a];
        int batch = cap - tile.samples;
        if (adaptive) {
            const int64_t share =
                std::max<int64_t>(kSamplesPerVisit, budget / std::max<int64_t>(1, activePixels));
            batch = int(std::min<int64_t>(batch, share & ~int64_t(1)));
            // Land on the next power of two, where the error is estimated.
            int next = 16;
            while (next <= tile.samples) next *= 2;
            batch = std::min(batch, next - tile.samples);
        }
        batchOf[a] = std::max(0, batch);
        if (batch <= 0) continue;
        const uint32_t n = uint32_t(tile.pixels.size());
        for (uint32_t begin = 0; begin < n; begin += kChunkPixels)
            chunks.push_back({a, begin, std::min(n, begin + kChunkPixels)});
    }
    const bool sampled = parallelTiles(
        {0, 0, 1, int(chunks.size())}, 1, in.threads,
        [&](const TileWindow &range) {
            for (int c = range.y0; c < range.y1; ++c) {
                Chunk &chunk = chunks[size_t(c)];
                const Tile &tile = *active[chunk.tile];
                const int batch = batchOf[chunk.tile];
                const int reached = tile.samples + batch;
                const bool doubling = estimatesAt(reached);
                for (uint32_t p = chunk.begin; p < chunk.end; ++p) {
                    const uint32_t index = tile.pixels[p];
                    const int i = r.x0 + int(index % uint32_t(rw)),
                              j = r.y0 + int(index / uint32_t(rw));
                    PenumbraSums &s = sums_[size_t(slot_[index])];
                    if (tile.samples == 0) s.clear();
                    const PixelSampler sampler = estimator.samplerFor(i, j);
                    SampleBatch samples;
                    for (int n0 = tile.samples; n0 < reached; n0 += SampleBatch::kSize) {
                        estimator.samples(in.grid, sampler, i, j, n0, reached - n0, 0, samples);
                        for (int k = 0; k < samples.count; ++k) {
                            if (samples.onGel[k])
                                s.add(n0 + k, samples.fg[k],
                                      {samples.v[0][k], samples.v[1][k], samples.v[2][k]});
                        }
                    }
                    // At each power of two: the change of the ratio since the last one.
                    if (!doubling && reached != 16) continue;
                    double weight[3];
                    if (geometry) {
                        const double e0 = estimator.scale() * geometry->value(i, j).mean;
                        float f0[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
                        weights.gel->sample(i, j, f0);
                        for (int ch = 0; ch < 3; ++ch) weight[ch] = e0 * f0[ch];
                    } else {
                        const float *px = weights.e0Image +
                                          int64_t(j - in.window.y0) * weights.e0RowFloats +
                                          int64_t(i - in.window.x0) * 3;
                        for (int ch = 0; ch < 3; ++ch) weight[ch] = px[ch];
                    }
                    double worst = 0;
                    for (int ch = 0; ch < 3; ++ch) {
                        const double den = s.weight(ch);
                        if (den <= 0) continue;
                        const double ratio = s.visibleWeight(ch) / den;
                        if (doubling)
                            worst =
                                std::max(worst, kHalvingToError *
                                                    std::abs(ratio - s.lastRatio[ch]) * weight[ch]);
                        if (doubling || reached == 16) s.lastRatio[ch] = ratio;
                    }
                    chunk.errorSquares += worst * worst;
                    ++chunk.errorCount;
                }
            }
        },
        stage(in, progressFrom, 0.95));
    if (!sampled) {
        // Some tiles' sums took part of this batch: classify and sample afresh next time.
        classified_ = false;
        tiles_.clear();
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
    }
    checkpoint(in, 0.95);
    // Per tile, its chunks in order (the sums do not depend on the threads).
    uint64_t samples = 0, pixels = 0;
    for (size_t a = 0, c = 0; a < active.size(); ++a) {
        Tile &tile = *active[a];
        const int batch = batchOf[a];
        if (batch <= 0) continue;
        double errorSquares = 0;
        int errorCount = 0;
        for (; c < chunks.size() && chunks[c].tile == a; ++c) {
            errorSquares += chunks[c].errorSquares;
            errorCount += chunks[c].errorCount;
        }
        tile.samples += batch;
        const bool doubling = estimatesAt(tile.samples);
        for (uint32_t index : tile.pixels) slotSamples_[size_t(slot_[index])] = tile.samples;
        if (doubling) {
            tile.error = errorCount ? std::sqrt(errorSquares / errorCount) : 0;
            tile.errorSamples = tile.samples;
        }
        tile.converged =
            tile.samples >= cap || (adaptive && doubling && tile.samples >= kMinSamplesToStop &&
                                    tile.error < kTileErrorTarget);
        samples += uint64_t(batch) * tile.pixels.size();
        pixels += tile.pixels.size();
    }
    work.penumbraSamples += samples;
    work.penumbraPixels += pixels;
    work.shadowRays += samples;
}

void PenumbraSampler::restart() {
    for (Tile &t : tiles_) t = {std::move(t.pixels), 0, 0, 0, false};
    std::fill(slotSamples_.begin(), slotSamples_.end(), 0);
}

bool PenumbraSampler::converged() const {
    return std::all_of(tiles_.begin(), tiles_.end(), [](const Tile &t) { return t.converged; });
}

void PenumbraSampler::addTo(PassReport &r) const {
    for (const Tile &t : tiles_) {
        r.penumbraSamples = std::max(r.penumbraSamples, t.samples);
        r.penumbraPixels += t.pixels.size();
        r.estimatedError = std::max(r.estimatedError, t.error);
    }
}

}  // namespace dlls
