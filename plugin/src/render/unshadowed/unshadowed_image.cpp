#include "render/unshadowed/unshadowed_image.h"

#include <algorithm>
#include <cmath>

namespace dlls {

void UnshadowedImage::prepare(const FilteredGel &gel, const GeometryField &geometry, float scale,
                              int threads) {
    gel_ = &gel;
    geometry_ = &geometry;
    scale_ = scale;
    window_ = gel.window();
    stored_ = false;
    cells_.clear();
    if (!gel.coarse() || emptyWindow(window_)) return;
    // E0 at the plane cells' centres (pixel-index coordinates (a + 1/2) f - 1/2); rows then
    // interpolate it exactly as FilteredGel::sample places the cells.
    const TileWindow &pw = gel.planeWindow();
    const int f = gel.factor(), cw = pw.x1 - pw.x0, ch = pw.y1 - pw.y0;
    cells_.resize(size_t(cw) * ch * 3);
    parallelTiles(
        {0, pw.y0, 1, pw.y1}, 4, threads,
        [&](const TileWindow &t) {
            for (int b = t.y0; b < t.y1; ++b) {
                const float *p[9];
                for (int c = 0; c < (gel.hasMoments() ? 9 : 3); ++c) p[c] = gel.planeRow(c, b);
                float *out = &cells_[size_t(b - pw.y0) * cw * 3];
                const double py = (b + 0.5) * f - 0.5;
                for (int a = 0; a < cw; ++a) {
                    const double px = (pw.x0 + a + 0.5) * f - 0.5;
                    const GeometryTerms g = f <= GeometryField::kLatticeMarginFactor
                                                ? geometry.at(px, py)
                                                : geometry.exactAt(px, py);
                    for (int c = 0; c < 3; ++c) {
                        float v = g.mean * p[c][a];
                        // Moments are in plane cells of offset; g is per output pixel.
                        if (gel.hasMoments())
                            v += float(f) * (g.gx * p[3 + c][a] + g.gy * p[6 + c][a]);
                        out[a * 3 + c] = scale * std::max(0.0f, v);
                    }
                }
            }
        },
        nullptr);
    taps_ = coarseTaps(window_.x0, window_.x1, f, pw.x0, pw.x1);
}

void UnshadowedImage::materialise(int threads) {
    if (stored_ || !gel_) return;
    const size_t w = size_t(std::max(0, window_.x1 - window_.x0));
    rgb_.resize(w * std::max(0, window_.y1 - window_.y0) * 3);
    parallelTiles(
        {0, window_.y0, 1, window_.y1}, 8, threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) composeRow(j, &rgb_[size_t(j - window_.y0) * w * 3]);
        },
        nullptr);
    stored_ = true;
}

void UnshadowedImage::row(int j, float *out) const {
    const size_t w = size_t(window_.x1 - window_.x0);
    if (stored_)
        std::copy_n(&rgb_[size_t(j - window_.y0) * w * 3], w * 3, out);
    else
        composeRow(j, out);
}

void UnshadowedImage::composeRow(int j, float *px) const {
    const FilteredGel &gel = *gel_;
    const GeometryField &geometry = *geometry_;
    const int x0 = window_.x0, w = window_.x1 - window_.x0;
    const float scale = scale_;
    if (gel.coarse()) {
        const TileWindow &pw = gel.planeWindow();
        const int f = gel.factor(), cw = pw.x1 - pw.x0;
        const double y = (j + 0.5) / f - 0.5;
        const int b = std::clamp(int(std::floor(y)), pw.y0, pw.y1 - 2);
        const float fy = float(std::clamp(y - b, 0.0, 1.0));
        const float *r0 = &cells_[size_t(b - pw.y0) * cw * 3], *r1 = r0 + size_t(cw) * 3;
        // The two cell rows blended once, then interpolated along the row.
        thread_local std::vector<float> blend;
        blend.resize(size_t(cw) * 3);
        for (size_t k = 0; k < blend.size(); ++k) blend[k] = r0[k] + (r1[k] - r0[k]) * fy;
        for (int q = 0; q < w; ++q) {
            const float *c0 = &blend[size_t(taps_.cell[size_t(q)]) * 3];
            const float fx = taps_.weight[size_t(q)];
            for (int c = 0; c < 3; ++c) px[q * 3 + c] = c0[c] + (c0[3 + c] - c0[c]) * fx;
        }
        return;
    }
    if (gel.hasMoments() && geometry.constant()) {
        // (A distant emitter: the terms are the same at every pixel, and the loop vectorizes.)
        const float *f[9];
        for (int c = 0; c < 9; ++c) f[c] = &gel.value(c, x0, j);
        const GeometryTerms g = geometry.value(x0, j);
        for (int q = 0; q < w; ++q)
            for (int c = 0; c < 3; ++c)
                px[q * 3 + c] = scale * std::max(0.0f, g.mean * f[c][q] + g.gx * f[3 + c][q] +
                                                           g.gy * f[6 + c][q]);
        return;
    }
    if (gel.hasMoments()) {
        const float *f[9];
        for (int c = 0; c < 9; ++c) f[c] = &gel.value(c, x0, j);
        for (int q = 0; q < w; ++q) {
            const GeometryTerms g = geometry.value(x0 + q, j);
            for (int c = 0; c < 3; ++c)
                px[q * 3 + c] = scale * std::max(0.0f, g.mean * f[c][q] + g.gx * f[3 + c][q] +
                                                           g.gy * f[6 + c][q]);
        }
        return;
    }
    const float *f[3] = {&gel.value(0, x0, j), &gel.value(1, x0, j), &gel.value(2, x0, j)};
    if (geometry.constant()) {
        const float e0 = scale * geometry.value(x0, j).mean;
        for (int q = 0; q < w; ++q)
            for (int c = 0; c < 3; ++c) px[q * 3 + c] = e0 * f[c][q];
        return;
    }
    for (int q = 0; q < w; ++q) {
        const float e0 = scale * geometry.value(x0 + q, j).mean;
        for (int c = 0; c < 3; ++c) px[q * 3 + c] = e0 * f[c][q];
    }
}

}  // namespace dlls
