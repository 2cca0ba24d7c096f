// geometry_field.h: the smooth geometric factor of the unshadowed irradiance,
//
//   Gbar(p) = mean over the blur ellipse of (cos(theta(p, kappa)) / alpha_s)^4,
//
// so that E0(p) = I_c N Gbar(p) F0(p) (render/gel_filter.h). The product is exact for a
// uniform gel; otherwise it drops the covariance of gel and geometry across one kernel
// footprint, a second-order term in k / z_g. For a distant emitter (alpha_e = 0) the slope
// does not depend on p and Gbar is one number; otherwise it varies on the scale z_g / alpha_e
// and is interpolated bilinearly from a lattice fine enough for ~1e-4 relative error.
#pragma once

#include <vector>

#include "core/parallel.h"
#include "light/light.h"
#include "scene/scene.h"

namespace dlls {

class GeometryField {
public:
    GeometryField(const Light &light, const PixelGrid &grid, const TileWindow &window);

    // At the centre of pixel (i, j).
    float value(int i, int j) const {
        if (constant_) return nodes_[0];
        const double x = double(i - window_.x0) / spacing_, y = double(j - window_.y0) / spacing_;
        const int a = std::min(int(x), columns_ - 2), b = std::min(int(y), rows_ - 2);
        const float fx = float(x - a), fy = float(y - b);
        const float *n0 = &nodes_[size_t(b) * columns_ + a], *n1 = n0 + columns_;
        const float top = n0[0] + (n0[1] - n0[0]) * fx, bottom = n1[0] + (n1[1] - n1[0]) * fx;
        return top + (bottom - top) * fy;
    }
    int spacing() const { return spacing_; }

private:
    TileWindow window_;
    bool constant_ = true;
    int spacing_ = 1, columns_ = 1, rows_ = 1;
    std::vector<float> nodes_;
};

}  // namespace dlls
