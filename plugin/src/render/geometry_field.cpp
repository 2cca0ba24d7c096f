#include "render/geometry_field.h"

#include <algorithm>
#include <cmath>

#include "render/sampler.h"

namespace dlls {
namespace {

// A fixed quadrature of the blur ellipse: the 2-D R_d sequence mapped concentrically (the
// integrand is smooth, so 64 points reach ~1e-5).
constexpr int kKernelPoints = 64;

double meanGeometry(const Light &light, Point2 p, const std::vector<Vector2> &kappas) {
    double sum = 0;
    for (const Vector2 &k : kappas) sum += light.geometryRatio(light.slope(p, k));
    return sum / double(kappas.size());
}

}  // namespace

GeometryField::GeometryField(const Light &light, const PixelGrid &grid, const TileWindow &window)
    : window_(window) {
    std::vector<Vector2> kappas;
    if (light.hasBlur()) {
        for (int n = 0; n < kKernelPoints; ++n) {
            // An unshifted, centred lattice: the n-th R_2 point.
            const double u = std::fmod(0.5 + (n + 1) * 0.7548776662466927, 1.0);
            const double v = std::fmod(0.5 + (n + 1) * 0.5698402909980532, 1.0);
            kappas.push_back(light.kappaFromDisk(concentricDisk(u, v)));
        }
    } else {
        kappas.push_back({0, 0});
    }
    if (light.alphaE == 0) {
        // The slope is the same at every p: one number.
        nodes_.push_back(float(meanGeometry(light, light.textureCenter, kappas)));
        return;
    }
    constant_ = false;
    const double pixelsPerScale = light.gelHeight * grid.scale / light.alphaE;
    spacing_ = std::clamp(int(0.01 * pixelsPerScale), 1, 16);
    columns_ = std::max(2, (window.x1 - window.x0 + spacing_ - 1) / spacing_ + 2);
    rows_ = std::max(2, (window.y1 - window.y0 + spacing_ - 1) / spacing_ + 2);
    nodes_.resize(size_t(columns_) * rows_);
    for (int b = 0; b < rows_; ++b)
        for (int a = 0; a < columns_; ++a) {
            const Point2 p = grid.canvasFromPixel(window.x0 + a * spacing_ + 0.5,
                                                  window.y0 + b * spacing_ + 0.5);
            nodes_[size_t(b) * columns_ + a] = float(meanGeometry(light, p, kappas));
        }
}

}  // namespace dlls
