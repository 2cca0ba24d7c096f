// affine.h: a 2-D affine map (SVG/Cairo coefficient order), for the host's view transform.
#pragma once

#include <cmath>

#include "core/error.h"
#include "core/geometry.h"

namespace dlls {

struct Affine {
    double xx = 1, yx = 0, xy = 0, yy = 1, x0 = 0, y0 = 0;

    Point2 apply(Point2 p) const { return {xx * p.x + xy * p.y + x0, yx * p.x + yy * p.y + y0}; }
    Vector2 applyVector(Vector2 v) const { return {xx * v.x + xy * v.y, yx * v.x + yy * v.y}; }
    double determinant() const { return xx * yy - xy * yx; }
    // Screen pixels per canvas unit (the geometric mean of the axis scales).
    double scale() const { return std::sqrt(std::abs(determinant())); }

    // Throws Error(InvalidArgument) unless finite and invertible.
    Affine inverse() const {
        const double d = determinant();
        if (!(std::isfinite(d) && std::isfinite(x0) && std::isfinite(y0)) || d == 0 ||
            !std::isfinite(1 / d))
            throw Error(ErrorCode::InvalidArgument,
                        "screen_from_canvas must be a finite, invertible affine map");
        const double ixx = yy / d, ixy = -xy / d, iyx = -yx / d, iyy = xx / d;
        return {ixx, iyx, ixy, iyy, -(ixx * x0 + ixy * y0), -(iyx * x0 + iyy * y0)};
    }
};

}  // namespace dlls
