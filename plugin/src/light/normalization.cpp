#include "light/normalization.h"

#include <algorithm>
#include <cmath>

#include "core/quadrature.h"

namespace dlls {
namespace {

constexpr double kRadialTolerance = 1e-13;
constexpr double kAngularTolerance = 1e-13;

}  // namespace

double meanGeometryRatioOverEllipse(Vector2 sigma0, Vector2 axisA, Vector2 axisB,
                                    double onePlusTan2) {
    auto ratio = [&](Vector2 sigma) {
        const double r = onePlusTan2 / (1 + lengthSquared(sigma));
        return r * r;
    };
    const double lenA = length(axisA), lenB = length(axisB);
    if (lenA == 0 && lenB == 0) return ratio(sigma0);

    // Radial integral along direction m = a cos t + b sin t: the integrand r * ratio peaks
    // where the line passes closest to sigma = 0, with a width of sqrt(1 + d^2) / |m|.
    auto radial = [&](double t) {
        const Vector2 m = axisA * std::cos(t) + axisB * std::sin(t);
        const double m2 = lengthSquared(m);
        if (m2 == 0) return 0.5 * ratio(sigma0);
        const double rPeak = -dot(sigma0, m) / m2;
        const double dPeak = std::abs(cross(sigma0, m)) / std::sqrt(m2);
        const double width = std::sqrt(1 + dPeak * dPeak) / std::sqrt(m2);
        auto f = [&](double r) { return r * ratio(sigma0 + m * r); };
        return integrateAroundPeak(f, 0.0, 1.0, rPeak, width, kRadialTolerance);
    };

    // Angular peak: the direction (in disk coordinates) toward the preimage of sigma = 0.
    const Vector2 w = -sigma0;
    const double det = cross(axisA, axisB);
    double tPeak;
    if (std::abs(det) > 1e-12 * lenA * lenB && lenB > 0) {
        tPeak = std::atan2(cross(axisA, w) / det, cross(w, axisB) / det);
    } else {  // a segment: the peak is toward whichever end faces sigma = 0
        const Vector2 axis = lenA >= lenB ? axisA : axisB;
        tPeak = dot(w, axis) >= 0 ? 0.0 : M_PI;
        if (lenA < lenB) tPeak += 0.5 * M_PI;
    }
    const double distance = length(sigma0);
    const double aspect = std::min(lenA, lenB) / std::max(lenA, lenB);
    const double angularWidth =
        distance > 0 ? std::clamp(aspect / distance, 1e-9, M_PI) : M_PI;

    const double integral = integrateAroundPeak(radial, tPeak - M_PI, tPeak + M_PI, tPeak,
                                                angularWidth, kAngularTolerance);
    return integral / M_PI;
}

}  // namespace dlls
