// sampler.h: per-pixel low-discrepancy samples that do not depend on tiling or threads.
//
// Samples are the R_d Kronecker sequence (Roberts 2018: additive recurrence with the
// generalized golden ratio, dimension 2 for pixel area only and 4 for pixel area x emitter),
// toroidally shifted per pixel by a hash of (pixel, seed). Every pixel's estimate is a pure
// function of its global pixel coordinates and the seed.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/geometry.h"

namespace dlls {

inline uint64_t splitMix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

inline double unitFromBits(uint64_t bits) { return double(bits >> 11) * 0x1.0p-53; }

class PixelSampler {
public:
    // dimensions: 2 (pixel area) or 4 (pixel area x blur ellipse).
    PixelSampler(int64_t i, int64_t j, uint64_t seed, int dimensions) : dims_(dimensions) {
        uint64_t h = splitMix64(seed ^ splitMix64(uint64_t(i) * 0x9E3779B1ull ^ splitMix64(uint64_t(j))));
        for (int d = 0; d < 4; ++d) {
            h = splitMix64(h);
            shift_[d] = unitFromBits(h);
        }
    }
    // The n-th sample's coordinate in dimension d, in [0, 1).
    double get(int n, int d) const {
        const double v = shift_[d] + double(n + 1) * step(d);
        return v - std::floor(v);
    }

private:
    double step(int d) const {
        // 1 / g^(d+1), g the unique positive root of x^(k+1) = x + 1 for k dimensions.
        static constexpr double g2 = 1.32471795724474602596, g4 = 1.16730397826141868425;
        static const double a2[2] = {1 / g2, 1 / (g2 * g2)};
        static const double a4[4] = {1 / g4, 1 / (g4 * g4), 1 / (g4 * g4 * g4),
                                     1 / (g4 * g4 * g4 * g4)};
        return dims_ == 2 ? a2[d & 1] : a4[d];
    }
    int dims_;
    double shift_[4];
};

// Shirley-Chiu concentric map: uniform on the square -> uniform on the unit disk, area
// preserving and low-distortion (keeps the stratification of the sequence).
inline Vector2 concentricDisk(double u, double v) {
    const double a = 2 * u - 1, b = 2 * v - 1;
    if (a == 0 && b == 0) return {0, 0};
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = (M_PI / 4) * (b / a);
    } else {
        r = b;
        phi = (M_PI / 2) - (M_PI / 4) * (a / b);
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

}  // namespace dlls
