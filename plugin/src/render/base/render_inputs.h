// render_inputs.h: what every part of a light's render reads (the objects, the light and gel,
// the view, threads and seed, the sample cap and pass budget, progress) and what a render
// reports; the global tile grid; progress in stages.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "core/error.h"
#include "core/pixel_grid.h"
#include "image/gel.h"
#include "light/light.h"
#include "scene/occluders.h"

namespace dlls {

struct RenderInputs {
    std::shared_ptr<const OccluderSet> occluders;  // null or empty: nothing raised
    // The same objects with masks at kCoarseFactor times coarser resolution (draft, preview);
    // null: use `occluders`.
    std::shared_ptr<const OccluderSet> coarseOccluders;
    // When `occluders` is tinted: its objects transmitting each channel alone
    // (OccluderSet::forChannel), fine and coarse. The hard-shadow passes run once per channel
    // on these; the per-pixel samples trace each ray once for the three
    // (render/sampling/irradiance.h).
    std::array<std::shared_ptr<const OccluderSet>, 3> channelOccluders, channelCoarseOccluders;
    Light light;
    std::shared_ptr<const Gel> gel;  // null: white
    PixelGrid grid;
    TileWindow window;
    int threads = 1;
    uint64_t seed = 0;
    int sampleCap = 0;  // penumbra samples per pixel (0: the level's default)
    // Wall-time target of one progressive pass, writing included (each pass does at least
    // one unit of work, so a tiny budget means one unit per pass).
    int passBudgetMicros = 30000;
    // Microseconds on a monotonic clock, what the budget is measured with; null: the steady
    // clock. (Tests inject one, so how units group into passes is tested without timing.)
    std::function<double()> clock;
    // [optional] fraction done; returns true to cancel (RenderState then throws Cancelled).
    std::function<bool(double)> progress;
    // A stateless call that keeps nothing: draft and preview then filter the gel and compose E0
    // a band of rows at a time into the output (the same values, without the full-window gel
    // planes: 36 bytes per pixel with blur).
    bool oneShot = false;
};

struct PassReport {
    int pass = 0;  // passes since the state last reset
    int hardPasses = 0;
    int penumbraSamples = 0;  // most samples any penumbra pixel has
    uint64_t penumbraPixels = 0;
    double estimatedError = 0;  // largest per-tile RMS error estimate, irradiance units
    bool converged = false;
    int pixelSamples = 0;  // reference: samples per pixel (every pixel)
};

// Tiles of 32 x 32 pixels on the global grid (so what is decided per tile does not depend on
// where a window was cut): the counted tiles, the passes' shadow tiles, the penumbra tiles.
inline constexpr int kTile = 32;

// Throws Error(Cancelled) when in.progress asks, at `fraction` of the call.
inline void checkpoint(const RenderInputs &in, double fraction) {
    if (in.progress && in.progress(fraction))
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
}

// Maps a stage's progress into [lo, hi] of the call's.
inline std::function<bool(double)> stage(const RenderInputs &in, double lo, double hi) {
    if (!in.progress) return nullptr;
    return [&in, lo, hi](double f) { return in.progress(lo + (hi - lo) * f); };
}

}  // namespace dlls
