// The preview level: the mean of kPreviewPasses hard-shadow passes over pixel area x emitter
// on the coarse grid, interpolated; sharp shadows are a smaller final instead (render_state.h:
// kSharpPenumbraPixels). The gel is filtered at full resolution (the draft's
// stand-in misses sharp gel detail by up to ~10/255 in lit regions).
#include "render/levels/quality_levels.h"

namespace dlls {

PassReport renderPreview(RenderState &s, const RenderInputs &in, float *out, int64_t rowFloats,
                         WorkCounters &work) {
    if (s.sharpShadows(in))
        return renderSampledEdges(s, in, Quality::Preview, kPreviewPasses, kSharpPreviewSamples,
                                  out, rowFloats, work);
    s.sync(in, work, in.oneShot ? RenderState::GelStart::None : RenderState::GelStart::Full);
    if (s.hasOccluders(in)) s.addCoarsePasses(in, kPreviewPasses, work);
    return s.writeLevel(in, Quality::Preview, out, rowFloats);
}

}  // namespace dlls
