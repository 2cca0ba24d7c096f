#include "render/reference_level.h"

#include "core/error.h"
#include "render/irradiance.h"

namespace dlls {

int referenceSamples(const RenderInputs &in) {
    return in.sampleCap > 0 ? in.sampleCap : defaultSamples(Quality::Reference, in.light.hasBlur());
}

PassReport renderReference(const RenderInputs &in, float *out, int64_t rowFloats,
                           WorkCounters &work) {
    const int samples = referenceSamples(in);
    const IrradianceEstimator estimator(in.light, in.gel.get(), in.occluders.get(), samples,
                                        in.seed);
    const TileWindow &w = in.window;
    if (!renderIrradiance(estimator, in.grid, w.x0, w.y0, w.x1, w.y1, out, rowFloats, 3, in.threads,
                          in.progress))
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
    if (in.occluders && !in.occluders->empty())
        work.shadowRays += uint64_t(samples) * uint64_t(w.x1 - w.x0) * uint64_t(w.y1 - w.y0);
    PassReport report;
    report.pixelSamples = samples;
    report.converged = true;
    return report;
}

}  // namespace dlls
