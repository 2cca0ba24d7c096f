// ratio_writer.h: the shadow ratio a light's state holds, written over E0 row by row: the
// classified full-resolution passes with their penumbra samples (the sampled ratio with the
// passes as a prior fading out by 2K samples), or the coarse passes interpolated bilinearly,
// or none (E0 alone). plan() once per write; writeRows() for every band of rows.
#pragma once

#include <cstdint>
#include <vector>

#include "render/base/render_inputs.h"
#include "render/sampling/penumbra_sampler.h"
#include "render/shadows/shadow_layer.h"
#include "render/unshadowed/coarse_taps.h"
#include "render/unshadowed/unshadowed_image.h"

namespace dlls {

class RatioWriter {
  public:
    // What shows: the classified layer with its sampler, or the coarse layer, or (both null)
    // none. fp: the light's footprint. (The buffers keep their capacity from the last write: a
    // drag's frames reuse them.)
    void plan(const ShadowLayer *fine, const PenumbraSampler *penumbra, const ShadowLayer *coarse,
              const TileWindow &fp);
    // Rows [y0, y1) of the window: E0 (over fp, zero beside it) times the ratio. e0 null: the
    // rows already hold E0 (a oneShot final), only the ratio is applied.
    void writeRows(const RenderInputs &in, const UnshadowedImage *e0, const TileWindow &fp, int y0,
                   int y1, float *out, int64_t rowFloats) const;

  private:
    const HardShadows *fine_ = nullptr, *coarse_ = nullptr;
    const ShadowLayer *fineLayer_ = nullptr, *coarseLayer_ = nullptr;
    const PenumbraSampler *penumbra_ = nullptr;
    int planes_ = 1;                 // coarseRows_' channels: 1, or 3 (tinted)
    TileWindow cv_{0, 0, 0, 0};      // the padded coarse window coarseRows_ holds
    std::vector<float> coarseRows_;  // plane by plane
    // The output columns [ci0_, ci1_) the coarse cells' taps cover, the window's width cw_.
    int cw_ = 0, ci0_ = 0, ci1_ = 0;
    CoarseTaps taps_;
    std::vector<uint8_t> rowLit_;  // per coarse row: lit throughout
};

}  // namespace dlls
