// The per-pixel sampler: Owen-scrambled Sobol keeps its stratification, is a pure function of
// (pixel, seed, n), and converges faster than Monte Carlo on edges (what a penumbra is).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <vector>

#include "render/base/sampler.h"

namespace dlls {
namespace {

TEST(SobolSampler, UnscrambledDimensionsAreTheSobolSequence) {
    // The first points of Sobol dimensions 1-4 (Joe & Kuo), in index order.
    const double expected[8][4] = {{0, 0, 0, 0},
                                   {0.5, 0.5, 0.5, 0.5},
                                   {0.25, 0.75, 0.75, 0.75},
                                   {0.75, 0.25, 0.25, 0.25},
                                   {0.125, 0.625, 0.375, 0.125},
                                   {0.625, 0.125, 0.875, 0.625},
                                   {0.375, 0.375, 0.625, 0.875},
                                   {0.875, 0.875, 0.125, 0.375}};
    for (uint32_t i = 0; i < 8; ++i) {
        EXPECT_EQ(sobol::unitFromWord(sobol::reverseBits(i)), expected[i][0]);
        for (int d = 1; d < 4; ++d)
            EXPECT_EQ(sobol::unitFromWord(sobol::dimension(d, i)), expected[i][d]) << i << ' ' << d;
    }
}

TEST(SobolSampler, ScrambledPrefixesStayStratified) {
    // Scrambling and shuffling map aligned blocks to aligned blocks: the first 2^k samples of
    // any pixel have one point in each of the 2^k intervals of every dimension, and in each
    // 2^a x 2^(k-a) cell of the pixel-area pair (Sobol's first two dimensions are a (0, 2)-
    // sequence).
    for (const auto &[i, j, seed] : {std::tuple{0, 0, 0ull}, {17, -4, 3ull}, {1919, 1079, 7ull}}) {
        const PixelSampler sampler(i, j, seed);
        for (int k : {4, 8, 10}) {
            const int n = 1 << k;
            std::vector<std::array<double, 4>> s;
            for (int m = 0; m < n; ++m) s.push_back(sampler.get(m));
            for (int d = 0; d < 4; ++d) {
                std::set<int> cells;
                for (const auto &p : s) {
                    ASSERT_GE(p[size_t(d)], 0.0);
                    ASSERT_LT(p[size_t(d)], 1.0);
                    cells.insert(int(p[size_t(d)] * n));
                }
                EXPECT_EQ(int(cells.size()), n) << "dimension " << d << ", 2^" << k;
            }
            for (int a = 0; a <= k; ++a) {
                std::set<std::pair<int, int>> cells;
                for (const auto &p : s)
                    cells.insert({int(p[0] * (1 << a)), int(p[1] * (1 << (k - a)))});
                EXPECT_EQ(int(cells.size()), n) << "2^" << a << " x 2^" << k - a;
            }
        }
    }
}

TEST(SobolSampler, PureFunctionOfPixelSeedAndIndex) {
    const PixelSampler a(12, 34, 5), b(12, 34, 5), otherPixel(13, 34, 5), otherSeed(12, 34, 6);
    for (int n : {0, 1, 77, 4095}) {
        EXPECT_EQ(a.get(n), b.get(n));
        EXPECT_NE(a.get(n), otherPixel.get(n));
        EXPECT_NE(a.get(n), otherSeed.get(n));
    }
}

// RMS error over many pixels of the N-sample estimate of an integral whose value is 1/2.
double rmsError(int samples, const std::function<bool(const std::array<double, 4> &)> &inside) {
    double squares = 0;
    const int pixels = 2048;
    for (int p = 0; p < pixels; ++p) {
        const PixelSampler sampler(p % 64, p / 64, 11);
        int hits = 0;
        for (int n = 0; n < samples; ++n) hits += inside(sampler.get(n));
        const double e = double(hits) / samples - 0.5;
        squares += e * e;
    }
    return std::sqrt(squares / pixels);
}

TEST(SobolSampler, EdgesConvergeFasterThanMonteCarlo) {
    // A half-space cut in the emitter pair (a hard edge across the emitter) and one tilted
    // through all four dimensions (the edge also moves with the pixel position); both have the
    // value 1/2 by symmetry. Monte Carlo's error falls 8x from 16 to 1024 samples (7.8x
    // measured); scrambled nets fall like N^-3/4 on a 2-D edge (22.6x; 18.7x measured) and
    // N^-5/8 on a 4-D one (13.5x; 12.2x measured).
    const auto emitterEdge = [](const std::array<double, 4> &s) {
        return s[2] + 0.7 * s[3] > 0.85;
    };
    const auto coupledEdge = [](const std::array<double, 4> &s) {
        return 0.3 * s[0] + 0.2 * s[1] + s[2] + 0.6 * s[3] > 1.05;
    };
    const double emitterFall = rmsError(16, emitterEdge) / rmsError(1024, emitterEdge);
    const double coupledFall = rmsError(16, coupledEdge) / rmsError(1024, coupledEdge);
    EXPECT_GT(emitterFall, 14.0);
    EXPECT_GT(coupledFall, 10.0);
}

}  // namespace
}  // namespace dlls
