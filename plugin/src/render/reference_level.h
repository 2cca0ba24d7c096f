// reference_level.h: the reference quality level, the per-pixel estimator of
// render/irradiance.h everywhere (the yardstick every faster level is measured against).
#pragma once

#include <cstdint>

#include "render/render_state.h"

namespace dlls {

// Samples per pixel of a reference render: in.sampleCap, else the level's default.
int referenceSamples(const RenderInputs &in);

// E of in.window into out (rows rowFloats apart, 3 floats per pixel). Throws
// Error(Cancelled) when in.progress asks.
PassReport renderReference(const RenderInputs &in, float *out, int64_t rowFloats,
                           WorkCounters &work);

}  // namespace dlls
