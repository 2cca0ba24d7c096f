// quality.h: the quality levels and their default per-pixel sample counts.
//
// Draft and preview take no per-pixel samples (render/state/render_state.h); final takes these per
// penumbra pixel, reference per pixel everywhere (render/sampling/irradiance.h). Without blur the
// samples only average the pixel's area (anti-aliased gel and shadow edges), so fewer do; final
// takes twice the 16 classification passes there, so that its ratio is the samples' alone (the
// passes' prior would carry the sweeps' cell-level edge bias: 0.05 px on a circle).
#pragma once

namespace dlls {

enum class Quality { Draft = 0, Preview = 1, Final = 2, Reference = 3 };

inline int defaultSamples(Quality q, bool hasBlur) {
    static constexpr int blurred[4] = {0, 0, 64, 256};
    static constexpr int sharp[4] = {0, 0, 32, 64};
    const int i = static_cast<int>(q);
    return hasBlur ? blurred[i] : sharp[i];
}

// The per-pixel samples a level takes: the request's count (sampleCap > 0), else the level's
// default for a light with or without blur. (The rule every level and the accumulator use.)
inline int levelSamples(Quality q, bool hasBlur, int sampleCap) {
    return sampleCap > 0 ? sampleCap : defaultSamples(q, hasBlur);
}

}  // namespace dlls
