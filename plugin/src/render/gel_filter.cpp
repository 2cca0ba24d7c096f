#include "render/gel_filter.h"

#include <algorithm>
#include <cmath>

namespace dlls {

EllipseKernel EllipseKernel::build(double a, double b, double degrees) {
    a = std::max(a, kMinAxis);
    b = std::max(b, kMinAxis);
    const Vector2 u = unitFromDegrees(degrees), v{-u.y, u.x};
    auto inside = [&](double x, double y) {
        const double p = (x * u.x + y * u.y) / a, q = (x * v.x + y * v.y) / b;
        return p * p + q * q <= 1;
    };
    EllipseKernel k;
    const double ex = std::hypot(a * u.x, b * v.x), ey = std::hypot(a * u.y, b * v.y);
    k.radiusX = int(std::ceil(ex + 0.5));
    k.radiusY = int(std::ceil(ey + 0.5));
    constexpr int kSub = 8;  // coverage of a boundary cell from 8 x 8 sub-points
    double total = 0;
    for (int dy = -k.radiusY; dy <= k.radiusY; ++dy) {
        Row row;
        row.dy = dy;
        for (int dx = -k.radiusX; dx <= k.radiusX; ++dx) {
            const double x0 = dx - 0.5, y0 = dy - 0.5;
            float w;
            if (inside(x0, y0) && inside(x0 + 1, y0) && inside(x0, y0 + 1) && inside(x0 + 1, y0 + 1)) {
                w = 1;  // convex: all corners inside means the whole cell is
            } else {
                int count = 0;
                for (int sy = 0; sy < kSub; ++sy)
                    for (int sx = 0; sx < kSub; ++sx)
                        count += inside(x0 + (sx + 0.5) / kSub, y0 + (sy + 0.5) / kSub);
                w = float(count) / (kSub * kSub);
            }
            if (w <= 0) continue;
            total += w;
            if (w == 1) {
                if (row.fullHi < row.fullLo) row.fullLo = dx;
                row.fullHi = dx;
            } else {
                row.partial.push_back({dx, w});
            }
        }
        if (row.fullHi >= row.fullLo || !row.partial.empty()) k.rows.push_back(std::move(row));
    }
    k.totalWeight = total;
    return k;
}

namespace {

// Overlap length of [a0, a1] and [b0, b1].
double overlap(double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

}  // namespace

FilteredGel::FilteredGel(const Light &light, const Gel *gel, const PixelGrid &grid,
                         const TileWindow &window, int threads)
    : window_(window), width_(window.x1 - window.x0) {
    const int height = window.y1 - window.y0;
    planes_.assign(size_t(std::max(0, height)) * 3 * std::max(0, width_), 0.0f);
    if (width_ <= 0 || height <= 0) return;

    const double s = grid.scale;
    const bool blur = light.hasBlur();
    const EllipseKernel kernel =
        blur ? EllipseKernel::build(light.params.blurA * s, light.params.blurB * s,
                                    light.params.blurAngleDeg)
             : EllipseKernel{};
    // The pixel-averaged gel on the window grown by the kernel radius (zero beside the
    // rectangle), planar, so the convolution's inner loop has no bounds checks.
    const int padX = blur ? kernel.radiusX + 1 : 0, padY = blur ? kernel.radiusY : 0;
    const int px0 = window.x0 - padX, py0 = window.y0 - padY;
    const int pw = width_ + 2 * padX, ph = height + 2 * padY;
    const Rect rect{light.textureCenter.x - 0.5 * light.textureSize.x,
                    light.textureCenter.y - 0.5 * light.textureSize.y, light.textureSize.x,
                    light.textureSize.y};
    int sub = 1;  // sub-samples per pixel side where gel texels are smaller than pixels
    if (gel)
        sub = std::clamp(int(std::ceil(std::max(gel->width() / (rect.width * s),
                                                gel->height() / (rect.height * s)))),
                         1, 4);
    std::vector<float> averaged(size_t(ph) * 3 * pw, 0.0f);
    auto averageRows = [&](const TileWindow &t) {
        for (int r = t.y0; r < t.y1; ++r) {
            const int j = py0 + r;
            const double y0 = grid.origin.y + j / s, y1 = grid.origin.y + (j + 1) / s;
            const double cy = overlap(y0, y1, rect.y, rect.y + rect.height) * s;
            if (cy <= 0) continue;
            float *plane = &averaged[size_t(r) * 3 * pw];
            for (int q = 0; q < pw; ++q) {
                const int i = px0 + q;
                const double x0 = grid.origin.x + i / s, x1 = grid.origin.x + (i + 1) / s;
                const double coverage = cy * overlap(x0, x1, rect.x, rect.x + rect.width) * s;
                if (coverage <= 0) continue;
                double sum[3] = {1, 1, 1};
                if (gel) {
                    sum[0] = sum[1] = sum[2] = 0;
                    for (int sy = 0; sy < sub; ++sy)
                        for (int sx = 0; sx < sub; ++sx) {
                            const Point2 p = grid.canvasFromPixel(i + (sx + 0.5) / sub,
                                                                  j + (sy + 0.5) / sub);
                            Point2 uv = light.gelCoord(p, {0, 0});
                            uv = {std::clamp(uv.x, 0.0, 1.0), std::clamp(uv.y, 0.0, 1.0)};
                            const Rgb f = gel->sample(uv);
                            for (int c = 0; c < 3; ++c) sum[c] += f[c];
                        }
                    for (double &v : sum) v /= sub * sub;
                }
                for (int c = 0; c < 3; ++c) plane[size_t(c) * pw + q] = float(sum[c] * coverage);
            }
        }
    };
    parallelTiles({0, 0, 1, ph}, 16, threads, averageRows, nullptr);

    if (!blur) {
        planes_ = std::move(averaged);
        return;
    }
    // Row prefix sums (double accumulation, float storage: exact to ~1e-7 relative per tap).
    std::vector<float> prefix(size_t(ph) * 3 * (pw + 1));
    parallelTiles(
        {0, 0, 1, ph * 3}, 48, threads,
        [&](const TileWindow &t) {
            for (int r = t.y0; r < t.y1; ++r) {
                const float *src = &averaged[size_t(r) * pw];
                float *dst = &prefix[size_t(r) * (pw + 1)];
                double acc = 0;
                dst[0] = 0;
                for (int q = 0; q < pw; ++q) dst[q + 1] = float(acc += src[q]);
            }
        },
        nullptr);
    const float norm = float(1 / kernel.totalWeight);
    parallelTiles(
        {0, 0, 1, height}, 8, threads,
        [&](const TileWindow &t) {
            for (int r = t.y0; r < t.y1; ++r) {
                for (int c = 0; c < 3; ++c) {
                    float *out = &planes_[(size_t(r) * 3 + c) * width_];
                    for (const EllipseKernel::Row &row : kernel.rows) {
                        const int sr = r + padY + row.dy;  // padded source row
                        const float *pre = &prefix[(size_t(sr) * 3 + c) * (pw + 1)];
                        const float *val = &averaged[(size_t(sr) * 3 + c) * pw];
                        if (row.fullHi >= row.fullLo) {
                            const int lo = padX + row.fullLo, hi = padX + row.fullHi + 1;
                            for (int q = 0; q < width_; ++q) out[q] += pre[q + hi] - pre[q + lo];
                        }
                        for (const EllipseKernel::Tap &tap : row.partial) {
                            const float *src = val + padX + tap.dx;
                            for (int q = 0; q < width_; ++q) out[q] += tap.weight * src[q];
                        }
                    }
                    for (int q = 0; q < width_; ++q) out[q] = std::max(0.0f, out[q] * norm);
                }
            }
        },
        nullptr);
}

}  // namespace dlls
