// geometry_field.h: the smooth geometric factor of the unshadowed irradiance and its linear
// variation across the blur kernel,
//
//   G(p, d) = (cos(theta(p, kappa)) / alpha_s)^4 ~ Gbar(p) + g(p) . d,  d = kappa in pixels,
//
// a least-squares fit over the kernel, so that
//
//   E0(p) = I_c N [ Gbar(p) F0(p) + g(p) . M(p) ]   (F0 and moments M:
//   render/unshadowed/gel_filter.h)
//
// is exact for a uniform gel and carries the first-order covariance of gel and geometry
// across the kernel (which matters where the rectangle's edge or a gel gradient cuts a wide
// kernel under an oblique light); what remains is second order in k / z_g. For a distant
// emitter (alpha_e = 0) the slope does not depend on p and the terms are constants;
// otherwise they vary on the scale z_g / alpha_e and are interpolated from a lattice.
#pragma once

#include <algorithm>
#include <vector>

#include "core/parallel.h"
#include "light/light.h"
#include "scene/scene.h"

namespace dlls {

struct GeometryTerms {
    float mean = 1, gx = 0, gy = 0;  // Gbar and g per pixel of kernel offset
};

class GeometryField {
  public:
    // (The lattice's nodes are fitted on `threads` threads; the field does not depend on it.)
    GeometryField(const Light &light, const PixelGrid &grid, const TileWindow &window,
                  int threads = 1);

    // At the centre of pixel (i, j).
    GeometryTerms value(int i, int j) const { return at(i, j); }
    // At a point in pixel-index units (pixel i's centre is x = i), clamped to the window.
    // Nodes sit at multiples of a power-of-two spacing in absolute pixel indices, so a point
    // reads the same nodes and weights, bit for bit, whatever window the field was built for.
    GeometryTerms at(double px, double py) const {
        if (constant_) return nodes_[0];
        const double x = std::clamp((px - originX_) / spacing_, 0.0, columns_ - 1.0);
        const double y = std::clamp((py - originY_) / spacing_, 0.0, rows_ - 1.0);
        const int a = std::min(int(x), columns_ - 2), b = std::min(int(y), rows_ - 2);
        const float fx = float(x - a), fy = float(y - b);
        const GeometryTerms *n0 = &nodes_[size_t(b) * columns_ + a], *n1 = n0 + columns_;
        auto lerp = [&](float GeometryTerms::*m) {
            const float top = n0[0].*m + (n0[1].*m - n0[0].*m) * fx;
            const float bottom = n1[0].*m + (n1[1].*m - n1[0].*m) * fx;
            return top + (bottom - top) * fy;
        };
        return {lerp(&GeometryTerms::mean), lerp(&GeometryTerms::gx), lerp(&GeometryTerms::gy)};
    }
    bool constant() const { return constant_; }
    // At any point (pixel-index units), evaluated rather than interpolated: for the cells of a
    // filter grid coarser than kLatticeMarginFactor, whose centres lie beyond the lattice.
    GeometryTerms exactAt(double px, double py) const;
    // The lattice reaches this many coarse cells of up to this factor beyond the window.
    static constexpr int kLatticeMarginFactor = 16;

  private:
    Light light_;
    PixelGrid grid_;
    std::vector<Vector2> kappas_;
    std::vector<double> weights_;
    int originX_ = 0, originY_ = 0;  // the pixel of node (0, 0)
    bool constant_ = true;
    int spacing_ = 1, columns_ = 1, rows_ = 1;
    std::vector<GeometryTerms> nodes_;
};

}  // namespace dlls
