#include "render/irradiance.h"

#include "core/parallel.h"

namespace dlls {

IrradianceEstimator::IrradianceEstimator(const Light &light, const Gel *gel,
                                         const OccluderSet *occluders, int samples, uint64_t seed)
    : light_(light),
      gel_(gel),
      occluders_(occluders && !occluders->empty() ? occluders : nullptr),
      samples_(std::max(1, samples)),
      seed_(seed),
      scale_(light.params.intensity * light.normalizationFactor) {}

bool IrradianceEstimator::sample(const PixelGrid &grid, const PixelSampler &sampler, int64_t i,
                                 int64_t j, int n, double receiverHeight, Rgb &fg,
                                 double &v) const {
    const std::array<double, 4> s = sampler.get(n);
    const Point2 q = grid.canvasFromPixel(double(i) + s[0], double(j) + s[1]);
    const Vector2 kappa =
        light_.hasBlur() ? light_.kappaFromDisk(concentricDisk(s[2], s[3])) : Vector2{0, 0};
    const Light::ReceiverForms at = light_.receiverFormsAt(q, receiverHeight, kappa);
    const Point2 u = at.gelCoord;
    if (!(u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1)) return false;  // beside the gel
    const Vector2 sigma = at.slope;
    const double weight = at.geometryRatio;
    v = occluders_ ? occluders_->transmittance(q, sigma, receiverHeight) : 1.0;
    if (gel_) {
        fg = gel_->sample(u);
        for (float &c : fg) c = float(c * weight);
    } else {
        fg = {float(weight), float(weight), float(weight)};
    }
    return true;
}

Rgb IrradianceEstimator::pixel(const PixelGrid &grid, int64_t i, int64_t j,
                               double receiverHeight) const {
    const PixelSampler sampler = samplerFor(i, j);
    double sum[3] = {0, 0, 0};
    Rgb fg;
    double v;
    for (int n = 0; n < samples_; ++n) {
        if (!sample(grid, sampler, i, j, n, receiverHeight, fg, v) || v == 0) continue;
        for (int c = 0; c < 3; ++c) sum[c] += double(fg[c]) * v;
    }
    const double k = scale_ / samples_;
    return {float(sum[0] * k), float(sum[1] * k), float(sum[2] * k)};
}

bool renderIrradiance(const IrradianceEstimator &estimator, const PixelGrid &grid, int x0, int y0,
                      int x1, int y1, float *out, int64_t rowFloats, int channels, int threads,
                      const std::function<bool(double)> &progress) {
    return parallelTiles(
        {x0, y0, x1, y1}, 32, threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *row = out + int64_t(j - y0) * rowFloats;
                for (int i = t.x0; i < t.x1; ++i) {
                    const Rgb e = estimator.pixel(grid, i, j);
                    float *px = row + int64_t(i - x0) * channels;
                    px[0] = e[0];
                    px[1] = e[1];
                    px[2] = e[2];
                    if (channels == 4) px[3] = 1;
                }
            }
        },
        progress);
}

}  // namespace dlls
