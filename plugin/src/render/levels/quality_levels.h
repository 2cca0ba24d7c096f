// quality_levels.h: the quality levels side by side, behind one signature: what one call at
// that level does, reading top to bottom, from RenderState's public steps; renderLevel picks
// one by Quality.
//
//   draft_level.cpp      one hard-shadow pass on the coarse grid, interpolated
//   preview_level.cpp    8 hard-shadow passes on the coarse grid, interpolated (sharp
//                        shadows: a final of 8 passes and 16 samples)
//   final_level.cpp      16 full-resolution passes classify; penumbra samples where they
//                        disagree
//   reference_level.cpp  the per-pixel estimator everywhere (the yardstick; keeps nothing)
//
// A state that already holds more for this light (a classified full-resolution layer from an
// earlier final pass, say) writes the best ratio it holds (RenderState::heldRatio).
#pragma once

#include <cstdint>

#include "render/base/quality.h"
#include "render/base/work_counters.h"
#include "render/state/render_state.h"

namespace dlls {

// E of in.window into out (rows rowFloats apart, 3 floats per pixel); `state` keeps what a
// later call can reuse. Throws Error(Cancelled) when in.progress asks.
using LevelRender = PassReport (*)(RenderState &state, const RenderInputs &in, float *out,
                                   int64_t rowFloats, WorkCounters &work);

PassReport renderDraft(RenderState &state, const RenderInputs &in, float *out, int64_t rowFloats,
                       WorkCounters &work);
PassReport renderPreview(RenderState &state, const RenderInputs &in, float *out, int64_t rowFloats,
                         WorkCounters &work);
PassReport renderFinal(RenderState &state, const RenderInputs &in, float *out, int64_t rowFloats,
                       WorkCounters &work);
PassReport renderReferenceLevel(RenderState &state, const RenderInputs &in, float *out,
                                int64_t rowFloats, WorkCounters &work);

LevelRender levelRender(Quality level);
// The level's function, called.
inline PassReport renderLevel(RenderState &state, const RenderInputs &in, Quality level, float *out,
                              int64_t rowFloats, WorkCounters &work) {
    return levelRender(level)(state, in, out, rowFloats, work);
}

// Final's procedure with `passes` full-resolution passes and up to `samples` exact samples per
// pixel where they disagree, written as `level` (final, and a preview of sharp shadows).
PassReport renderSampledEdges(RenderState &state, const RenderInputs &in, Quality level, int passes,
                              int samples, float *out, int64_t rowFloats, WorkCounters &work);

}  // namespace dlls
