// The draft level: one hard-shadow pass (pixel centre, emitter centre) on a grid kCoarseFactor
// times coarser, interpolated; the gel may be its coarser stand-in.
#include "render/levels/quality_levels.h"

namespace dlls {

PassReport renderDraft(RenderState &s, const RenderInputs &in, float *out, int64_t rowFloats,
                       WorkCounters &work) {
    s.sync(in, work, in.oneShot ? RenderState::GelStart::None : RenderState::GelStart::Preview);
    if (s.hasOccluders(in)) s.addCoarsePasses(in, 1, work);
    return s.writeLevel(in, Quality::Draft, out, rowFloats);
}

}  // namespace dlls
