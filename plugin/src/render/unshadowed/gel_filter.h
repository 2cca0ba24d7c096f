// gel_filter.h: the gel term of the unshadowed irradiance, on a window of a pixel grid.
//
//   F0(p) = (box_pixel * gel_on_rect * K)(p),  K = the uniform blur ellipse, normalized
//
// The gel is averaged over each pixel (supersampled when its texels are smaller than pixels;
// the rectangle's edge by exact coverage, of a rotated rectangle too), then convolved with K by row
// spans: per kernel row one run of full-weight taps kept as a running sum plus a few fractional
// taps at its ends, so the ellipse is exact and anti-aliased (not a Gaussian) at O(kernel height)
// per pixel. The same pass gives the kernel's first moments (for the gel-geometry covariance). F0
// depends on the gel, the texture rectangle and the blur only: shadow-handle, alpha_e and
// gel-height gestures never re-filter it.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/parallel.h"
#include "core/uninitialized.h"
#include "image/gel.h"
#include "light/light.h"
#include "scene/scene.h"

namespace dlls {

// The filter writes every value it keeps: zero-filling ~100 MB of planes first would cost a whole
// progressive pass in page faults.
using FloatPlanes = UninitializedVector<float>;

// The blur ellipse in pixel offsets: per row, a run of full taps and fractional end taps.
struct EllipseKernel {
    struct Tap {
        int dx;
        float weight;
    };
    struct Row {
        int dy;
        int fullLo = 0, fullHi = -1;  // taps dx in [fullLo, fullHi] have weight 1
        std::vector<Tap> partial;
    };
    std::vector<Row> rows;
    int radiusX = 0, radiusY = 0;
    double totalWeight = 1;

    // Semi-axes a, b in pixels along angle degrees; an axis below kMinAxis pixels is widened
    // to it (a line blur stays a line, far below the pixel's own box filter).
    static EllipseKernel build(double a, double b, double degrees);
    static constexpr double kMinAxis = 1e-3;
};

class FilteredGel {
  public:
    // Immediate: filtered at output resolution (or coarser for a wide kernel) before the
    // constructor returns. Preview: twice coarser when the blur's minor semi-axis spans at
    // least kPreviewMinPixels (4x cheaper: draft). FirstLook: kFirstLookFactor times coarser,
    // whatever the blur (a progressive pass's first image, replaced a few passes later).
    // Deferred: like Immediate, but the averaging and convolution run later, band by band,
    // through refine() (progressive passes stay bounded).
    enum class Mode { Immediate, Preview, FirstLook, Deferred };
    static constexpr int kFirstLookFactor = 4;

    // Filters over `window` (usually the footprint's pixels). gel may be null (white).
    // (The gel is kept while bands remain.)
    // Buffers a sequence of filters can pass on (a oneShot render's bands): a filter built with
    // one takes its buffers and gives them back when destroyed, so each band reuses the pages
    // of the last instead of faulting in fresh ones. Must outlive the filters that use it.
    struct Storage {
        FloatPlanes planes, averaged;
    };
    FilteredGel(const Light &light, std::shared_ptr<const Gel> gel, const PixelGrid &grid,
                const TileWindow &window, int threads, Mode mode = Mode::Immediate,
                Storage *storage = nullptr);
    ~FilteredGel();
    FilteredGel(const FilteredGel &) = delete;
    FilteredGel &operator=(const FilteredGel &) = delete;

    // Deferred filters: convolves the next `bands` bands of rows; complete() once all are.
    void refine(int bands, int threads);
    bool complete() const { return nextBand_ >= bandCount_; }
    // True when Preview or FirstLook made this a coarser stand-in for the Immediate filter.
    bool standIn() const { return standIn_; }

    const TileWindow &window() const { return window_; }
    // Plane c of row j (absolute pixel row), indexed by absolute column i, when filtered at
    // output resolution (coarse() == false). Planes 0-2: F0 per channel; with blur, 3-5 and
    // 6-8: the kernel's first moments, mean of f(p + d) d_x and f(p + d) d_y, d in pixels.
    const float &value(int c, int i, int j) const {
        return planes_[size_t((j - planeWindow_.y0) * planeCount_ + c) * width_ +
                       (i - planeWindow_.x0)];
    }
    // All planes at output pixel (i, j), interpolated when coarse().
    void sample(int i, int j, float out[9]) const;
    bool hasMoments() const { return planeCount_ == 9; }
    bool coarse() const { return factor_ > 1; }
    // The grid the planes are on: output pixels divided by factor() (1 unless coarse()).
    int factor() const { return factor_; }
    const TileWindow &planeWindow() const { return planeWindow_; }
    // Plane c of plane-grid row b, indexed from planeWindow().x0 (moments in plane cells).
    const float *planeRow(int c, int b) const {
        return &planes_[size_t((b - planeWindow_.y0) * planeCount_ + c) * width_];
    }

    // A kernel whose minor semi-axis spans this many output pixels per coarse cell or more
    // is filtered on the coarser grid; so is one whose major semi-axis spans more than
    // kMaxKernelCells output pixels (then to at most that many cells).
    static constexpr double kPixelsPerCoarseCell = 6;
    static constexpr double kMaxKernelCells = 1024;
    static constexpr int kMaxFactor = 1 << 30;
    // The least minor semi-axis (output pixels) the Preview mode filters twice coarser.
    static constexpr double kPreviewMinPixels = 2;

  private:
    // Averages the gel per pixel and, without blur, is done; with blur, sets up the bands.
    // thinning: divides the gel sub-samples per pixel side (a stand-in's coarser grid).
    void prepare(const Light &light, const PixelGrid &grid, const TileWindow &window, int thinning);
    // Averages the gel over padded rows [averagedRows_, rows).
    void averageRows(int rows, int threads);
    static int naturalFactor(const Light &light, const PixelGrid &grid);
    // Whether Preview / FirstLook filter differently from Immediate.
    static bool previewDiffers(const Light &light, const PixelGrid &grid);
    static bool firstLookDiffers(const Light &light, const PixelGrid &grid);

    TileWindow window_;       // the output pixels covered
    TileWindow planeWindow_;  // the pixels of the grid the planes are on
    int factor_ = 1;
    bool standIn_ = false;
    int width_ = 0;
    int planeCount_ = 3;
    FloatPlanes planes_;  // rows x planes x width
    // The convolution's inputs while bands remain (released once complete).
    static constexpr int kBand = 32;
    FloatPlanes averaged_;  // padded rows x 3 x padded width (each row written when averaged)
    EllipseKernel kernel_;
    double areaScale_ = 1;   // the true ellipse's area / the filtered one's (1 but at extremes)
    double fixedScale_ = 1;  // averaged values in units of 1 / fixedScale_ (the prefix tables)
    // The source (the averaged gel): plane cells [srcX0_, +paddedWidth_) x [srcY0_,
    // +paddedHeight_), the planes' window grown by the kernel radius (padX_, padY_) and, with
    // blur, cut to the rectangle's cells.
    int padX_ = 0, padY_ = 0, srcX0_ = 0, srcY0_ = 0, paddedWidth_ = 0, paddedHeight_ = 0;
    int height_ = 0;
    int averagedRows_ = 0, sub_ = 1;
    std::shared_ptr<const Gel> gel_;
    Light light_;
    PixelGrid grid_;
    Rect rect_;                                  // the texture rectangle's bounds
    std::optional<std::array<Point2, 4>> quad_;  // its corners, when the gel is rotated
    int nextBand_ = 0, bandCount_ = 0;
    Storage *storage_ = nullptr;
};

}  // namespace dlls
