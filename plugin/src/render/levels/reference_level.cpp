#include "render/levels/reference_level.h"

#include <algorithm>

#include "core/error.h"
#include "render/sampling/irradiance.h"

namespace dlls {

int referenceSamples(const RenderInputs &in) {
    return levelSamples(Quality::Reference, in.light.hasBlur(), in.sampleCap);
}

IrradianceEstimator::Refinement referenceRefinement(const RenderInputs &in) {
    IrradianceEstimator::Refinement target;
    target.relative = kReferenceRelativeError;
    target.batch = std::max(16, referenceSamples(in) / 4);  // four batches: the default count
    target.maxSamples = kReferenceMaxSamples;
    return target;
}

PassReport renderReference(const RenderInputs &in, float *out, int64_t rowFloats,
                           WorkCounters &work) {
    const int samples = referenceSamples(in);
    const IrradianceEstimator estimator(in.light, in.gel.get(), in.occluders.get(), samples,
                                        in.seed);
    const TileWindow &w = in.window;
    PassReport report;
    report.converged = true;
    if (in.sampleCap > 0) {  // the samples asked for, every pixel
        if (!renderIrradiance(estimator, in.grid, w.x0, w.y0, w.x1, w.y1, out, rowFloats, 3,
                              in.threads, in.progress))
            throw Error(ErrorCode::Cancelled, "the render was cancelled");
        if (in.occluders && !in.occluders->empty())
            work.shadowRays += uint64_t(samples) * uint64_t(w.x1 - w.x0) * uint64_t(w.y1 - w.y0);
        report.pixelSamples = samples;
        return report;
    }
    // By default each pixel refines until its standard error is within kReferenceRelativeError
    // of its mean (render/sampling/irradiance.h), starting from the level's default samples.
    const IrradianceEstimator::Refinement target = referenceRefinement(in);
    RefinementReport refined;
    if (!renderIrradiance(estimator, in.grid, w.x0, w.y0, w.x1, w.y1, out, rowFloats, 3, in.threads,
                          in.progress, &target, &refined))
        throw Error(ErrorCode::Cancelled, "the render was cancelled");
    if (in.occluders && !in.occluders->empty()) work.shadowRays += refined.totalSamples;
    report.pixelSamples = refined.samples;
    report.estimatedError = refined.standardError;
    return report;
}

}  // namespace dlls
