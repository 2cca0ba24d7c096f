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
    // Each tap weighs the ellipse with a pixel tent (box * box): the pixel-averaged gel times
    // these weights is then exact for the rectangle's edge (pixel-constant between pixel
    // boundaries), tends to the identity as the ellipse shrinks (the tent vanishes at +-1), and
    // over-blurs a smooth gel by one pixel box at most. The ellipse is integrated on a fine
    // grid splatted into the taps; taps whose whole support is inside are exactly 1.
    EllipseKernel k;
    const double ex = std::hypot(a * u.x, b * v.x), ey = std::hypot(a * u.y, b * v.y);
    k.radiusX = int(std::ceil(ex + 1));
    k.radiusY = int(std::ceil(ey + 1));
    const int tw = 2 * k.radiusX + 1, th = 2 * k.radiusY + 1;
    std::vector<double> w(size_t(tw) * th, 0.0);
    const double h = std::max({std::min(0.125, std::min(a, b) / 8), std::sqrt(a * b) / 400, 1e-4});
    const int nx = int(std::ceil(ex / h)), ny = int(std::ceil(ey / h));
    for (int gy = -ny; gy <= ny; ++gy)
        for (int gx = -nx; gx <= nx; ++gx) {
            const double x = gx * h, y = gy * h;
            if (!inside(x, y)) continue;
            const int ix = int(std::floor(x)), iy = int(std::floor(y));
            const double fx = x - ix, fy = y - iy;  // tent weights of the 4 nearest taps
            const double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                    w[size_t(iy + dy + k.radiusY) * tw + (ix + dx + k.radiusX)] +=
                        wx[dx] * wy[dy] * h * h;
        }
    double peak = 0;  // taps below 1e-4 of the largest are dropped (relative: a vanishing
    for (double value : w) peak = std::max(peak, value);  // ellipse keeps its single tap)
    double total = 0;
    for (int dy = -k.radiusY; dy <= k.radiusY; ++dy) {
        Row row;
        row.dy = dy;
        for (int dx = -k.radiusX; dx <= k.radiusX; ++dx) {
            float weight = float(w[size_t(dy + k.radiusY) * tw + (dx + k.radiusX)]);
            if (inside(dx - 1, dy - 1) && inside(dx + 1, dy - 1) && inside(dx - 1, dy + 1) &&
                inside(dx + 1, dy + 1))
                weight = 1;  // convex: the whole support is inside
            if (!(weight > 1e-4 * peak)) continue;
            total += weight;
            if (weight == 1) {
                if (row.fullHi < row.fullLo) row.fullLo = dx;
                row.fullHi = dx;
            } else {
                row.partial.push_back({dx, weight});
            }
        }
        if (row.fullHi >= row.fullLo || !row.partial.empty()) k.rows.push_back(std::move(row));
    }
    k.totalWeight = total;
    return k;
}

