// reference_level.h: the reference quality level, the per-pixel estimator of
// render/sampling/irradiance.h everywhere (the yardstick every faster level is measured against).
#pragma once

#include <cstdint>

#include "render/sampling/irradiance.h"
#include "render/state/render_state.h"

namespace dlls {

// Samples per pixel of a reference render: in.sampleCap, else the level's default (where an
// uncapped reference starts refining).
int referenceSamples(const RenderInputs &in);

// An uncapped reference refines each pixel until its estimated standard error is at most this
// fraction of its mean (or of 1 % of the light's centre irradiance, in the dark), or until
// kReferenceMaxSamples; it reports the largest error estimate and the most samples taken.
inline constexpr double kReferenceRelativeError = 0.003;
inline constexpr int kReferenceMaxSamples = 16384;
// The refinement an uncapped reference of `in` asks each pixel for.
IrradianceEstimator::Refinement referenceRefinement(const RenderInputs &in);

// E of in.window into out (rows rowFloats apart, 3 floats per pixel). Throws
// Error(Cancelled) when in.progress asks.
PassReport renderReference(const RenderInputs &in, float *out, int64_t rowFloats,
                           WorkCounters &work);

}  // namespace dlls
