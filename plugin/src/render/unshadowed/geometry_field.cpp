#include "render/unshadowed/geometry_field.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace dlls {
namespace {

// A product Gauss rule on the unit disk: 5-point Gauss-Legendre in t = r^2 (uniform in area)
// times 12 equally spaced angles. Exact for polynomials of degree 9 in kappa, so the smooth G
// (and its linear fit) integrate to ~1e-8; a low-discrepancy set would leave O(1/N) of G's
// linear trend in the mean.
struct KernelPoint {
    Vector2 disk;
    double weight;
};
std::vector<KernelPoint> diskRule() {
    static const double t[5] = {0.04691007703066800, 0.23076534494715845, 0.5, 0.76923465505284155,
                                0.95308992296933200};
    static const double w[5] = {0.11846344252809454, 0.23931433524968324, 0.28444444444444444,
                                0.23931433524968324, 0.11846344252809454};
    constexpr int kAngles = 12;
    std::vector<KernelPoint> rule;
    for (int a = 0; a < 5; ++a)
        for (int k = 0; k < kAngles; ++k) {
            const double phi = (k + 0.5) * (2 * M_PI / kAngles), r = std::sqrt(t[a]);
            rule.push_back({{r * std::cos(phi), r * std::sin(phi)}, w[a] / kAngles});
        }
    return rule;
}

// Gbar and the least-squares slope g of G over the kernel (offsets in pixels).
GeometryTerms fitGeometry(const Light &light, Point2 p, const std::vector<Vector2> &kappas,
                          const std::vector<double> &weights, double scale) {
    double mean = 0;
    // (At most the 60 points of the disk rule: no allocation per node.)
    std::array<double, 64> g;
    for (size_t n = 0; n < kappas.size(); ++n) {
        g[n] = light.geometryRatio(light.slope(p, kappas[n]));
        mean += weights[n] * g[n];
    }
    GeometryTerms t;
    t.mean = float(mean);
    if (kappas.size() < 3) return t;
    double cxx = 0, cxy = 0, cyy = 0, bx = 0, by = 0;
    for (size_t n = 0; n < kappas.size(); ++n) {
        const double dx = kappas[n].x * scale, dy = kappas[n].y * scale;
        const double w = weights[n], dg = g[n] - mean;
        cxx += w * dx * dx;
        cxy += w * dx * dy;
        cyy += w * dy * dy;
        bx += w * dx * dg;
        by += w * dy * dg;
    }
    const double det = cxx * cyy - cxy * cxy;
    if (!(std::abs(det) > 1e-30 * (cxx * cyy + 1e-300))) return t;  // a line kernel: no fit
    t.gx = float((cyy * bx - cxy * by) / det);
    t.gy = float((cxx * by - cxy * bx) / det);
    return t;
}

}  // namespace

GeometryTerms GeometryField::exactAt(double px, double py) const {
    if (constant_) return nodes_[0];
    return fitGeometry(light_, grid_.canvasFromPixel(px + 0.5, py + 0.5), kappas_, weights_,
                       grid_.scale);
}

GeometryField::GeometryField(const Light &light, const PixelGrid &grid, const TileWindow &window,
                             int threads)
    : light_(light), grid_(grid) {
    std::vector<Vector2> &kappas = kappas_;
    std::vector<double> &weights = weights_;
    if (light.hasBlur()) {
        for (const KernelPoint &k : diskRule()) {
            kappas.push_back(light.kappaFromDisk(k.disk));
            weights.push_back(k.weight);
        }
    } else {
        kappas.push_back({0, 0});
        weights.push_back(1);
    }
    if (light.alphaE == 0) {
        // The slope is the same at every p: one set of terms.
        nodes_.push_back(fitGeometry(light, light.textureCenter, kappas, weights, grid.scale));
        return;
    }
    constant_ = false;
    const double pixelsPerScale = light.gelHeight * grid.scale / light.alphaE;
    const double spacing =
        std::clamp(0.01 * pixelsPerScale, 1.0, 16.0);  // (in double: it may be huge)
    spacing_ = 1;
    while (2 * spacing_ <= spacing) spacing_ *= 2;
    auto down = [&](int v) { return floorDiv(v, spacing_) * spacing_; };
    // A margin for coarse filter cells, whose centres lie up to 1.5 cells (of up to
    // kLatticeMarginFactor pixels) beyond the window: reads there must not clamp, or they would
    // depend on where the window ends (coarser cells use exactAt).
    constexpr int kMargin = 2 * kLatticeMarginFactor + 8;
    originX_ = down(window.x0 - kMargin);
    originY_ = down(window.y0 - kMargin);
    columns_ = std::max(2, (window.x1 + kMargin - originX_ + spacing_ - 1) / spacing_ + 2);
    rows_ = std::max(2, (window.y1 + kMargin - originY_ + spacing_ - 1) / spacing_ + 2);
    nodes_.resize(size_t(columns_) * rows_);
    parallelTiles(
        {0, 0, 1, rows_}, 8, threads,
        [&](const TileWindow &t) {
            for (int b = t.y0; b < t.y1; ++b)
                for (int a = 0; a < columns_; ++a) {
                    const Point2 p = grid.canvasFromPixel(originX_ + a * spacing_ + 0.5,
                                                          originY_ + b * spacing_ + 0.5);
                    nodes_[size_t(b) * columns_ + a] =
                        fitGeometry(light, p, kappas, weights, grid.scale);
                }
        },
        nullptr);
}

}  // namespace dlls
