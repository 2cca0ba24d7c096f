#include "render/unshadowed/gel_filter.h"

#include <algorithm>
#include <cmath>

#include "core/vector_clones.h"
#include "render/unshadowed/quad_coverage.h"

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
    // Only the fine points inside the ellipse, row by row (its chord is analytic): the cost is
    // the ellipse's area, not its bounding box's (a long thin rotated ellipse).
    const int ny = int(std::ceil(ey / h));
    // x^2 (Pxx) + 2 x y (Pxy) + y^2 (Pyy) <= 1 is the ellipse.
    const double pxx = u.x * u.x / (a * a) + v.x * v.x / (b * b);
    const double pxy = u.x * u.y / (a * a) + v.x * v.y / (b * b);
    const double pyy = u.y * u.y / (a * a) + v.y * v.y / (b * b);
    for (int gy = -ny; gy <= ny; ++gy) {
        const double y = gy * h;
        const double disc = pxy * pxy * y * y - pxx * (pyy * y * y - 1);
        if (disc < 0) continue;
        const double mid = -pxy * y / pxx, half = std::sqrt(disc) / pxx;
        const int gx0 = int(std::ceil((mid - half) / h)), gx1 = int(std::floor((mid + half) / h));
        for (int gx = gx0; gx <= gx1; ++gx) {
            const double x = gx * h;
            if (!inside(x, y)) continue;
            const int ix = int(std::floor(x)), iy = int(std::floor(y));
            const double fx = x - ix, fy = y - iy;  // tent weights of the 4 nearest taps
            const double wx[2] = {1 - fx, fx}, wy[2] = {1 - fy, fy};
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                    w[size_t(iy + dy + k.radiusY) * tw + (ix + dx + k.radiusX)] +=
                        wx[dx] * wy[dy] * h * h;
        }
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
DLLS_VECTOR_CLONES void accumulateTap(const float *src, float w, float dx, int n, float *sum,
                                      float *moment) {
    const float wx = w * dx;
    for (int q = 0; q < n; ++q) {
        sum[q] += w * src[q];
        moment[q] += wx * src[q];
    }
}

DLLS_VECTOR_CLONES void addRow(const float *rowSum, float dy, int n, float *f0, float *my) {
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
    // The major axis bounds it too (a long thin kernel costs its length in rows and taps per
    // cell): a kernel spans at most kMaxKernelCells cells, whatever the blur.
    if (!light.hasBlur()) return 1;
    const double minorPixels = std::min(light.params.blurA, light.params.blurB) * grid.scale;
    const double majorPixels = std::max(light.params.blurA, light.params.blurB) * grid.scale;
    const double factor =
        std::max(minorPixels / kPixelsPerCoarseCell, majorPixels / kMaxKernelCells);
    return int(std::clamp(factor, 1.0, double(kMaxFactor)));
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
                         const TileWindow &window, int threads, Mode mode, Storage *storage)
    : window_(window), gel_(std::move(gel)), storage_(storage) {
    if (storage_) {
        planes_ = std::move(storage_->planes);
        averaged_ = std::move(storage_->averaged);
    }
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
    auto down = [&](int v) { return floorDiv(v, factor_); };
    prepare(light, coarse,
            {down(window.x0) - 1, down(window.y0) - 1, down(window.x1 - 1) + 2,
             down(window.y1 - 1) + 2},
            thinning);
    if (mode != Mode::Deferred) refine(bandCount_, threads);
}

FilteredGel::~FilteredGel() {
    if (!storage_) return;
    // Whichever buffers this filter still holds go back (the larger one as the planes).
    if (averaged_.capacity() > planes_.capacity()) std::swap(averaged_, planes_);
    storage_->planes = std::move(planes_);
    storage_->averaged = std::move(averaged_);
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
    // At the coarsest grid a kernel may still exceed kMaxKernelCells (blur x scale beyond
    // ~1e12 pixels): its axes are then held there and its weight scaled by the area ratio,
    // which is exact wherever the window is inside or outside the whole ellipse and places the
    // rim within 2^40 pixels of the rectangle.
    double a = light.params.blurA * s, b = light.params.blurB * s;
    areaScale_ = 1;
    if (blur && std::max(a, b) > kMaxKernelCells) {
        const double shrink = kMaxKernelCells / std::max(a, b);
        const double a1 = std::max(a * shrink, EllipseKernel::kMinAxis),
                     b1 = std::max(b * shrink, EllipseKernel::kMinAxis);
        areaScale_ = (a1 * b1) /
                     (std::max(a, EllipseKernel::kMinAxis) * std::max(b, EllipseKernel::kMinAxis));
        a = a1;
        b = b1;
    }
    kernel_ = blur ? EllipseKernel::build(a, b, light.params.blurAngleDeg) : EllipseKernel{};
    // The pixel-averaged gel on the window grown by the kernel radius, planar, so that the
    // convolution's inner loop has no bounds checks. With blur, only where the rectangle is:
    // beside it the gel is zero, so a kernel far wider than the rectangle (or the window)
    // costs the rectangle's cells, not the kernel's.
    padX_ = blur ? kernel_.radiusX + 1 : 0;
    padY_ = blur ? kernel_.radiusY : 0;
    // (With a rotated gel, the rectangle's bounds; its pixels' coverage is then the quad's.)
    const Vector2 half = light.textureHalfExtent();
    rect_ = {light.textureCenter.x - half.x, light.textureCenter.y - half.y, 2 * half.x,
             2 * half.y};
    quad_.reset();
    if (light.gelRotated()) {
        std::array<Point2, 4> corners;
        const Vector2 u = light.gelAxisU * (0.5 * light.textureSize.x),
                      v = light.gelAxisV * (0.5 * light.textureSize.y);
        corners[0] = light.textureCenter - u - v;
        corners[1] = light.textureCenter + u - v;
        corners[2] = light.textureCenter + u + v;
        corners[3] = light.textureCenter - u + v;
        quad_ = corners;
    }
    const Rect &rect = rect_;
    auto cell = [&](double canvas, double origin) {
        return std::clamp(std::floor((canvas - origin) * s), -2e9, 2e9);
    };
    const int64_t x0 = int64_t(window.x0) - padX_, x1 = int64_t(window.x1) + padX_;
    const int64_t y0 = int64_t(window.y0) - padY_, y1 = int64_t(window.y1) + padY_;
    int64_t sx0 = x0, sx1 = x1, sy0 = y0, sy1 = y1;
    if (blur) {
        sx0 = std::max<int64_t>(x0, int64_t(cell(rect.x, grid.origin.x)) - 1);
        sx1 = std::min<int64_t>(x1, int64_t(cell(rect.x + rect.width, grid.origin.x)) + 2);
        sy0 = std::max<int64_t>(y0, int64_t(cell(rect.y, grid.origin.y)) - 1);
        sy1 = std::min<int64_t>(y1, int64_t(cell(rect.y + rect.height, grid.origin.y)) + 2);
        if (sx0 >= sx1 || sy0 >= sy1) sx0 = sx1 = sy0 = sy1 = 0;  // no gel within reach
    }
    srcX0_ = int(sx0);
    srcY0_ = int(sy0);
    paddedWidth_ = int(sx1 - sx0);
    paddedHeight_ = int(sy1 - sy0);
    height_ = height;
    light_ = light;
    grid_ = grid;
    sub_ = 1;  // sub-samples per pixel side where gel texels are smaller than pixels
    if (gel_)
        sub_ = int(std::clamp(std::ceil(std::max(gel_->width() / (light.textureSize.x * s),
                                                 gel_->height() / (light.textureSize.y * s))),
                              1.0, 4.0));
    sub_ = std::max(1, sub_ / thinning);
    // The prefix tables' quantum: the largest run sum (kernel width x the largest averaged
    // value) and moment (times the kernel radius) stay below 2^62, at 2^-40 or so of the peak.
    if (blur) {
        const double peak = std::max(gel_ ? double(gel_->peak()) : 1.0, 1e-30) * (1 + 1e-6);
        const double reach = double(kernel_.radiusX) + 2;
        fixedScale_ = std::ldexp(1.0, std::ilogb(std::ldexp(1.0, 61) / (peak * 2 * reach * reach)));
    }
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
    const int px0 = srcX0_, py0 = srcY0_, pw = paddedWidth_;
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
                    const double coverage =
                        quad_ ? quadBoxOverlap(*quad_, x0, y0, x1, y1) * s * s
                              : cy * overlap(x0, x1, rect.x, rect.x + rect.width) * s;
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
    // The source rows these bands read (source row sr is plane row srcY0_ + sr).
    const int offY = planeWindow_.y0 - srcY0_, offX = planeWindow_.x0 - srcX0_;
    averageRows(std::clamp(std::min(height_, last * kBand) + offY + padY_, 0, paddedHeight_),
                threads);
    if (planeCount_ == 3) {  // no blur: the averaged rows are the planes
        nextBand_ = last;
        if (complete()) {
            std::swap(planes_, averaged_);
            if (!storage_) averaged_ = {};
            gel_.reset();
        }
        return;
    }
    const EllipseKernel &kernel = kernel_;
    const FloatPlanes &averaged = averaged_;
    const int padY = padY_, pw = paddedWidth_, ph = paddedHeight_, height = height_;
    // Per band of output rows, prefix tables of the band's source rows: A(q) = sum of P before
    // q and B(q) = sum of q' P(q') before q. A kernel row's run [lo, hi] at output q is then
    // S0 = A(x+hi+1) - A(x+lo), S1 = sum d P(x+d) = B(x+hi+1) - B(x+lo) - x S0 (x the output's
    // column in the source row): two loads each, no dependency chain. Runs reaching past the
    // source (where the gel is zero) read its ends: A and B are constant there. Plus the
    // fractional end taps. The moments let E0 carry the first-order covariance of gel and
    // geometry across the kernel (render/unshadowed/geometry_field.h).
    // The tables hold P on a fixed quantum (fixedScale_) in wrapping 64-bit integers: a run's
    // difference is then exact whatever the table's first column, so a pixel's value does not
    // depend on where the window (and so the source row) starts.
    const float normF = float(areaScale_ / kernel.totalWeight);
    const double toValue = 1 / fixedScale_, fixedScale = fixedScale_;
    // One run of consecutive bands per thread, so each allocates its scratch once (a band's
    // values do not depend on which thread computes it).
    const int perThread = (last - first + std::max(1, threads) - 1) / std::max(1, threads);
    parallelTiles(
        {0, first, 1, last}, perThread, threads,
        [&](const TileWindow &t) {
            const size_t n = static_cast<size_t>(width_), stride = static_cast<size_t>(pw) + 1;
            std::vector<float> f0(n), mx(n), my(n), rowSum(n);
            UninitializedVector<uint64_t> prefixA, prefixB;  // every entry written per band
            for (int band = t.y0; band < t.y1; ++band) {
                const int r0 = band * kBand, r1 = std::min(height, r0 + kBand);
                // The source rows the band reads.
                const int s0 = std::clamp(r0 + offY - padY, 0, ph);
                const int s1 = std::clamp(r1 + offY + padY, s0, ph);
                prefixA.resize(size_t(s1 - s0) * 3 * stride);
                prefixB.resize(prefixA.size());
                for (int sr = s0; sr < s1; ++sr)
                    for (int c = 0; c < 3; ++c) {
                        const float *src = &averaged[(size_t(sr) * 3 + c) * pw];
                        uint64_t *pa = &prefixA[(size_t(sr - s0) * 3 + c) * stride];
                        uint64_t *pb = &prefixB[(size_t(sr - s0) * 3 + c) * stride];
                        uint64_t accA = 0, accB = 0;
                        pa[0] = pb[0] = 0;
                        for (int q = 0; q < pw; ++q) {
                            const uint64_t v = uint64_t(std::llrint(double(src[q]) * fixedScale));
                            pa[q + 1] = accA += v;
                            pb[q + 1] = accB += uint64_t(q) * v;
                        }
                    }
                // A run's sums from the tables at its ends, x its output's source column.
                auto runSums = [toValue](const uint64_t *pa, const uint64_t *pb, int l, int h,
                                         int64_t x, float &sum, float &moment) {
                    const uint64_t s = pa[h] - pa[l];
                    const uint64_t m = (pb[h] - pb[l]) - uint64_t(x) * s;
                    sum = float(double(int64_t(s)) * toValue);
                    moment += float(double(int64_t(m)) * toValue);
                };
                for (int r = r0; r < r1; ++r) {
                    for (int c = 0; c < 3; ++c) {
                        std::fill(f0.begin(), f0.end(), 0.0f);
                        std::fill(mx.begin(), mx.end(), 0.0f);
                        std::fill(my.begin(), my.end(), 0.0f);
                        for (const EllipseKernel::Row &row : kernel.rows) {
                            const int sr = r + offY + row.dy;   // source row
                            if (sr < s0 || sr >= s1) continue;  // the gel is zero there
                            // This kernel row's share of F0 (its My contribution is dy times it):
                            // its full run assigns every output's sum; without one, the partial
                            // taps add to zero.
                            if (row.fullHi < row.fullLo)
                                std::fill(rowSum.begin(), rowSum.end(), 0.0f);
                            if (row.fullHi >= row.fullLo) {
                                const uint64_t *pa = &prefixA[(size_t(sr - s0) * 3 + c) * stride];
                                const uint64_t *pb = &prefixB[(size_t(sr - s0) * 3 + c) * stride];
                                const int lo = offX + row.fullLo, hi = offX + row.fullHi + 1;
                                // Outputs whose run lies inside the source, then the rest.
                                const int qa = std::clamp(-lo, 0, width_);
                                const int qb = std::clamp(pw - hi + 1, qa, width_);
                                for (int q = qa; q < qb; ++q)
                                    runSums(pa, pb, q + lo, q + hi, q + offX, rowSum[size_t(q)],
                                            mx[size_t(q)]);
                                auto clamped = [&](int q) {
                                    runSums(pa, pb, std::clamp(q + lo, 0, pw),
                                            std::clamp(q + hi, 0, pw), q + offX, rowSum[size_t(q)],
                                            mx[size_t(q)]);
                                };
                                for (int q = 0; q < qa; ++q) clamped(q);
                                for (int q = qb; q < width_; ++q) clamped(q);
                            }
                            const float *val = &averaged[(size_t(sr) * 3 + c) * pw];
                            for (const EllipseKernel::Tap &tap : row.partial) {
                                // Output q reads source column q + offX + dx: inside for these q.
                                const int shift = offX + tap.dx;
                                const int qa = std::clamp(-shift, 0, width_);
                                const int qb = std::clamp(pw - shift, qa, width_);
                                if (qb > qa)
                                    accumulateTap(val + shift + qa, tap.weight, float(tap.dx),
                                                  qb - qa, rowSum.data() + qa, mx.data() + qa);
                            }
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
        if (!storage_) averaged_ = {};
        kernel_ = {};
        gel_.reset();
    }
}

}  // namespace dlls
