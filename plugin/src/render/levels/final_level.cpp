// The final level: kClassifyPasses full-resolution passes (8 interior emitter points, 8 on its
// rim) classify pixels; where they disagree (penumbrae, edges; dilated) R = sum f G V / sum f G
// over per-pixel samples with exact segment tests, the reference estimator's own samples;
// elsewhere R is the unanimous passes' value.
#include "render/levels/quality_levels.h"

namespace dlls {

PassReport renderFinal(RenderState &s, const RenderInputs &in, float *out, int64_t rowFloats,
                       WorkCounters &work) {
    const int samples = levelSamples(Quality::Final, in.light.hasBlur(), in.sampleCap);
    return renderSampledEdges(s, in, Quality::Final, kClassifyPasses, samples, out, rowFloats,
                              work);
}

PassReport renderSampledEdges(RenderState &s, const RenderInputs &in, Quality level, int passes,
                              int samples, float *out, int64_t rowFloats, WorkCounters &work) {
    s.sync(in, work, in.oneShot ? RenderState::GelStart::None : RenderState::GelStart::Full);
    if (!s.hasOccluders(in)) return s.writeLevel(in, level, out, rowFloats);
    s.addFinePasses(in, passes, work);
    s.classify(in);
    if (!in.oneShot) {
        s.samplePenumbra(in, samples, 0, false, work);
        return s.writeLevel(in, level, out, rowFloats);
    }
    // A oneShot call keeps no E0: it writes E0 band by band first, samples with it (E0 weighs
    // the error estimate), then applies the ratio in place.
    s.writeUnshadowed(in, level, out, rowFloats, 0.5, 0.6);
    s.samplePenumbra(in, samples, 0, false, work, out, rowFloats, 0.6);
    return s.applyRatio(in, out, rowFloats);
}

}  // namespace dlls
