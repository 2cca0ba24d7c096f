// irradiance.h: the reference estimator of docs/design.md ("The maths"), in the stable slope form.
//
//   E(p) = I_c N mean over (pixel area x kernel) of [ f_t(u) V (cos(theta) / alpha_s)^4 ]
//
// Point emitters (no blur) use kappa = 0 exactly; elliptical emitters (distant or finite) are
// sampled by kappa uniform over the blur ellipse. Each output pixel is the average over its
// area (box filter). The estimate of a pixel depends only on its global coordinates, the
// seed and the sample count, never on tiling or threads.
#pragma once

#include <cstdint>
#include <functional>

#include "image/gel.h"
#include "light/light.h"
#include "render/base/sampler.h"
#include "scene/occluders.h"
#include "scene/relief.h"
#include "scene/scene.h"

namespace dlls {

// Consecutive samples of one pixel as columns: the arithmetic of all of them is one loop that
// vectorizes, then come the gel lookups and the segment tests.
struct SampleBatch {
    static constexpr int kSize = 16;
    int count = 0;
    bool onGel[kSize];   // false: the ray passes beside the gel (no light; fg and v unset)
    Rgb fg[kSize];       // gel transmission times G / G_c
    double v[3][kSize];  // visibility per channel (the three equal unless objects are tinted)
    // The rays.
    double qx[kSize], qy[kSize];  // canvas point
    double slopeX[kSize], slopeY[kSize];
    double gelU[kSize], gelV[kSize];
    double geometry[kSize];  // G / G_c
};

class IrradianceEstimator {
  public:
    // gel and occluders may be null (white gel; nothing raised).
    IrradianceEstimator(const Light &light, const Gel *gel, const OccluderSet *occluders,
                        int samples, uint64_t seed);

    // Irradiance of pixel (i, j) of `grid` for a receiver at height `receiverHeight`.
    Rgb pixel(const PixelGrid &grid, int64_t i, int64_t j, double receiverHeight = 0) const;
    // The same for a receiver on a profiled top: each sample at the relief's height over its
    // point, its geometry ratio times (n . omega) / omega_z for the relief's normal n there,
    // max(0, 1 - grad h . sigma) / sqrt(1 + |grad h|^2), and its ray starting on that surface
    // (self-shadowing).
    Rgb pixelOnRelief(const PixelGrid &grid, int64_t i, int64_t j, const Relief &relief) const;

    // The same, refined until the estimate's standard error is at most target.relative of the
    // pixel's mean (of its channels; below target.floor of the light's centre irradiance, of
    // that instead), or target.maxSamples. The error is estimated from the spread of the means
    // of successive batches of target.batch samples (at least four batches): each batch is a
    // stretch of the pixel's low-discrepancy sequence, so the batches are nearly independent
    // estimates and the estimate errs on the safe side.
    struct Refinement {
        double relative = 0.003, floor = 0.01;
        int batch = 64, maxSamples = 16384;
    };
    struct Refined {
        Rgb value;
        int samples = 0;
        double standardError = 0;  // irradiance units
    };
    Refined refinedPixel(const PixelGrid &grid, int64_t i, int64_t j,
                         const Refinement &target) const;

    // Samples n0 .. n0 + count - 1 (count <= SampleBatch::kSize) of pixel (i, j) for a
    // receiver at height receiverHeight: per sample, the gel transmission times the geometry
    // ratio in fg and the ray's visibility in each channel in v, unless the ray misses the gel. The
    // per-pixel sequence does not depend on how it is cut into batches.
    void samples(const PixelGrid &grid, const PixelSampler &sampler, int64_t i, int64_t j, int n0,
                 int count, double receiverHeight, SampleBatch &batch) const;
    // The same on a profiled top (pixelOnRelief).
    void samplesOnRelief(const PixelGrid &grid, const PixelSampler &sampler, int64_t i, int64_t j,
                         int n0, int count, const Relief &relief, SampleBatch &batch) const;
    PixelSampler samplerFor(int64_t i, int64_t j) const {
        return PixelSampler(i, j, seed_);  // 4-D even without blur: continuous as k -> 0
    }
    double scale() const { return scale_; }

  private:
    // I_c N times the mean of samples_ samples' sum.
    Rgb meanOf(const double sum[3]) const;
    // Adds samples [from, to) of pixel (i, j) into sum, in order.
    void addSamples(const PixelGrid &grid, const PixelSampler &sampler, int64_t i, int64_t j,
                    int from, int to, double receiverHeight, double sum[3]) const;
    const Light &light_;
    const Gel *gel_;
    const OccluderSet *occluders_;
    int samples_;
    uint64_t seed_;
    double scale_;  // I_c N
};

// Renders the window of `grid` into out (channels 3 or 4; alpha set to 1), row r of the window
// at out + r * rowFloats. With `refinement`, each pixel refines to its target (refinedPixel)
// and `samples` / `standardError` get the most any pixel took and the largest error estimate.
// Returns false when progress() asked to cancel.
struct RefinementReport {
    int samples = 0;
    double standardError = 0;
    uint64_t totalSamples = 0;
};
bool renderIrradiance(const IrradianceEstimator &estimator, const PixelGrid &grid, int x0, int y0,
                      int x1, int y1, float *out, int64_t rowFloats, int channels, int threads,
                      const std::function<bool(double)> &progress,
                      const IrradianceEstimator::Refinement *refinement = nullptr,
                      RefinementReport *report = nullptr);

}  // namespace dlls
