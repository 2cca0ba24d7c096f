#include "render/levels/quality_levels.h"

#include "render/levels/reference_level.h"

namespace dlls {

PassReport renderReferenceLevel(RenderState &, const RenderInputs &in, float *out,
                                int64_t rowFloats, WorkCounters &work) {
    return renderReference(in, out, rowFloats, work);
}

LevelRender levelRender(Quality level) {
    switch (level) {
        case Quality::Draft:
            return renderDraft;
        case Quality::Preview:
            return renderPreview;
        case Quality::Final:
            return renderFinal;
        case Quality::Reference:
            return renderReferenceLevel;
    }
    return renderFinal;
}

}  // namespace dlls
