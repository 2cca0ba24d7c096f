#include "render/sampling/irradiance.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <type_traits>

#include "core/parallel.h"
#include "core/vector_clones.h"

namespace dlls {

IrradianceEstimator::IrradianceEstimator(const Light &light, const Gel *gel,
                                         const OccluderSet *occluders, int samples, uint64_t seed)
    : light_(light),
      gel_(gel),
      occluders_(occluders && !occluders->empty() ? occluders : nullptr),
      samples_(std::max(1, samples)),
      seed_(seed),
      scale_(light.params.intensity * light.normalizationFactor) {}

namespace {

static_assert(SampleBatch::kSize <= Gel::kColumns);

// The rays of a batch: pixel-area point, emitter point, slope, gel coordinate, geometry ratio.
// Compiled twice, for AVX2 and the baseline, chosen at load time (the arithmetic is the same
// IEEE operations in both: no FMA, so the results agree bit for bit).
DLLS_VECTOR_CLONES void prepareRays(const Light &light, const PixelGrid &grid,
                                    const PixelSampler &sampler, int64_t i, int64_t j, int n0,
                                    double receiverHeight, SampleBatch &batch) {
    double u[4][SampleBatch::kSize];
    sampler.get(n0, batch.count, u);
    // One loop per case, without branches inside, so that it vectorizes.
    auto rays = [&](auto blur) {
        for (int k = 0; k < batch.count; ++k) {
            const Point2 q = grid.canvasFromPixel(double(i) + u[0][k], double(j) + u[1][k]);
            const Vector2 kappa =
                blur ? light.kappaFromDisk(concentricDisk(u[2][k], u[3][k])) : Vector2{0, 0};
            const Light::ReceiverForms at = light.receiverFormsAt(q, receiverHeight, kappa);
            batch.qx[k] = q.x;
            batch.qy[k] = q.y;
            batch.slopeX[k] = at.slope.x;
            batch.slopeY[k] = at.slope.y;
            batch.gelU[k] = at.gelCoord.x;
            batch.gelV[k] = at.gelCoord.y;
            batch.geometry[k] = at.geometryRatio;
        }
    };
    if (light.hasBlur())
        rays(std::true_type{});
    else
        rays(std::false_type{});
}

}  // namespace

namespace {

// fg: the gel's transmission (white without a gel) times the geometry ratio, for the rays on it.
void weighByGel(const Gel *gel, SampleBatch &batch) {
    if (gel) gel->sample(batch.count, batch.gelU, batch.gelV, batch.onGel, batch.fg);
    for (int k = 0; k < batch.count; ++k) {
        if (!batch.onGel[k]) continue;
        const double weight = batch.geometry[k];
        Rgb &fg = batch.fg[k];
        if (gel)
            for (float &c : fg) c = float(c * weight);
        else
            fg = {float(weight), float(weight), float(weight)};
    }
}

// Adds samples [from, to) of a pixel into sum, in order, each batch filled by
// fill(n0, count, batch).
template <class Fill>
void sumBatches(int from, int to, Fill &&fill, double sum[3]) {
    SampleBatch batch;
    for (int n0 = from; n0 < to; n0 += SampleBatch::kSize) {
        fill(n0, to - n0, batch);
        for (int k = 0; k < batch.count; ++k) {
            if (!batch.onGel[k]) continue;
            for (int c = 0; c < 3; ++c) sum[c] += double(batch.fg[k][c]) * batch.v[c][k];
        }
    }
}

// (n . omega) / omega_z for the surface normal n = normalize(-g, 1) and the direction
// omega ~ (sigma, 1) toward the light: finite for any gradient, zero where the light grazes
// or lies behind the surface.
double surfaceCosineRatio(Vector2 g, Vector2 sigma) {
    const double facing = 1 - (g.x * sigma.x + g.y * sigma.y);
    return facing > 0 ? facing / std::sqrt(1 + g.x * g.x + g.y * g.y) : 0.0;
}

}  // namespace

void IrradianceEstimator::samples(const PixelGrid &grid, const PixelSampler &sampler, int64_t i,
                                  int64_t j, int n0, int count, double receiverHeight,
                                  SampleBatch &batch) const {
    batch.count = std::clamp(count, 0, SampleBatch::kSize);
    if (batch.count == 0) return;
    prepareRays(light_, grid, sampler, i, j, n0, receiverHeight, batch);
    for (int k = 0; k < batch.count; ++k) {
        const double u = batch.gelU[k], v = batch.gelV[k];
        batch.onGel[k] = u >= 0 && u <= 1 && v >= 0 && v <= 1;  // else beside the gel
        batch.v[0][k] = batch.v[1][k] = batch.v[2][k] = 1;
    }
    if (occluders_) {
        // The objects any of these rays can reach, then the rays against those.
        Point2 pMin{batch.qx[0], batch.qy[0]}, pMax = pMin;
        Vector2 sMin{batch.slopeX[0], batch.slopeY[0]}, sMax = sMin;
        for (int k = 1; k < batch.count; ++k) {
            pMin = {std::min(pMin.x, batch.qx[k]), std::min(pMin.y, batch.qy[k])};
            pMax = {std::max(pMax.x, batch.qx[k]), std::max(pMax.y, batch.qy[k])};
            sMin = {std::min(sMin.x, batch.slopeX[k]), std::min(sMin.y, batch.slopeY[k])};
            sMax = {std::max(sMax.x, batch.slopeX[k]), std::max(sMax.y, batch.slopeY[k])};
        }
        // (Per thread: its storage is reused batch after batch.)
        thread_local OccluderCandidates reach;
        double *const visibility[3] = {batch.v[0], batch.v[1], batch.v[2]};
        occluders_->candidates(pMin, pMax, sMin, sMax, receiverHeight, reach);
        occluders_->transmittance(batch.count,
                                  {batch.qx, batch.qy, batch.slopeX, batch.slopeY, batch.onGel},
                                  receiverHeight, reach, visibility);
    }
    weighByGel(gel_, batch);
}

void IrradianceEstimator::samplesOnRelief(const PixelGrid &grid, const PixelSampler &sampler,
                                          int64_t i, int64_t j, int n0, int count,
                                          const Relief &relief, SampleBatch &batch) const {
    batch.count = std::clamp(count, 0, SampleBatch::kSize);
    if (batch.count == 0) return;
    double u[4][SampleBatch::kSize];
    sampler.get(n0, batch.count, u);
    double height[SampleBatch::kSize];
    const bool blur = light_.hasBlur();
    for (int k = 0; k < batch.count; ++k) {
        const Point2 q = grid.canvasFromPixel(double(i) + u[0][k], double(j) + u[1][k]);
        const Vector2 kappa =
            blur ? light_.kappaFromDisk(concentricDisk(u[2][k], u[3][k])) : Vector2{0, 0};
        height[k] = relief.heightAt(q);
        const Light::ReceiverForms at = light_.receiverFormsAt(q, height[k], kappa);
        batch.qx[k] = q.x;
        batch.qy[k] = q.y;
        batch.slopeX[k] = at.slope.x;
        batch.slopeY[k] = at.slope.y;
        batch.gelU[k] = at.gelCoord.x;
        batch.gelV[k] = at.gelCoord.y;
        batch.geometry[k] = at.geometryRatio * surfaceCosineRatio(relief.gradientAt(q), at.slope);
        batch.onGel[k] = at.gelCoord.x >= 0 && at.gelCoord.x <= 1 && at.gelCoord.y >= 0 &&
                         at.gelCoord.y <= 1 && batch.geometry[k] > 0;
        batch.v[0][k] = batch.v[1][k] = batch.v[2][k] = 1;
    }
    if (occluders_ && batch.count > 0) {
        // Each ray from its own height: the objects any of them can reach from the lowest to
        // the highest, then every ray against those from its own.
        Point2 pMin{batch.qx[0], batch.qy[0]}, pMax = pMin;
        Vector2 sMin{batch.slopeX[0], batch.slopeY[0]}, sMax = sMin;
        double lowest = height[0], highest = height[0];
        for (int k = 1; k < batch.count; ++k) {
            pMin = {std::min(pMin.x, batch.qx[k]), std::min(pMin.y, batch.qy[k])};
            pMax = {std::max(pMax.x, batch.qx[k]), std::max(pMax.y, batch.qy[k])};
            sMin = {std::min(sMin.x, batch.slopeX[k]), std::min(sMin.y, batch.slopeY[k])};
            sMax = {std::max(sMax.x, batch.slopeX[k]), std::max(sMax.y, batch.slopeY[k])};
            lowest = std::min(lowest, height[k]);
            highest = std::max(highest, height[k]);
        }
        thread_local OccluderCandidates reach;
        double *const visibility[3] = {batch.v[0], batch.v[1], batch.v[2]};
        occluders_->candidates(pMin, pMax, sMin, sMax, lowest, highest, reach);
        occluders_->transmittanceFrom(batch.count,
                                      {batch.qx, batch.qy, batch.slopeX, batch.slopeY, batch.onGel},
                                      height, reach, visibility);
    }
    weighByGel(gel_, batch);
}

Rgb IrradianceEstimator::pixelOnRelief(const PixelGrid &grid, int64_t i, int64_t j,
                                       const Relief &relief) const {
    const PixelSampler sampler = samplerFor(i, j);
    double sum[3] = {0, 0, 0};
    sumBatches(
        0, samples_,
        [&](int n0, int count, SampleBatch &batch) {
            samplesOnRelief(grid, sampler, i, j, n0, count, relief, batch);
        },
        sum);
    return meanOf(sum);
}

Rgb IrradianceEstimator::meanOf(const double sum[3]) const {
    const double k = scale_ / samples_;
    return {float(sum[0] * k), float(sum[1] * k), float(sum[2] * k)};
}

void IrradianceEstimator::addSamples(const PixelGrid &grid, const PixelSampler &sampler, int64_t i,
                                     int64_t j, int from, int to, double receiverHeight,
                                     double sum[3]) const {
    sumBatches(
        from, to,
        [&](int n0, int count, SampleBatch &batch) {
            samples(grid, sampler, i, j, n0, count, receiverHeight, batch);
        },
        sum);
}

Rgb IrradianceEstimator::pixel(const PixelGrid &grid, int64_t i, int64_t j,
                               double receiverHeight) const {
    double sum[3] = {0, 0, 0};
    addSamples(grid, samplerFor(i, j), i, j, 0, samples_, receiverHeight, sum);
    return meanOf(sum);
}

IrradianceEstimator::Refined IrradianceEstimator::refinedPixel(const PixelGrid &grid, int64_t i,
                                                               int64_t j,
                                                               const Refinement &target) const {
    const PixelSampler sampler = samplerFor(i, j);
    double sum[3] = {0, 0, 0};
    double batchSum = 0, batchSquares = 0;  // of the batches' means (mean of the channels)
    int batches = 0, n = 0;
    const int batch =
        std::max(SampleBatch::kSize, target.batch / SampleBatch::kSize * SampleBatch::kSize);
    const double floor = target.floor * scale_;
    Refined r;
    while (n < target.maxSamples) {
        // (Summed sample by sample into one total, as pixel() does: the same bits at the same
        // count; the batch's own sum, for the error estimate only, is the total's growth.)
        const double before = sum[0] + sum[1] + sum[2];
        addSamples(grid, sampler, i, j, n, n + batch, 0, sum);
        n += batch;
        const double mean = scale_ * (sum[0] + sum[1] + sum[2] - before) / (3.0 * batch);
        batchSum += mean;
        batchSquares += mean * mean;
        ++batches;
        if (batches < 4) continue;
        const double average = batchSum / batches;
        const double variance =
            std::max(0.0, (batchSquares - batches * average * average) / (batches - 1));
        r.standardError = std::sqrt(variance / batches);
        if (r.standardError <= target.relative * std::max(std::abs(average), floor)) break;
    }
    const double k = scale_ / n;
    r.value = {float(sum[0] * k), float(sum[1] * k), float(sum[2] * k)};
    r.samples = n;
    return r;
}

bool renderIrradiance(const IrradianceEstimator &estimator, const PixelGrid &grid, int x0, int y0,
                      int x1, int y1, float *out, int64_t rowFloats, int channels, int threads,
                      const std::function<bool(double)> &progress,
                      const IrradianceEstimator::Refinement *refinement, RefinementReport *report) {
    std::mutex mutex;
    return parallelTiles(
        {x0, y0, x1, y1}, 32, threads,
        [&](const TileWindow &t) {
            RefinementReport tile;
            for (int j = t.y0; j < t.y1; ++j) {
                float *row = out + int64_t(j - y0) * rowFloats;
                for (int i = t.x0; i < t.x1; ++i) {
                    Rgb e;
                    if (refinement) {
                        const IrradianceEstimator::Refined r =
                            estimator.refinedPixel(grid, i, j, *refinement);
                        e = r.value;
                        tile.samples = std::max(tile.samples, r.samples);
                        tile.totalSamples += uint64_t(r.samples);
                        tile.standardError = std::max(tile.standardError, r.standardError);
                    } else {
                        e = estimator.pixel(grid, i, j);
                    }
                    float *px = row + int64_t(i - x0) * channels;
                    px[0] = e[0];
                    px[1] = e[1];
                    px[2] = e[2];
                    if (channels == 4) px[3] = 1;
                }
            }
            if (report) {
                std::lock_guard lock(mutex);
                report->samples = std::max(report->samples, tile.samples);
                report->standardError = std::max(report->standardError, tile.standardError);
                report->totalSamples += tile.totalSamples;
            }
        },
        progress);
}

}  // namespace dlls
