// normalization.h: the exact unshadowed irradiance at the texture centre.
//
// Under the paper's L_e, E(c_t) / I_c is the mean over the blur kernel of the geometry ratio
// (cos(theta) / alpha_s)^4 at p = c_t. The ratio peaks where the ray is vertical (sigma = 0),
// which can sit anywhere in (or outside) the slope ellipse; the mean is integrated in polar
// coordinates about the ellipse centre with adaptive Gauss-Kronrod rules split around that
// peak, which converges to ~1e-13 relative for every ellipse from a point to k >> z_g.
#pragma once

#include "core/geometry.h"

namespace dlls {

// Mean of ((1 + tau^2) / (1 + |sigma|^2))^2 over the ellipse sigma0 + a cos(t) r + b sin(t) r,
// r in [0, 1], uniform in area. a and b may be zero (a segment or a point).
double meanGeometryRatioOverEllipse(Vector2 sigma0, Vector2 axisA, Vector2 axisB,
                                    double onePlusTan2);

}  // namespace dlls