namespace {

// The convolution's inner loops, cloned for AVX2 where the CPU has it (the baseline x86-64
// build is SSE2 only); the default clone is the same code.
__attribute__((target_clones("avx2", "default"))) void accumulateTap(const float *src, float w,
                                                                     float dx, int n, float *sum,
                                                                     float *moment) {
    const float wx = w * dx;
    for (int q = 0; q < n; ++q) {
        sum[q] += w * src[q];
        moment[q] += wx * src[q];
    }
}

__attribute__((target_clones("avx2", "default"))) void addRow(const float *rowSum, float dy, int n,
                                                              float *f0, float *my) {
    for (int q = 0; q < n; ++q) {
        f0[q] += rowSum[q];
        my[q] += dy * rowSum[q];
    }
}

// Overlap length of [a0, a1] and [b0, b1].
double overlap(double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

}  // namespace

int FilteredGel::naturalFactor(const Light &light, const PixelGrid &grid) {
    // A wide kernel leaves no detail finer than a fraction of its minor axis: filter on a grid
    // `factor_` times coarser (per-pixel cost stays O(1) in the output resolution) and
    // interpolate bilinearly.
    const double minorPixels = std::min(light.params.blurA, light.params.blurB) * grid.scale;
    return light.hasBlur() ? std::clamp(int(minorPixels / kPixelsPerCoarseCell), 1, 16) : 1;
}

bool FilteredGel::previewDiffers(const Light &light, const PixelGrid &grid) {
    // Kernels narrower than kPreviewMinPixels keep full resolution: halving the grid would
    // add more blur than they have (and break continuity as k -> 0).
    const double minorPixels = std::min(light.params.blurA, light.params.blurB) * grid.scale;
    return light.hasBlur() && naturalFactor(light, grid) == 1 && minorPixels >= kPreviewMinPixels;
}

bool FilteredGel::firstLookDiffers(const Light &light, const PixelGrid &grid) {
    return naturalFactor(light, grid) < kFirstLookFactor;
}

FilteredGel::FilteredGel(const Light &light, std::shared_ptr<const Gel> gel, const PixelGrid &grid,
                         const TileWindow &window, int threads, Mode mode)
    : window_(window), gel_(std::move(gel)) {
    factor_ = naturalFactor(light, grid);
    int thinning = 1;  // fewer gel sub-samples per pixel side on a stand-in's coarser grid
    if (mode == Mode::Preview && previewDiffers(light, grid)) {
        factor_ = 2;
        thinning = 2;
        standIn_ = true;
    } else if (mode == Mode::FirstLook && firstLookDiffers(light, grid)) {
        factor_ = kFirstLookFactor;
        thinning = kFirstLookFactor;
        standIn_ = true;
    }
    if (factor_ == 1) {
        prepare(light, grid, window, 1);
        if (mode != Mode::Deferred) refine(bandCount_, threads);
        return;
    }
    const PixelGrid coarse{grid.origin, grid.scale / factor_};
    auto down = [&](int v) { return v >= 0 ? v / factor_ : -((-v + factor_ - 1) / factor_); };
    prepare(light, coarse,
            {down(window.x0) - 1, down(window.y0) - 1, down(window.x1 - 1) + 2,
             down(window.y1 - 1) + 2},
            thinning);
    if (mode != Mode::Deferred) refine(bandCount_, threads);
}

void FilteredGel::sample(int i, int j, float out[9]) const {
    if (factor_ == 1) {
        for (int c = 0; c < planeCount_; ++c) out[c] = value(c, i, j);
        return;
    }
    const double x = (i + 0.5) / factor_ - 0.5, y = (j + 0.5) / factor_ - 0.5;
    const int a = std::clamp(int(std::floor(x)), planeWindow_.x0, planeWindow_.x1 - 2);
    const int b = std::clamp(int(std::floor(y)), planeWindow_.y0, planeWindow_.y1 - 2);
    const float fx = float(std::clamp(x - a, 0.0, 1.0)), fy = float(std::clamp(y - b, 0.0, 1.0));
    for (int c = 0; c < planeCount_; ++c) {
        const float *r0 = &planes_[size_t((b - planeWindow_.y0) * planeCount_ + c) * width_ +
                                   (a - planeWindow_.x0)];
        const float *r1 = r0 + size_t(planeCount_) * width_;
        const float top = r0[0] + (r0[1] - r0[0]) * fx, bottom = r1[0] + (r1[1] - r1[0]) * fx;
        // Moments are in coarse pixels of offset: scale them to output pixels.
        out[c] = (top + (bottom - top) * fy) * (c >= 3 ? float(factor_) : 1.0f);
    }
}

void FilteredGel::prepare(const Light &light, const PixelGrid &grid, const TileWindow &window,
                          int thinning) {
    planeWindow_ = window;
    width_ = window.x1 - window.x0;
    const int height = window.y1 - window.y0;
    planes_.clear();
    if (width_ <= 0 || height <= 0) return;

    const double s = grid.scale;
    const bool blur = light.hasBlur();
    kernel_ = blur ? EllipseKernel::build(light.params.blurA * s, light.params.blurB * s,
                                          light.params.blurAngleDeg)
                   : EllipseKernel{};
    // The pixel-averaged gel on the window grown by the kernel radius (zero beside the
    // rectangle), planar, so the convolution's inner loop has no bounds checks.
    padX_ = blur ? kernel_.radiusX + 1 : 0;
    padY_ = blur ? kernel_.radiusY : 0;
    paddedWidth_ = width_ + 2 * padX_;
    paddedHeight_ = height + 2 * padY_;
    height_ = height;
    light_ = light;
    grid_ = grid;
    rect_ = {light.textureCenter.x - 0.5 * light.textureSize.x,
             light.textureCenter.y - 0.5 * light.textureSize.y, light.textureSize.x,
             light.textureSize.y};
    sub_ = 1;  // sub-samples per pixel side where gel texels are smaller than pixels
    if (gel_)
        sub_ = std::clamp(int(std::ceil(std::max(gel_->width() / (rect_.width * s),
                                                 gel_->height() / (rect_.height * s)))),
                          1, 4);
    sub_ = std::max(1, sub_ / thinning);
    averaged_.resize(size_t(paddedHeight_) * 3 * paddedWidth_);
    averagedRows_ = 0;
    nextBand_ = 0;
    bandCount_ = (height + kBand - 1) / kBand;
    if (!blur) return;                            // the averaged gel is the answer, band by band
    planes_.resize(size_t(height) * 9 * width_);  // every value is written by its band
    planeCount_ = 9;
}

void FilteredGel::averageRows(int rows, int threads) {
    rows = std::min(rows, paddedHeight_);
    if (rows <= averagedRows_) return;
    const double s = grid_.scale;
    const int px0 = planeWindow_.x0 - padX_, py0 = planeWindow_.y0 - padY_, pw = paddedWidth_;
    const Rect &rect = rect_;
    const Gel *gel = gel_.get();
    const int sub = sub_;
    parallelTiles(
        {0, averagedRows_, 1, rows}, 16, threads,
        [&](const TileWindow &t) {
            for (int r = t.y0; r < t.y1; ++r) {
                const int j = py0 + r;
                const double y0 = grid_.origin.y + j / s, y1 = grid_.origin.y + (j + 1) / s;
                const double cy = overlap(y0, y1, rect.y, rect.y + rect.height) * s;
                float *plane = &averaged_[size_t(r) * 3 * pw];
                std::fill(plane, plane + size_t(3) * pw, 0.0f);  // zero beside the rectangle
                if (cy <= 0) continue;
                for (int q = 0; q < pw; ++q) {
                    const int i = px0 + q;
                    const double x0 = grid_.origin.x + i / s, x1 = grid_.origin.x + (i + 1) / s;
                    const double coverage = cy * overlap(x0, x1, rect.x, rect.x + rect.width) * s;
                    if (coverage <= 0) continue;
                    double sum[3] = {1, 1, 1};
                    if (gel) {
                        sum[0] = sum[1] = sum[2] = 0;
                        for (int sy = 0; sy < sub; ++sy)
                            for (int sx = 0; sx < sub; ++sx) {
                                const Point2 p = grid_.canvasFromPixel(i + (sx + 0.5) / sub,
                                                                       j + (sy + 0.5) / sub);
                                Point2 uv = light_.gelCoord(p, {0, 0});
                                uv = {std::clamp(uv.x, 0.0, 1.0), std::clamp(uv.y, 0.0, 1.0)};
                                const Rgb f = gel->sample(uv);
                                for (int c = 0; c < 3; ++c) sum[c] += f[c];
                            }
                        for (double &v : sum) v /= sub * sub;
                    }
                    for (int c = 0; c < 3; ++c)
                        plane[size_t(c) * pw + q] = float(sum[c] * coverage);
                }
            }
        },
        nullptr);
    averagedRows_ = rows;
}

void FilteredGel::refine(int bands, int threads) {
    const int first = nextBand_, last = std::min(bandCount_, nextBand_ + std::max(0, bands));
    if (first >= last) return;
    // The padded source rows these bands read.
    averageRows(std::min(height_, last * kBand) + 2 * padY_, threads);
    if (planeCount_ == 3) {  // no blur: the averaged rows are the planes
        nextBand_ = last;
        if (complete()) {
            planes_ = std::move(averaged_);
            averaged_ = {};
            gel_.reset();
        }
        return;
    }
    const EllipseKernel &kernel = kernel_;
    const FloatPlanes &averaged = averaged_;
    const int padX = padX_, padY = padY_, pw = paddedWidth_, height = height_;
    // Per band of output rows, double prefix tables of the band's source rows: A(q) = sum of P
    // before q and B(q) = sum of q' P(q') before q. A kernel row's run [lo, hi] at output q is
    // then S0 = A(x+hi+1) - A(x+lo), S1 = sum d P(x+d) = B(x+hi+1) - B(x+lo) - x S0 (x the
    // output's column in the padded row): two loads each, no dependency chain, vectorizable.
    // Plus the fractional end taps. The moments let E0 carry the first-order covariance of
    // gel and geometry across the kernel (render/geometry_field.h).
    const float normF = float(1 / kernel.totalWeight);
    parallelTiles(
        {0, first, 1, last}, 1, threads,
        [&](const TileWindow &t) {
            const size_t n = static_cast<size_t>(width_), stride = static_cast<size_t>(pw) + 1;
            // Single precision per tap (exact to ~1e-7 of the kernel sum), double prefix tables.
            std::vector<float> f0(n), mx(n), my(n), rowSum(n);
            std::vector<double> prefixA, prefixB;
            for (int band = t.y0; band < t.y1; ++band) {
                const int r0 = band * kBand, r1 = std::min(height, r0 + kBand);
                const int s0 = r0, s1 = r1 + 2 * padY;  // padded source rows the band reads
                prefixA.assign(size_t(s1 - s0) * 3 * stride, 0.0);
                prefixB.assign(prefixA.size(), 0.0);
                for (int sr = s0; sr < s1; ++sr)
                    for (int c = 0; c < 3; ++c) {
                        const float *src = &averaged[(size_t(sr) * 3 + c) * pw];
                        double *pa = &prefixA[(size_t(sr - s0) * 3 + c) * stride];
                        double *pb = &prefixB[(size_t(sr - s0) * 3 + c) * stride];
                        double accA = 0, accB = 0;
                        for (int q = 0; q < pw; ++q) {
                            pa[q + 1] = accA += src[q];
                            pb[q + 1] = accB += double(q) * src[q];
                        }
                    }
                for (int r = r0; r < r1; ++r) {
                    for (int c = 0; c < 3; ++c) {
                        std::fill(f0.begin(), f0.end(), 0.0f);
                        std::fill(mx.begin(), mx.end(), 0.0f);
                        std::fill(my.begin(), my.end(), 0.0f);
                        for (const EllipseKernel::Row &row : kernel.rows) {
                            const int sr = r + padY + row.dy;  // padded source row
                            // This kernel row's share of F0 (its My contribution is dy times it).
                            std::fill(rowSum.begin(), rowSum.end(), 0.0f);
                            if (row.fullHi >= row.fullLo) {
                                const double *pa = &prefixA[(size_t(sr - s0) * 3 + c) * stride];
                                const double *pb = &prefixB[(size_t(sr - s0) * 3 + c) * stride];
                                const int lo = padX + row.fullLo, hi = padX + row.fullHi + 1;
                                for (int q = 0; q < width_; ++q) {
                                    const double sum = pa[q + hi] - pa[q + lo];
                                    rowSum[size_t(q)] = float(sum);
                                    mx[size_t(q)] +=
                                        float((pb[q + hi] - pb[q + lo]) - double(q + padX) * sum);
                                }
                            }
                            const float *val = &averaged[(size_t(sr) * 3 + c) * pw] + padX;
                            for (const EllipseKernel::Tap &tap : row.partial)
                                accumulateTap(val + tap.dx, tap.weight, float(tap.dx), width_,
                                              rowSum.data(), mx.data());
                            addRow(rowSum.data(), float(row.dy), width_, f0.data(), my.data());
                        }
                        float *o0 = &planes_[(size_t(r) * 9 + c) * width_];
                        float *ox = o0 + size_t(3) * width_, *oy = o0 + size_t(6) * width_;
                        for (int q = 0; q < width_; ++q) {
                            o0[q] = std::max(0.0f, f0[size_t(q)] * normF);
                            ox[q] = mx[size_t(q)] * normF;
                            oy[q] = my[size_t(q)] * normF;
                        }
                    }
                }
            }
        },
        nullptr);
    nextBand_ = last;
    if (complete()) {  // the inputs are no longer needed
        averaged_ = {};
        kernel_ = {};
        gel_.reset();
    }
}

}  // namespace dlls
