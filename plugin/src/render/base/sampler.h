// sampler.h: per-pixel low-discrepancy samples that do not depend on tiling or threads.
//
// Each pixel draws 4-D samples (pixel area x emitter square) from the first four Sobol
// dimensions with hash-based nested uniform (Owen) scrambling (Burley, "Practical hash-based
// Owen scrambling", JCGT 2020): every pixel has its own scramble of each coordinate and its own
// shuffle of the sample index, so neighbouring pixels' errors are independent. Scrambling keeps
// the nets: an aligned run of 2^k samples is stratified in all four dimensions jointly, which a
// penumbra needs, because the shadow edge and the gel's edges move with the pixel position as
// well as with the emitter point. Measured on the poster's penumbra (256 spp, against 16384):
// 0.73 % relative RMSE, against 1.46 % for padded 2-D pairs and 2.4 % for the toroidally shifted
// R_4 lattice used before (which stalled: 2.2 % at 1024). Each pixel's sequence extends:
// sample n never depends on how many are taken, so progressive batches continue it.
#pragma once

#include <array>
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

namespace sobol {

inline uint32_t reverseBits(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0F0F0F0Fu) | ((x & 0x0F0F0F0Fu) << 4);
    return __builtin_bswap32(x);
}

// A permutation of 32-bit words in which output bit k depends only on input bits <= k (the
// Laine-Karras form, with the multipliers of Vegdahl's improved hash).
inline uint32_t lowToHighPermutation(uint32_t x, uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

// Nested uniform scrambling of x as a binary fraction: bit k flips as a hash of the bits above.
inline uint32_t owenScramble(uint32_t x, uint32_t seed) {
    return reverseBits(lowToHighPermutation(reverseBits(x), seed));
}

// Sobol dimensions 1-3 (Joe & Kuo's primitive polynomials x + 1, x^2 + x + 1, x^3 + x + 1 and
// initial numbers 1; 1 3; 1 3 1), each as four byte tables of XORed direction numbers.
struct DirectionTables {
    std::array<std::array<std::array<uint32_t, 256>, 4>, 3> byByte{};
    constexpr DirectionTables() {
        struct Polynomial {
            int degree;
            uint32_t inner;  // coefficients a_1 .. a_{s-1}, a_1 the highest bit
            uint32_t m[3];
        };
        constexpr Polynomial polynomials[3] = {
            {1, 0, {1, 0, 0}}, {2, 1, {1, 3, 0}}, {3, 1, {1, 3, 1}}};
        for (int d = 0; d < 3; ++d) {
            const Polynomial &p = polynomials[d];
            uint32_t m[33] = {};
            for (int k = 1; k <= p.degree; ++k) m[k] = p.m[k - 1];
            for (int k = p.degree + 1; k <= 32; ++k) {
                uint32_t v = m[k - p.degree] ^ (m[k - p.degree] << p.degree);
                for (int i = 1; i < p.degree; ++i)
                    if ((p.inner >> (p.degree - 1 - i)) & 1u) v ^= m[k - i] << i;
                m[k] = v;
            }
            uint32_t direction[32] = {};
            for (int k = 1; k <= 32; ++k) direction[k - 1] = m[k] << (32 - k);
            for (int b = 0; b < 4; ++b)
                for (int v = 0; v < 256; ++v) {
                    uint32_t x = 0;
                    for (int k = 0; k < 8; ++k)
                        if (v & (1 << k)) x ^= direction[8 * b + k];
                    byByte[size_t(d)][size_t(b)][size_t(v)] = x;
                }
        }
    }
};
inline constexpr DirectionTables kDirections{};

// Sobol dimension d in 1..3 of the index.
inline uint32_t dimension(int d, uint32_t index) {
    const auto &t = kDirections.byByte[size_t(d - 1)];
    return t[0][index & 255] ^ t[1][(index >> 8) & 255] ^ t[2][(index >> 16) & 255] ^
           t[3][index >> 24];
}

inline double unitFromWord(uint32_t x) {
    return double(x) * 0x1.0p-32;
}

}  // namespace sobol

