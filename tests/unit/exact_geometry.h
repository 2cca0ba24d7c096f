// exact_geometry.h: exact shadows of analytic prisms, sharing no code with the renderer's
// occluders or light (the formulas are docs/design.md's ("The maths"), written out again here).
//
// For one emitter point the rays from the canvas are either parallel (sun) or converge on one
// canvas point (lamp); the shadow of a convex prism is then the convex hull of its outline's
// images at its bottom and top heights, and a pixel's shadowed fraction is that polygon's area
// inside the pixel, clipped exactly. Over the emitter a product rule (area-uniform radius x
// angle) integrates the blur ellipse.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace dlls::exact {

struct Vec {
    double x = 0, y = 0;
};
inline Vec operator+(Vec a, Vec b) {
    return {a.x + b.x, a.y + b.y};
}
inline Vec operator-(Vec a, Vec b) {
    return {a.x - b.x, a.y - b.y};
}
inline Vec operator*(Vec a, double s) {
    return {a.x * s, a.y * s};
}
inline double crossZ(Vec a, Vec b) {
    return a.x * b.y - a.y * b.x;
}
using Polygon = std::vector<Vec>;  // convex, counter-clockwise (in x right, y down: clockwise)

inline double area(const Polygon &p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) a += crossZ(p[i], p[(i + 1) % p.size()]);
    return 0.5 * a;
}

// Andrew's monotone chain: the convex hull, positive orientation.
inline Polygon convexHull(Polygon points) {
    std::sort(points.begin(), points.end(),
              [](Vec a, Vec b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    if (points.size() < 3) return points;
    Polygon hull(2 * points.size());
    size_t k = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && crossZ(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
        hull[k++] = points[i];
    }
    for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && crossZ(hull[k - 1] - hull[k - 2], points[i - 1] - hull[k - 2]) <= 0) --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k - 1);
    return hull;
}

// Sutherland-Hodgman: `subject` inside the positively oriented convex `clip`.
inline Polygon clipConvex(Polygon subject, const Polygon &clip) {
    for (size_t e = 0; e < clip.size() && !subject.empty(); ++e) {
        const Vec a = clip[e], b = clip[(e + 1) % clip.size()];
        Polygon out;
        for (size_t i = 0; i < subject.size(); ++i) {
            const Vec p = subject[i], q = subject[(i + 1) % subject.size()];
            const double dp = crossZ(b - a, p - a), dq = crossZ(b - a, q - a);
            if (dp >= 0) out.push_back(p);
            if ((dp >= 0) != (dq >= 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
        }
        subject = std::move(out);
    }
    return subject;
}

inline Polygon pixelSquare(int i, int j) {
    return {{double(i), double(j)}, {i + 1.0, double(j)}, {i + 1.0, j + 1.0}, {double(i), j + 1.0}};
}

// Outlines (positively oriented).
inline Polygon rotatedRect(double cx, double cy, double w, double h, double degrees) {
    const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
    Polygon p;
    for (const Vec v :
         {Vec{-w / 2, -h / 2}, Vec{w / 2, -h / 2}, Vec{w / 2, h / 2}, Vec{-w / 2, h / 2}})
        p.push_back({cx + c * v.x - s * v.y, cy + s * v.x + c * v.y});
    return p;
}
inline Polygon ellipse(double cx, double cy, double rx, double ry, double degrees, int n = 360) {
    const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
    // Vertices on a slightly larger ellipse so the polygon's area equals the ellipse's.
    const double grow = std::sqrt(2 * M_PI / (n * std::sin(2 * M_PI / n)));
    Polygon p;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * M_PI * k / n;
        const Vec v{rx * grow * std::cos(t), ry * grow * std::sin(t)};
        p.push_back({cx + c * v.x - s * v.y, cy + s * v.x + c * v.y});
    }
    return p;
}

// The fraction of each pixel of row band [j, j + 1] inside convex `poly`, for pixels
// [0, width): out[i]. Pixels whose column lies between the polygon's left and right
// boundaries over the whole band are inside (the left boundary is convex in y, so its
// maximum over the band is at an end; likewise the right's minimum), those beyond its extent
// in the band are outside, and only the few in between are clipped.
inline void rowFractions(const Polygon &poly, int j, int width, double *out) {
    std::fill(out, out + width, 0.0);
    auto span = [&](double y, double &left, double &right) {  // the polygon on line y
        left = 1e300, right = -1e300;
        for (size_t k = 0; k < poly.size(); ++k) {
            const Vec a = poly[k], b = poly[(k + 1) % poly.size()];
            if ((a.y <= y && b.y >= y) || (b.y <= y && a.y >= y)) {
                const double x = a.y == b.y ? a.x : a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y);
                const double x2 = a.y == b.y ? b.x : x;
                left = std::min({left, x, x2});
                right = std::max({right, x, x2});
            }
        }
    };
    double l0, r0, l1, r1;
    span(j, l0, r0);
    span(j + 1.0, l1, r1);
    double outerL = std::min(l0, l1), outerR = std::max(r0, r1);
    for (const Vec v : poly)
        if (v.y > j && v.y < j + 1) outerL = std::min(outerL, v.x), outerR = std::max(outerR, v.x);
    if (!(outerL < outerR)) return;
    const double innerL = std::max(l0, l1), innerR = std::min(r0, r1);
    const int i0 = int(std::clamp(std::floor(outerL), 0.0, double(width))),
              i1 = int(std::clamp(std::ceil(outerR), 0.0, double(width)));
    for (int i = i0; i < i1; ++i) {
        if (i >= innerL && i + 1 <= innerR && l0 <= r0 && l1 <= r1)
            out[i] = 1;
        else
            out[i] = std::clamp(area(clipConvex(pixelSquare(i, j), poly)), 0.0, 1.0);
    }
}

