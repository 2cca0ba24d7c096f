#include "light/normalization.h"

#include <algorithm>
#include <cmath>

#include "core/quadrature.h"

namespace dlls {
namespace {

constexpr double kRadialTolerance = 1e-13;
constexpr double kAngularTolerance = 1e-13;
constexpr double kSegmentAxis = 1e-4;  // slope units: the neglected width costs ~1e-8
constexpr double kSegmentMinLength = 1e-3;
constexpr double kNarrowPeak = 1e-7;  // of the segment's half-length
// Ellipses this large (slope units) are integrated about the ratio's peak instead.
constexpr double kLargeMinorAxis = 30, kLargeMajorAxis = 1e4;

// The mean of ratio(sigma) = (c / (1 + |sigma|^2))^2 over the ellipse sigma0 + [a b] x,
// |x| <= 1, in polar coordinates about sigma = 0, where the ratio peaks: along each ray its
// integral is closed form, F(rho) = (c^2 / 2) rho^2 / (1 + rho^2), between the ray's entry and
// exit, so only the angle is integrated. For ellipses much larger than the peak (where the
// disk-coordinate form chases peaks narrower than an ulp); it cancels for small ones.
double meanOverLargeEllipse(Vector2 sigma0, Vector2 axisA, Vector2 axisB, double c) {
    const double det = cross(axisA, axisB);
    // A^-1 = [ b.y -b.x ; -a.y a.x ] / det: disk coordinates of a slope offset.
    auto inverse = [&](Vector2 v) {
        return Vector2{(axisB.y * v.x - axisB.x * v.y) / det,
                       (axisA.x * v.y - axisA.y * v.x) / det};
    };
    const Vector2 q = inverse(sigma0);  // sigma = 0 sits at x = -q
    const double q2 = lengthSquared(q);
    const double half = 0.5 * c * c;
    // Along direction phi: the ray rho u meets the ellipse for rho in [lo, hi]; the integral of
    // ratio(rho) rho there, written without cancellation (hi and lo may be huge and close).
    auto alongRay = [&](double phi) {
        const Vector2 p = inverse({std::cos(phi), std::sin(phi)});
        const double p2 = lengthSquared(p), pq = dot(p, q);
        const double disc = pq * pq - p2 * (q2 - 1);
        if (!(disc > 0)) return 0.0;
        const double root = std::sqrt(disc);
        const double hi = (pq + root) / p2;
        if (!(hi > 0)) return 0.0;
        if (q2 < 1) return half * hi * hi / (1 + hi * hi);  // the origin is inside
        const double lo = (pq - root) / p2;
        return half * (2 * root / p2) * (hi + lo) / ((1 + lo * lo) * (1 + hi * hi));
    };
    double total = 0;
    if (q2 < 1) {
        const double toward = std::atan2(sigma0.y, sigma0.x);
        for (int k = 0; k < 8; ++k)
            total += integrateAdaptive(alongRay, toward + k * M_PI / 4, toward + (k + 1) * M_PI / 4,
                                       kAngularTolerance);
    } else {
        // The directions that meet the ellipse: between the tangents from the origin, whose
        // touching points in disk coordinates are t = (o +- sqrt(|o|^2 - 1) o_perp) / |o|^2.
        const Vector2 o = -q, perp{-o.y, o.x};
        const double o2 = q2, r = std::sqrt(std::max(0.0, o2 - 1));
        auto direction = [&](double sign) {
            const Vector2 t = (o + perp * (sign * r)) / o2 - o;  // origin to touching point
            const Vector2 d = axisA * t.x + axisB * t.y;
            return std::atan2(d.y, d.x);
        };
        const double center = std::atan2(sigma0.y, sigma0.x);
        auto unwrap = [&](double phi) { return center + std::remainder(phi - center, 2 * M_PI); };
        double p0 = unwrap(direction(-1)), p1 = unwrap(direction(1));
        if (p0 > p1) std::swap(p0, p1);
        const double mid = 0.5 * (p0 + p1);
        total = integrateAdaptive(alongRay, p0, mid, kAngularTolerance) +
                integrateAdaptive(alongRay, mid, p1, kAngularTolerance);
    }
    return total / (M_PI * std::abs(det));
}

}  // namespace

double meanGeometryRatioOverEllipse(Vector2 sigma0, Vector2 axisA, Vector2 axisB,
                                    double onePlusTan2) {
    auto ratio = [&](Vector2 sigma) {
        const double r = onePlusTan2 / (1 + lengthSquared(sigma));
        return r * r;
    };
    const double lenA = length(axisA), lenB = length(axisB);
    if (lenA == 0 && lenB == 0) return ratio(sigma0);
    // An axis far below the ratio's own scale (>= 1 in slope units) changes nothing a double
    // can hold: the ellipse is a segment, and the disk's area projects onto it with density
    // (2 / pi) sqrt(1 - s^2). (The 2-D path would chase an angular peak narrower than an ulp.)
    if (std::min(lenA, lenB) < kSegmentAxis && std::max(lenA, lenB) > kSegmentMinLength) {
        const Vector2 m = lenA >= lenB ? axisA : axisB;
        const double m2 = lengthSquared(m);
        const double sPeak = -dot(sigma0, m) / m2;
        const double d2 = cross(sigma0, m) * cross(sigma0, m) / m2;
        const double width = std::sqrt(1 + d2) / std::sqrt(m2);
        auto density = [](double s) {
            return M_2_PI * std::sqrt(std::max(0.0, (1 - s) * (1 + s)));
        };
        if (width < kNarrowPeak) {
            // The ratio is a peak far narrower than the density varies: its integral
            // (1 / |m|) * c^2 pi / (2 (1 + d^2)^{3/2}) times the density at the peak.
            const double c = onePlusTan2;
            return density(sPeak) * c * c * M_PI / (2 * std::pow(1 + d2, 1.5) * std::sqrt(m2));
        }
        // s = sin(theta): the density's square-root ends become smooth, cos^2 theta.
        auto f = [&](double theta) {
            const double cs = std::cos(theta);
            return M_2_PI * cs * cs * ratio(sigma0 + m * std::sin(theta));
        };
        const double thetaPeak = std::asin(std::clamp(sPeak, -1.0, 1.0));
        const double thetaWidth =
            std::min(width / std::max(std::cos(thetaPeak), 1e-300), std::sqrt(2 * width));
        return integrateAroundPeak(f, -M_PI_2, M_PI_2, thetaPeak, thetaWidth, kRadialTolerance);
    }
    if (std::min(lenA, lenB) > kLargeMinorAxis || std::max(lenA, lenB) > kLargeMajorAxis)
        return meanOverLargeEllipse(sigma0, axisA, axisB, onePlusTan2);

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
    const double angularWidth = distance > 0 ? std::clamp(aspect / distance, 1e-9, M_PI) : M_PI;

    const double integral = integrateAroundPeak(radial, tPeak - M_PI, tPeak + M_PI, tPeak,
                                                angularWidth, kAngularTolerance);
    return integral / M_PI;
}

}  // namespace dlls