class PixelSampler {
  public:
    PixelSampler(int64_t i, int64_t j, uint64_t seed) {
        uint64_t h =
            splitMix64(seed ^ splitMix64(uint64_t(i) * 0x9E3779B1ull ^ splitMix64(uint64_t(j))));
        for (int k = 0; k < 5; k += 2) {
            h = splitMix64(h);
            seeds_[size_t(k)] = uint32_t(h);
            if (k + 1 < 5) seeds_[size_t(k + 1)] = uint32_t(h >> 32);
        }
    }
    // Sample n: pixel-area offset in s[0], s[1] and emitter-square point in s[2], s[3], in [0, 1).
    // (Dimension 0 is the bit-reversed index: scrambling it takes one reversal, not three.)
    std::array<double, 4> get(int n) const {
        std::array<double, 4> s;
        const uint32_t index = sobol::owenScramble(uint32_t(n), seeds_[0]);
        s[0] =
            sobol::unitFromWord(sobol::reverseBits(sobol::lowToHighPermutation(index, seeds_[1])));
        for (int d = 1; d < 4; ++d)
            s[size_t(d)] = sobol::unitFromWord(
                sobol::owenScramble(sobol::dimension(d, index), seeds_[size_t(d + 1)]));
        return s;
    }

    // Samples n0 .. n0 + count - 1 as columns: u[d][k] is dimension d of sample n0 + k.
    template <int kSize>
    void get(int n0, int count, double (&u)[4][kSize]) const {
        for (int k = 0; k < count; ++k) {
            const std::array<double, 4> s = get(n0 + k);
            for (int d = 0; d < 4; ++d) u[d][k] = s[size_t(d)];
        }
    }

  private:
    std::array<uint32_t, 5> seeds_;  // the index shuffle, then one scramble per dimension
};

// cos and sin of x for |x| <= pi/4 by their Taylor series to x^16 and x^17 (within 2e-16 of
// libm, whose sincos was a tenth of a penumbra sample's cost).
inline void cosSinQuarter(double x, double &c, double &s) {
    const double x2 = x * x;
    c = 1 +
        x2 * (-1.0 / 2 +
              x2 * (1.0 / 24 +
                    x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
                                             x2 * (-1.0 / 3628800 +
                                                   x2 * (1.0 / 479001600 +
                                                         x2 * (-1.0 / 87178291200.0 +
                                                               x2 * (1.0 / 20922789888000.0))))))));
    s = x * (1 + x2 * (-1.0 / 6 +
                       x2 * (1.0 / 120 +
                             x2 * (-1.0 / 5040 +
                                   x2 * (1.0 / 362880 +
                                         x2 * (-1.0 / 39916800 +
                                               x2 * (1.0 / 6227020800.0 +
                                                     x2 * (-1.0 / 1307674368000.0 +
                                                           x2 * (1.0 / 355687428096000.0)))))))));
}

// Shirley-Chiu concentric map: uniform on the square -> uniform on the unit disk, area
// preserving and low-distortion (keeps the stratification of the sequence). Written without
// branches, so a loop over samples vectorizes: with m the coordinate of larger magnitude and
// r = (other / m), the point is m (cos phi, sin phi) or m (sin phi, cos phi) for phi = pi/4 r.
inline Vector2 concentricDisk(double u, double v) {
    const double a = 2 * u - 1, b = 2 * v - 1;
    const bool aMajor = std::abs(a) > std::abs(b);
    const double major = aMajor ? a : b, minor = aMajor ? b : a;
    const double ratio = minor / (major + double(major == 0));  // the centre maps to itself
    double c, s;
    cosSinQuarter((M_PI / 4) * ratio, c, s);
    const double along = major * c, across = major * s;
    return {aMajor ? along : across, aMajor ? across : along};
}

}  // namespace dlls
