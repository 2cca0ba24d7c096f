#include "render/render_state.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "render/coarse_taps.h"
#include "render/footprint.h"
#include "render/geometry_field.h"
#include "render/irradiance.h"

namespace dlls {
namespace {

constexpr int kTile = 32;                        // adaptive-sampling tiles, on the global grid
constexpr int64_t kBatchSampleBudget = 1 << 15;  // penumbra samples per batch within a pass
constexpr double kTileErrorTarget = 0.25 / 255;  // per-tile RMS error estimate to stop at
constexpr int kMinSamplesToStop = 64;
// Fewest samples a tile takes per visit: setting up a pixel (its sampler, sums, slot, the
// objects its rays can reach) is paid per visit, and the rays are computed 16 at a time
// (overhead spot: 8 per visit gave 20.5 M samples in the first second, 32 gave 23.4 M).
constexpr int64_t kSamplesPerVisit = 32;
// Pixels per unit of parallel work within a batch.
constexpr uint32_t kChunkPixels = 128;
// QMC error at N from the change since N/2: e(N/2) - e(N) = e(N) (2^0.75 - 1) for the
// N^-0.75 rate of a discontinuous integrand.
constexpr double kHalvingToError = 1 / (1.6817928305074290 - 1);

// The steady clock in microseconds (progressive passes' budgets).
double steadyMicros() {
    return std::chrono::duration<double, std::micro>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Whether a tile estimates its error on reaching n samples (each doubling from 32 on).
bool estimatesAt(int n) {
    return n >= 32 && (n & (n - 1)) == 0;
}

int progressiveCap(const RenderInputs &in) {
    if (in.sampleCap > 0) return in.sampleCap;
    return in.light.hasBlur() ? 1024 : 256;
}

void countGelFiltering(const Light &light, WorkCounters &work) {
    ++work.gelFilterings;
    if (light.hasBlur()) ++work.blurFilterings;
}

// Counts the window's tiles inside and outside the footprint.
void countTiles(const TileWindow &window, const TileWindow &footprint, WorkCounters &work) {
    for (int y = window.y0; y < window.y1; y += kTile)
        for (int x = window.x0; x < window.x1; x += kTile) {
            const bool inside = x < footprint.x1 && x + kTile > footprint.x0 && y < footprint.y1 &&
                                y + kTile > footprint.y0 && !emptyWindow(footprint);
            ++(inside ? work.tilesShaded : work.tilesSkipped);
        }
}

void checkpoint(const RenderInputs &in, double fraction) {
    if (in.progress && in.progress(fraction))
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
}

// Maps a stage's progress into [lo, hi] of the call's.
std::function<bool(double)> stage(const RenderInputs &in, double lo, double hi) {
    if (!in.progress) return nullptr;
    return [&in, lo, hi](double f) { return in.progress(lo + (hi - lo) * f); };
}

// How far classification grows the pixels where K passes disagree: over the fringe of a
// penumbra that no pass's emitter point reached (edges move at most w = penumbraWidthPixels
// over the emitter, K points leave gaps of about w / K along it; what no point saw hides less
// than about 1/K of the emitter; the rim passes bound it to a sliver), plus one pixel for the
// sweeps' digital lines. Measured on the poster with 8 interior passes: growing by w K^(-2/3)
// instead (24 % more penumbra pixels) changed no error digit.
// Beyond this, the gap between neighbouring passes' shadows is so wide that the passes say
// little: every pixel is sampled instead (bounded by the window, and window independent).
constexpr int kMaxClassifyRadius = 64;

// The classification's dilation radius, or kSampleEverywhere.
constexpr int kSampleEverywhere = -1;
int classifyRadius(const Light &light, const OccluderSet &occluders, double scale, int passes) {
    const double w = HardShadows::penumbraWidthPixels(light, occluders, scale);
    const double radius = 1 + std::ceil(w / std::max(1, passes));
    return radius <= kMaxClassifyRadius ? int(radius) : kSampleEverywhere;
}

}  // namespace

void RenderState::sync(const RenderInputs &in, WorkCounters &work, GelStart gelStart) {
    const Light &l = in.light;
    const LightParams &p = l.params;
    const TileWindow footprint = pixelsCovering(lightFootprint(l), in.grid, in.window);
    countTiles(in.window, footprint, work);

    const GelKey gelKey{in.gel.get(),    l.textureCenter.x, l.textureCenter.y, l.textureSize.x,
                        l.textureSize.y, p.gelRotationDeg,  p.blurA,           p.blurB,
                        p.blurAngleDeg,  in.grid.origin.x,  in.grid.origin.y,  in.grid.scale,
                        footprint.x0,    footprint.y0,      footprint.x1,      footprint.y1};
    bool resetSamples = false;
    if (gelStart == GelStart::None) {
        // The caller filters band by band; what is kept is reset (nothing must read it).
        gel_.reset();
        fullGel_.reset();
        gelKey_.reset();
        unshadowedKey_.reset();
        if (!emptyWindow(footprint)) countGelFiltering(l, work);
    } else if (!gelKey_ || !(*gelKey_ == gelKey)) {
        const FilteredGel::Mode mode = gelStart == GelStart::Preview ? FilteredGel::Mode::Preview
                                       : gelStart == GelStart::FirstLook
                                           ? FilteredGel::Mode::FirstLook
                                           : FilteredGel::Mode::Immediate;
        // The old filter first, so that the new one is built in its buffers (a rect or blur
        // drag replaces the filter every frame).
        unshadowedKey_.reset();
        gel_.reset();
        fullGel_.reset();
        gel_ = std::make_unique<FilteredGel>(l, in.gel, in.grid, footprint, in.threads, mode,
                                             &gelStorage_);
        ++gelBuilds_;
        if (!emptyWindow(footprint)) countGelFiltering(l, work);
        gelKey_ = gelKey;
        resetSamples = true;
        checkpoint(in, 0.1);
    }
    while (gelStart == GelStart::Full && gelIsStandIn()) refineGel(in, work);

    if (hasOccluders(in)) {
        // The classification looks at neighbours: keep a halo so a pixel's level never
        // depends on where the window was cut.
        const int radius = classifyRadius(l, *in.occluders, in.grid.scale, kClassifyPasses);
        const int halo = 1 + (radius == kSampleEverywhere ? 0 : radius);
        if (syncLayer(fine_, in, *in.occluders, 1, halo)) {
            classified_ = false;
            tiles_.clear();
            resetSamples = true;
        }
        if (syncLayer(coarse_, in, in.coarseOccluders ? *in.coarseOccluders : *in.occluders,
                      kCoarseFactor, 2))
            resetSamples = true;
    } else if (fine_.shadows || coarse_.shadows) {
        fine_ = {};
        coarse_ = {};
        classified_ = false;
        tiles_.clear();
        resetSamples = true;
    }
    if (resetSamples) {
        for (PenumbraTile &t : tiles_) t = {std::move(t.pixels), 0, 0, 0, false};
        std::fill(slotSamples_.begin(), slotSamples_.end(), 0);
        pass_ = 0;
        converged_ = false;
    }
}

bool RenderState::syncLayer(ShadowLayer &layer, const RenderInputs &in,
                            const OccluderSet &occluders, int factor, int halo) {
    const Light &l = in.light;
    const LightParams &p = l.params;
    const PixelGrid grid{in.grid.origin, in.grid.scale / factor};
    const TileWindow grown{floorDiv(in.window.x0, factor) - halo,
                           floorDiv(in.window.y0, factor) - halo,
                           floorDiv(in.window.x1 + factor - 1, factor) + halo,
                           floorDiv(in.window.y1 + factor - 1, factor) + halo};
    const TileWindow region = pixelsCovering(lightFootprint(l), grid, grown);
    const bool fan = l.alphaE > 0;  // the rect moves the fan's apex only then
    const ShadowKey key{&occluders,
                        l.shadowDir.x,
                        l.shadowDir.y,
                        p.alphaS,
                        p.blurA,
                        p.blurB,
                        p.blurAngleDeg,
                        l.alphaE,
                        l.gelHeight,
                        fan ? l.textureCenter.x : 0,
                        fan ? l.textureCenter.y : 0,
                        grid.origin.x,
                        grid.origin.y,
                        grid.scale,
                        grown.x0,
                        grown.y0,
                        grown.x1,
                        grown.y1,
                        in.seed};
    // The passes cover the footprint they were made for; a footprint inside it (a rect drag
    // that does not grow the light) keeps them.
    const TileWindow &old = layer.region;
    const bool covered = emptyWindow(region) || (region.x0 >= old.x0 && region.y0 >= old.y0 &&
                                                 region.x1 <= old.x1 && region.y1 <= old.y1);
    if (layer.key && *layer.key == key && covered) return false;
    layer.key = key;
    layer.grid = grid;
    layer.factor = factor;
    layer.region = region;
    layer.stale = true;
    if (!layer.shadows)
        layer.shadows = std::make_unique<HardShadows>(TileWindow{0, 0, 0, 0}, kTile);
    return true;
}

void RenderState::addHardPasses(ShadowLayer &layer, const RenderInputs &in,
                                const OccluderSet &occluders, int total, WorkCounters &work) {
    if (!layer.shadows) return;
    if (layer.stale) {
        layer.shadows->reset(layer.region);
        layer.stale = false;
    }
    if (layer.shadows->passes() >= total) return;
    const bool done =
        layer.shadows->addPasses(in.light, occluders, layer.grid, total - layer.shadows->passes(),
                                 in.threads, work, stage(in, 0.1, 0.5));
    work.shadowTiles = layer.shadows->shadowTileCount();
    if (!done) {
        layer.key.reset();  // a cancelled pass leaves partial sums: rebuild next time
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
    }
}

void RenderState::refineGel(const RenderInputs &in, WorkCounters &work) {
    if (!gelIsStandIn()) return;
    // Set up (cheap) and the first bands in one unit, so the unit's time is representative.
    if (!fullGel_)
        fullGel_ = std::make_unique<FilteredGel>(in.light, in.gel, in.grid, gel_->window(),
                                                 in.threads, FilteredGel::Mode::Deferred);
    fullGel_->refine(2, in.threads);  // 64 rows: one band per thread on 2 cores
    if (!fullGel_->complete()) return;
    gel_ = std::move(fullGel_);
    ++gelBuilds_;
    countGelFiltering(in.light, work);
}

void RenderState::classify(const RenderInputs &in) {
    if (!fine_.shadows || classified_) return;
    const HardShadows &fine = *fine_.shadows;
    classified_ = true;
    tiles_.clear();
    sums_.reset();
    const TileWindow &r = fine.region();
    const int w = r.x1 - r.x0, h = r.y1 - r.y0;
    slot_.assign(size_t(std::max(0, w)) * std::max(0, h), -1);
    const TileWindow &t = fine.touched();
    classifiedWindow_ = t;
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
    classifiedWindow_ = {x0, y0, x1, y1};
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
                        for (int i = std::max(x0, t.x0); i < std::min(x1, t.x1); ++i)
                            mixed[size_t(i - x0)] = fine.mixed(i, j + y0);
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
    std::vector<PenumbraTile> tiles(size_t(tilesX) * tilesY);
    int32_t slots = 0;
    for (int j = cy0; j < cy1; ++j)
        for (int i = cx0; i < cx1; ++i) {
            if (!grown[size_t(j - y0) * bw + (i - x0)]) continue;
            const size_t index = size_t(j - r.y0) * w + (i - r.x0);
            slot_[index] = slots++;
            tiles[size_t(floorDiv(j, kTile) - ty0) * tilesX + (floorDiv(i, kTile) - tx0)]
                .pixels.push_back(uint32_t(index));
        }
    for (PenumbraTile &tile : tiles)
        if (!tile.pixels.empty()) tiles_.push_back(std::move(tile));
    // Uninitialized: each tile zeroes its slots on its first visit (in the parallel batches;
    // zeroing 15 doubles per penumbra pixel here took most of the classification's time).
    sums_.reset(new PenumbraSums[size_t(slots)]);
    slotSamples_.assign(size_t(slots), 0);
}

void RenderState::samplePenumbra(const RenderInputs &in, int cap, int budget, bool adaptive,
                                 WorkCounters &work, const float *e0Image, int64_t e0RowFloats,
                                 double progressFrom) {
    if (tiles_.empty()) return;
    std::vector<PenumbraTile *> active;
    int64_t activePixels = 0;
    for (PenumbraTile &t : tiles_)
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
        auto priority = [](const PenumbraTile &t) {
            if (t.errorSamples == 0) return std::numeric_limits<double>::infinity();
            const double e = std::max(t.error, kTileErrorTarget) *
                             std::pow(double(t.errorSamples) / t.samples, 0.75);
            return e * e / t.samples;
        };
        std::vector<std::pair<double, PenumbraTile *>> ranked;
        ranked.reserve(active.size());
        for (PenumbraTile *t : active) ranked.emplace_back(priority(*t), t);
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
    const GeometryField *geometry = gel_ ? &geometryFor(in) : nullptr;
    const TileWindow &r = fine_.shadows->region();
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
        const PenumbraTile &tile = *active[a];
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
                const PenumbraTile &tile = *active[chunk.tile];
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
                            if (samples.onGel[k]) s.add(n0 + k, samples.fg[k], samples.v[k]);
                        }
                    }
                    // At each power of two: the change of the ratio since the last one.
                    if (!doubling && reached != 16) continue;
                    double weight[3];
                    if (geometry) {
                        const double e0 = estimator.scale() * geometry->value(i, j).mean;
                        float f0[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
                        gel_->sample(i, j, f0);
                        for (int ch = 0; ch < 3; ++ch) weight[ch] = e0 * f0[ch];
                    } else {
                        const float *px = e0Image + int64_t(j - in.window.y0) * e0RowFloats +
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
        PenumbraTile &tile = *active[a];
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

const GeometryField &RenderState::geometryFor(const RenderInputs &in) {
    const Light &l = in.light;
    const TileWindow &fp = gel_->window();
    const GeometryKey key{l.centerSlope.x,
                          l.centerSlope.y,
                          l.textureCenter.x,
                          l.textureCenter.y,
                          l.alphaE,
                          l.gelHeight,
                          l.onePlusTan2,
                          l.kernelAxisA.x,
                          l.kernelAxisA.y,
                          l.kernelAxisB.x,
                          l.kernelAxisB.y,
                          in.grid.origin.x,
                          in.grid.origin.y,
                          in.grid.scale,
                          fp.x0,
                          fp.y0,
                          fp.x1,
                          fp.y1};
    if (!geometry_ || !(*geometryKey_ == key)) {
        geometry_ = std::make_unique<GeometryField>(l, in.grid, fp, in.threads);
        ++geometryBuilds_;
        geometryKey_ = key;
    }
    return *geometry_;
}

const UnshadowedImage &RenderState::unshadowedFor(const RenderInputs &in, bool store) {
    const GeometryField &geometry = geometryFor(in);
    const UnshadowedKey key{gelBuilds_, geometryBuilds_,
                            in.light.params.intensity * in.light.normalizationFactor};
    if (!unshadowedKey_ || !(*unshadowedKey_ == key)) {
        unshadowed_.prepare(*gel_, geometry, float(key.scale), in.threads);
        unshadowedKey_ = key;
    } else if (store) {
        unshadowed_.materialise(in.threads);  // asked again: worth storing
    }
    return unshadowed_;
}

const RenderState::WritePlan &RenderState::planWrite(const TileWindow &fp) const {
    WritePlan &plan = plan_;  // (its buffers keep their capacity from the last frame)
    plan.cv = {0, 0, 0, 0};
    plan.cw = plan.ci0 = plan.ci1 = 0;
    plan.rowLit.clear();
    // The full-resolution passes show once they can classify (16), the coarse ones before.
    plan.fine = fine_.active() && classified_ ? fine_.shadows.get() : nullptr;
    plan.coarse = coarse_.active() ? coarse_.shadows.get() : nullptr;
    const HardShadows *fine = plan.fine, *coarse = plan.coarse;
    TileWindow &cv = plan.cv;
    std::vector<float> &coarseRows = plan.coarseRows;
    int &cw = plan.cw;
    // The coarse visibility over its touched window, padded by one cell of edge values.
    if (!fine && coarse && !emptyWindow(coarse->touched())) {
        const TileWindow &t = coarse->touched(), &r = coarse->region();
        cv = {t.x0 - 1, t.y0 - 1, t.x1 + 1, t.y1 + 1};
        cw = cv.x1 - cv.x0;
        coarseRows.resize(size_t(cw) * (cv.y1 - cv.y0));
        for (int b = cv.y0; b < cv.y1; ++b)
            for (int a = cv.x0; a < cv.x1; ++a)
                coarseRows[size_t(b - cv.y0) * cw + (a - cv.x0)] = coarse->visibility(
                    std::clamp(a, r.x0, r.x1 - 1), std::clamp(b, r.y0, r.y1 - 1));
    } else {
        plan.coarse = coarse = nullptr;
    }
    // Per output column: its coarse taps (the same on every row); per coarse row: whether it is
    // lit throughout (two such rows make a row of output lit).
    CoarseTaps &taps = plan.taps;
    std::vector<uint8_t> &rowLit = plan.rowLit;
    int &ci0 = plan.ci0, &ci1 = plan.ci1;
    if (coarse) {
        const int f = coarse_.factor;
        ci0 = std::max(fp.x0, cv.x0 * f + f / 2);
        ci1 = std::max(ci0, std::min(fp.x1, (cv.x1 - 1) * f + f / 2));
        taps = coarseTaps(ci0, ci1, f, cv.x0, cv.x1);
        for (int b = cv.y0; b < cv.y1; ++b) {
            const float *row = &coarseRows[size_t(b - cv.y0) * cw];
            rowLit.push_back(std::all_of(row, row + cw, [](float v) { return v == 1; }));
        }
    }
    return plan;
}

void RenderState::writeRows(const RenderInputs &in, const WritePlan &plan,
                            const UnshadowedImage *e0, const TileWindow &fp, int y0, int y1,
                            float *out, int64_t rowFloats) const {
    const TileWindow &win = in.window;
    const HardShadows *fine = plan.fine, *coarse = plan.coarse;
    const TileWindow &cv = plan.cv;
    const std::vector<float> &coarseRows = plan.coarseRows;
    const int cw = plan.cw, ci0 = plan.ci0, ci1 = plan.ci1;
    const CoarseTaps &taps = plan.taps;
    const std::vector<uint8_t> &rowLit = plan.rowLit;
    parallelTiles(
        {0, std::max(y0, win.y0), 1, std::min(y1, win.y1)}, 8, in.threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *row = out + int64_t(j - win.y0) * rowFloats;
                const bool dark = j < fp.y0 || j >= fp.y1 || fp.x0 >= fp.x1;
                if (dark) {
                    if (e0) std::fill(row, row + int64_t(win.x1 - win.x0) * 3, 0.0f);
                    continue;
                }
                float *px = row + int64_t(fp.x0 - win.x0) * 3;
                if (e0) {
                    // Beside the footprint: exactly dark.
                    std::fill(row, row + int64_t(fp.x0 - win.x0) * 3, 0.0f);
                    std::fill(row + int64_t(fp.x1 - win.x0) * 3, row + int64_t(win.x1 - win.x0) * 3,
                              0.0f);
                    e0->row(j, px);
                }
                if (fine) {
                    const TileWindow &r = fine->region();
                    const TileWindow &touched = classifiedWindow_;
                    if (j < touched.y0 || j >= touched.y1) continue;
                    // Only where some pass found a shadow, or a penumbra was sampled, does the
                    // ratio differ from 1.
                    const int i0 = std::max(fp.x0, touched.x0), i1 = std::min(fp.x1, touched.x1);
                    const double passes = fine->meanPasses();
                    // The row's slots, indexed by i - r.x0 (no pointer before the array).
                    const int32_t *slots =
                        classified_ ? &slot_[size_t(j - r.y0) * (r.x1 - r.x0)] : nullptr;
                    for (int i = i0; i < i1; ++i) {
                        float *p = px + int64_t(i - fp.x0) * 3;
                        // Outside penumbrae, and in penumbra pixels with fewer than 8 samples
                        // (noisier than the passes; their sums start at their first visit),
                        // the passes' visibility.
                        const int32_t slot = slots ? slots[i - r.x0] : -1;
                        const double taken = slot >= 0 ? slotSamples_[size_t(slot)] : 0;
                        if (taken < 8) {
                            const float hard = fine->visibility(i, j);
                            if (hard != 1)
                                for (int c = 0; c < 3; ++c) p[c] *= hard;
                            continue;
                        }
                        // The sampled ratio, with the K hard passes as a prior worth K samples
                        // fading to none at 2K samples: the first samples cannot make the
                        // estimate worse than the passes, and from 2K on the estimate is the
                        // sampled ratio alone (unbiased).
                        const PenumbraSums &s = sums_[size_t(slot)];
                        if (taken >= 2 * passes) {
                            for (int c = 0; c < 3; ++c) {
                                const double den = s.weight(c);
                                p[c] *= float(den > 0 ? s.visibleWeight(c) / den
                                                      : fine->visibility(i, j));
                            }
                            continue;
                        }
                        const double hard = fine->visibility(i, j);
                        const double prior = passes - taken / 2;
                        const double norm = 1 / (prior + taken);
                        for (int c = 0; c < 3; ++c) {
                            const double den = s.weight(c);
                            const double mc = den > 0 ? s.visibleWeight(c) / den : hard;
                            p[c] *= float((prior * hard + taken * mc) * norm);
                        }
                    }
                } else if (coarse) {
                    const int f = coarse_.factor;
                    // Bilinear from the padded coarse visibility (no clamps in the loop); pixels
                    // whose four cells are not all in it are lit.
                    const double y = (j + 0.5) / f - 0.5;
                    const int b = int(std::floor(y));
                    if (b < cv.y0 || b + 1 >= cv.y1) continue;
                    const float fy = float(y - b);
                    if (rowLit[size_t(b - cv.y0)] && rowLit[size_t(b + 1 - cv.y0)]) continue;
                    const float *r0 = &coarseRows[size_t(b - cv.y0) * cw], *r1 = r0 + cw;
                    for (int i = ci0; i < ci1; ++i) {
                        const int a = taps.cell[size_t(i - ci0)];
                        const float fx = taps.weight[size_t(i - ci0)];
                        const float top = r0[a] + (r0[a + 1] - r0[a]) * fx;
                        const float v = top + (r1[a] + (r1[a + 1] - r1[a]) * fx - top) * fy;
                        if (v == 1) continue;
                        float *p = px + int64_t(i - fp.x0) * 3;
                        for (int c = 0; c < 3; ++c) p[c] *= v;
                    }
                }
            }
        },
        nullptr);
}

void RenderState::write(const RenderInputs &in, const UnshadowedImage &e0, float *out,
                        int64_t rowFloats) const {
    writeRows(in, planWrite(e0.window()), &e0, e0.window(), in.window.y0, in.window.y1, out,
              rowFloats);
}

namespace {

// Rows per band of a oneShot render: at least 64, and four kernel reaches (the rows a band's
// filter reads beyond its own are then at most half of them).
int oneShotBandRows(const Light &light, const PixelGrid &grid) {
    const double reach = std::max(light.params.blurA, light.params.blurB) * grid.scale;
    const double rows = std::clamp(4 * reach, 64.0, 1024.0);
    return int(std::ceil(rows / 32)) * 32;
}

}  // namespace

void RenderState::writeBanded(const RenderInputs &in, Quality level, float *out, int64_t rowFloats,
                              bool shadows, double from, double to) {
    const Light &l = in.light;
    const TileWindow &win = in.window;
    const TileWindow fp = pixelsCovering(lightFootprint(l), in.grid, win);
    const WritePlan none;
    const WritePlan &plan = shadows ? planWrite(fp) : none;
    const UnshadowedImage dark;  // rows beside the footprint
    if (emptyWindow(fp)) {
        writeRows(in, plan, &dark, dark.window(), win.y0, win.y1, out, rowFloats);
        return;
    }
    const GeometryField geometry(l, in.grid, fp, in.threads);
    const float scale = float(l.params.intensity * l.normalizationFactor);
    // Draft may use the coarser gel stand-in, as renderLevel's does.
    const FilteredGel::Mode mode =
        level == Quality::Draft ? FilteredGel::Mode::Preview : FilteredGel::Mode::Immediate;
    const int band = oneShotBandRows(l, in.grid);
    FilteredGel::Storage storage;  // one band's buffers, reused by the next
    for (int y0 = win.y0; y0 < win.y1; y0 += band) {
        const int y1 = std::min(win.y1, y0 + band);
        const TileWindow rows{fp.x0, std::max(fp.y0, y0), fp.x1, std::min(fp.y1, y1)};
        if (emptyWindow(rows)) {
            writeRows(in, plan, &dark, dark.window(), y0, y1, out, rowFloats);
            continue;
        }
        const FilteredGel gel(l, in.gel, in.grid, rows, in.threads, mode, &storage);
        UnshadowedImage e0;
        e0.prepare(gel, geometry, scale, in.threads);
        writeRows(in, plan, &e0, e0.window(), y0, y1, out, rowFloats);
        checkpoint(in, from + (to - from) * double(y1 - win.y0) / double(win.y1 - win.y0));
    }
}

PassReport RenderState::report() const {
    PassReport r;
    r.pass = pass_;
    r.hardPasses = fine_.active()     ? fine_.shadows->passes()
                   : coarse_.active() ? coarse_.shadows->passes()
                                      : 0;
    for (const PenumbraTile &t : tiles_) {
        r.penumbraSamples = std::max(r.penumbraSamples, t.samples);
        r.penumbraPixels += t.pixels.size();
        r.estimatedError = std::max(r.estimatedError, t.error);
    }
    r.converged = converged_;
    return r;
}

PassReport RenderState::renderLevel(const RenderInputs &in, Quality level, float *out,
                                    int64_t rowFloats, WorkCounters &work) {
    // Draft may use the coarser gel stand-in; preview and final filter at full resolution
    // (the stand-in misses sharp gel detail by up to ~10/255 in lit regions).
    const bool banded = in.oneShot && level != Quality::Reference;
    sync(in, work,
         banded                    ? GelStart::None
         : level == Quality::Draft ? GelStart::Preview
                                   : GelStart::Full);
    const bool blur = in.light.hasBlur();
    const int finalSamples = in.sampleCap > 0 ? in.sampleCap : defaultSamples(Quality::Final, blur);
    const OccluderSet *coarseSet =
        in.coarseOccluders ? in.coarseOccluders.get() : in.occluders.get();
    // Without raised objects there are no passes to take (and no set to pass).
    if (hasOccluders(in)) {
        switch (level) {
            case Quality::Draft:
                addHardPasses(coarse_, in, *coarseSet, 1, work);
                break;
            case Quality::Preview:
                addHardPasses(coarse_, in, *coarseSet, kPreviewPasses, work);
                break;
            default:
                addHardPasses(fine_, in, *in.occluders, kClassifyPasses, work);
                classify(in);
                // (A oneShot final samples once E0 is written: it weighs the error estimate.)
                if (!banded) samplePenumbra(in, finalSamples, 0, false, work);
                break;
        }
    }
    pass_ = std::max(pass_, 1);
    if (!banded) {
        write(in, unshadowedFor(in, true), out, rowFloats);
    } else if (level == Quality::Final && hasOccluders(in)) {
        writeBanded(in, level, out, rowFloats, false, 0.5, 0.6);
        samplePenumbra(in, finalSamples, 0, false, work, out, rowFloats, 0.6);
        const TileWindow fp = pixelsCovering(lightFootprint(in.light), in.grid, in.window);
        writeRows(in, planWrite(fp), nullptr, fp, in.window.y0, in.window.y1, out, rowFloats);
    } else {
        writeBanded(in, level, out, rowFloats, true, 0.5, 1.0);
    }
    return report();
}

PassReport RenderState::advance(const RenderInputs &in, float *out, int64_t rowFloats,
                                WorkCounters &work) {
    // Each pass does units of work until its time budget is spent (at least one unit), so a
    // pass stays bounded whatever the scene costs per unit. Only the grouping into passes
    // depends on timing: every unit continues a fixed sequence (hard passes, per-pixel
    // samples in order, stopping decisions at powers of two), so the converged image does not.
    const auto now = [&] { return in.clock ? in.clock() : steadyMicros(); };
    const double start = now();
    // Until a write is timed, assume 2.5 ns per window pixel (measured: 4.7-5 ms at 1080p).
    const double windowPixels =
        double(in.window.x1 - in.window.x0) * double(in.window.y1 - in.window.y0);
    const double writeEstimate = writeMicros_ > 0 ? writeMicros_ : 0.0025 * windowPixels;
    const double deadline = start + double(in.passBudgetMicros - int64_t(writeEstimate));
    sync(in, work, GelStart::FirstLook);
    if (!converged_) {
        ++pass_;
        const OccluderSet *coarseSet =
            in.coarseOccluders ? in.coarseOccluders.get() : in.occluders.get();
        // A unit starts only when the last unit of its kind would still end before the
        // deadline (the first unit of a pass always runs), so a pass overshoots its budget by
        // at most the misjudgement of one unit, not by a whole unit.
        // Storing E0 (the second pass over one light) counts as this pass's first unit.
        const bool wasStored = unshadowed_.materialised();
        unshadowedFor(in, true);
        bool first = wasStored || !unshadowed_.materialised();
        auto fits = [&](double unitMicros) {
            const bool ok = first || now() + double(int64_t(unitMicros)) <= deadline;
            first = false;
            return ok;
        };
        auto timed = [&](double &unitMicros, auto &&unit) {
            const double t0 = now();
            unit();
            unitMicros = now() - t0;
        };
        // 1. The preview first (what a drag shows). Partial sets of hard passes are not
        // monotone in error (one central pass can beat three), so a pass shows 1 or all 8.
        // When the 8 would not end within the budget (at the last preview's cost per pass),
        // this pass shows the central one (the draft's) and the next completes the preview.
        // (A pass that has already stored E0 completes the preview only if it fits.)
        auto previewPending = [&] {
            return fine_.shadows &&
                   (!coarse_.active() || coarse_.shadows->passes() < kPreviewPasses);
        };
        if (previewPending()) {
            const int have = coarse_.active() ? coarse_.shadows->passes() : 0;
            const double rest = coarsePassMicros_ * (kPreviewPasses - have);
            const bool overruns = coarsePassMicros_ > 0 && now() + double(int64_t(rest)) > deadline;
            const int target = have == 0 && overruns ? 1 : kPreviewPasses;
            if (have == 0 || fits(rest)) {
                double micros = 0;
                timed(micros, [&] { addHardPasses(coarse_, in, *coarseSet, target, work); });
                coarsePassMicros_ = micros / (target - have);
            }
            first = false;
        }
        // The rest waits for the whole preview (the passes show it until they classify).
        if (!previewPending()) {
            // 2. The full-resolution gel filter, band by band, in place of the preview's coarser
            // one (before any penumbra sample, whose weights it gives).
            while (gelIsStandIn() && fits(gelUnitMicros_))
                timed(gelUnitMicros_, [&] { refineGel(in, work); });
            if (!gelIsStandIn() && !fine_.shadows) converged_ = true;  // E0 is the whole answer
            if (!gelIsStandIn() && fine_.shadows) {
                // 3. Full-resolution passes to classify penumbrae (shown once all are in), then
                // the classification, a unit of its own (it dilates and indexes the region).
                auto classifyReady = [&] {
                    return fine_.active() && fine_.shadows->passes() >= kClassifyPasses;
                };
                while (!classified_ && fits(classifyReady() ? classifyMicros_ : hardPassMicros_)) {
                    if (classifyReady()) {
                        timed(classifyMicros_, [&] { classify(in); });
                        converged_ = tiles_.empty();
                        continue;
                    }
                    // Passes differ in cost (their emitter points move the shadows): the
                    // estimate is the costliest of this set so far.
                    const bool firstOfSet = !fine_.active();
                    double micros = 0;
                    timed(micros, [&] {
                        addHardPasses(fine_, in, *in.occluders,
                                      fine_.active() ? fine_.shadows->passes() + 1 : 1, work);
                    });
                    hardPassMicros_ = firstOfSet ? micros : std::max(hardPassMicros_, micros);
                }
                // 4. Penumbra samples in small batches.
                while (classified_ && !converged_ && fits(batchMicros_))
                    timed(batchMicros_, [&] {
                        samplePenumbra(in, progressiveCap(in), int(kBatchSampleBudget), true, work);
                        converged_ = std::all_of(tiles_.begin(), tiles_.end(),
                                                 [](const PenumbraTile &t) { return t.converged; });
                    });
            }
        }
    }
    const UnshadowedImage &e0 = unshadowedFor(in, false);
    const double writeStart = now();
    write(in, e0, out, rowFloats);
    writeMicros_ = now() - writeStart;
    return report();
}

}  // namespace dlls
