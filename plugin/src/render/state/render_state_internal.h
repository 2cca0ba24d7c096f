// render_state_internal.h: what RenderState's files share (render_state.cpp, composition.cpp)
// with its scheduler (progressive_scheduler.cpp). Not for other code.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>

#include "core/error.h"
#include "render/shadows/hard_shadows.h"
#include "render/state/render_state.h"

namespace dlls::render_state_detail {

inline constexpr int64_t kBatchSampleBudget = 1 << 15;  // penumbra samples per batch within a pass

// The steady clock in microseconds (progressive passes' budgets).
inline double steadyMicros() {
    return std::chrono::duration<double, std::micro>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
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

}  // namespace dlls::render_state_detail