// A prism: convex pieces (their union is the shape) occupying z in [bottom, top].
struct Prism {
    std::vector<Polygon> pieces;
    double bottom = 0, top = 0;
};

// The light of docs/design.md ("The maths") for a white gel whose rectangle holds every ray.
struct ExactLight {
    Vec shadowDir{1, 1};
    double alphaS = 0.8, blurA = 0, blurB = 0, blurDegrees = 0, alphaE = 0, gelHeight = 100;
    Vec textureCenter{0, 0};
};

// Irradiance (white gel, I_c = 1, exact normalization) of every pixel of a width x height
// grid at one pixel per unit, row-major.
inline std::vector<double> exactIrradiance(const ExactLight &l, const std::vector<Prism> &prisms,
                                           int width, int height, int radii = 16, int angles = 32) {
    const double len = std::hypot(l.shadowDir.x, l.shadowDir.y);
    const Vec s{l.shadowDir.x / len, l.shadowDir.y / len};
    const double tau = std::sqrt((1 - l.alphaS) * (1 + l.alphaS)) / l.alphaS;
    const bool blur = l.blurA > 0 || l.blurB > 0;
    const int nr = blur ? radii : 1, na = blur ? angles : 1;
    const double cphi = std::cos(l.blurDegrees * M_PI / 180),
                 sphi = std::sin(l.blurDegrees * M_PI / 180);
    const double a = l.alphaE / l.gelHeight;
    auto geometry = [&](Vec sigma) {
        const double r = (1 + tau * tau) / (1 + sigma.x * sigma.x + sigma.y * sigma.y);
        return r * r;
    };
    std::vector<double> e(size_t(width) * height, 0.0);
    double centreSum = 0;
    std::vector<double> shadowed(e.size());
    for (int ri = 0; ri < nr; ++ri)
        for (int ai = 0; ai < na; ++ai) {
            const double rho = blur ? std::sqrt((ri + 0.5) / nr) : 0,
                         t = 2 * M_PI * (ai + 0.5) / na;
            const Vec local{l.blurA * rho * std::cos(t), l.blurB * rho * std::sin(t)};
            const Vec kappa{cphi * local.x - sphi * local.y, sphi * local.x + cphi * local.y};
            // sigma(p) = w - a p
            const Vec w = s * (-tau) +
                          (l.textureCenter * l.alphaE + kappa * (1 - l.alphaE)) * (1 / l.gelHeight);
            centreSum += geometry(w - l.textureCenter * a);
            std::fill(shadowed.begin(), shadowed.end(), 0.0);
            for (const Prism &prism : prisms) {
                // The receiver points whose ray meets height z at outline point v.
                auto image = [&](Vec v, double z) {
                    if (a == 0) return v - w * z;
                    const Vec c = w * (1 / a);
                    return c + (v - c) * (1 / (1 - z * a));
                };
                std::vector<Polygon> shadows;
                for (const Polygon &piece : prism.pieces) {
                    Polygon points;
                    for (const Vec v : piece)
                        for (const double z : {prism.bottom, prism.top})
                            points.push_back(image(v, z));
                    shadows.push_back(convexHull(points));
                }
                double y0 = 1e300, y1 = -1e300;
                for (const Polygon &sh : shadows)
                    for (const Vec v : sh) y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
                // (Clamped in double: with no shadow, y0 and y1 stay +-1e300.)
                const int j0 = int(std::clamp(std::floor(y0), 0.0, double(height))),
                          j1 = int(std::clamp(std::ceil(y1), 0.0, double(height)));
                std::vector<double> f0(width), f1(width);
                for (int j = j0; j < j1; ++j) {
                    rowFractions(shadows[0], j, width, f0.data());
                    if (shadows.size() == 2) rowFractions(shadows[1], j, width, f1.data());
                    for (int i = 0; i < width; ++i) {
                        // Inclusion-exclusion over the (at most two) pieces.
                        double f = f0[i];
                        if (shadows.size() == 2 && f1[i] > 0) {
                            const double both =
                                f0[i] == 0   ? 0
                                : f0[i] == 1 ? f1[i]
                                : f1[i] == 1
                                    ? f0[i]
                                    : area(clipConvex(clipConvex(pixelSquare(i, j), shadows[0]),
                                                      shadows[1]));
                            f += f1[i] - both;
                        }
                        double &v = shadowed[size_t(j) * width + i];
                        v = 1 - (1 - v) * (1 - std::clamp(f, 0.0, 1.0));  // disjoint prisms
                    }
                }
            }
            for (int j = 0; j < height; ++j)
                for (int i = 0; i < width; ++i) {
                    const Vec p{i + 0.5, j + 0.5};
                    const size_t k = size_t(j) * width + i;
                    e[k] += geometry(w - p * a) * (1 - shadowed[k]);
                }
        }
    const double n = double(nr) * na / centreSum;  // exact normalization at the centre
    for (double &v : e) v *= n / (double(nr) * na);
    return e;
}

}  // namespace dlls::exact
