// render_state_internal.h: what the files of RenderState share (render_state.cpp: caches and
// levels; composition.cpp; progressive.cpp) and the parts it is made of (shadow_layer.cpp,
// penumbra_sampler.cpp). Not for other code.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>

#include "core/error.h"
#include "render/hard_shadows.h"
#include "render/render_state.h"

namespace dlls::render_state_detail {

inline constexpr int kTile = 32;  // adaptive-sampling tiles, on the global grid
inline constexpr int64_t kBatchSampleBudget = 1 << 15;  // penumbra samples per batch within a pass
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

// The steady clock in microseconds (progressive passes' budgets).
inline double steadyMicros() {
    return std::chrono::duration<double, std::micro>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Whether a tile estimates its error on reaching n samples (each doubling from 32 on).
inline bool estimatesAt(int n) {
    return n >= 32 && (n & (n - 1)) == 0;
}

inline int progressiveCap(const RenderInputs &in) {
    if (in.sampleCap > 0) return in.sampleCap;
    return in.light.hasBlur() ? 1024 : 256;
}

inline void countGelFiltering(const Light &light, WorkCounters &work) {
    ++work.gelFilterings;
    if (light.hasBlur()) ++work.blurFilterings;
}

// Counts the window's tiles inside and outside the footprint.
inline void countTiles(const TileWindow &window, const TileWindow &footprint, WorkCounters &work) {
    for (int y = window.y0; y < window.y1; y += kTile)
        for (int x = window.x0; x < window.x1; x += kTile) {
            const bool inside = x < footprint.x1 && x + kTile > footprint.x0 && y < footprint.y1 &&
                                y + kTile > footprint.y0 && !emptyWindow(footprint);
            ++(inside ? work.tilesShaded : work.tilesSkipped);
        }
}

inline void checkpoint(const RenderInputs &in, double fraction) {
    if (in.progress && in.progress(fraction))
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
}

// Maps a stage's progress into [lo, hi] of the call's.
inline std::function<bool(double)> stage(const RenderInputs &in, double lo, double hi) {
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
inline constexpr int kMaxClassifyRadius = 64;

// The classification's dilation radius, or kSampleEverywhere.
inline constexpr int kSampleEverywhere = -1;
inline int classifyRadius(const Light &light, const OccluderSet &occluders, double scale,
                          int passes) {
    const double w = HardShadows::penumbraWidthPixels(light, occluders, scale);
    const double radius = 1 + std::ceil(w / std::max(1, passes));
    return radius <= kMaxClassifyRadius ? int(radius) : kSampleEverywhere;
}

}  // namespace dlls::render_state_detail
