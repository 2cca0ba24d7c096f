// quality.h: the quality levels and their default sample counts per pixel.
//
// Every level uses the same estimator (render/irradiance.h); they differ in samples per pixel.
// An area emitter samples pixel area x blur ellipse jointly (4-D); a point emitter (no blur)
// needs samples only to average the pixel's area (anti-aliased gel and shadow edges).
#pragma once

namespace dlls {

enum class Quality { Draft = 0, Preview = 1, Final = 2, Reference = 3 };

inline int defaultSamples(Quality q, bool hasBlur) {
    static constexpr int blurred[4] = {4, 16, 64, 256};
    static constexpr int sharp[4] = {1, 4, 16, 64};
    const int i = static_cast<int>(q);
    return hasBlur ? blurred[i] : sharp[i];
}

}  // namespace dlls
