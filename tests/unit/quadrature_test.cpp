#include "core/quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dlls {
namespace {

TEST(Quadrature, KronrodIsExactToDegree22AndGaussToDegree13) {
    for (int degree = 0; degree <= 22; ++degree) {
        auto f = [&](double x) { return std::pow(x, degree); };
        const auto est = GaussKronrod15::apply(f, -1.0, 1.0);
        const double exact = degree % 2 ? 0.0 : 2.0 / (degree + 1);
        EXPECT_NEAR(est.kronrod, exact, 1e-15) << "degree " << degree;
        if (degree <= 13) {
            EXPECT_NEAR(est.gauss, exact, 1e-15) << "degree " << degree;
        }
    }
    // Degree 14 is beyond the 7-point Gauss rule: the error estimate sees it.
    auto f14 = [](double x) { return std::pow(x, 14); };
    const auto est = GaussKronrod15::apply(f14, -1.0, 1.0);
    EXPECT_GT(std::abs(est.gauss - 2.0 / 15), 1e-6);
}

TEST(Quadrature, AdaptiveIntegratesSmoothFunctions) {
    auto f = [](double x) { return std::exp(-x) * std::cos(3 * x) + 2; };
    // integral of e^-x cos 3x over [0, 5] = (1 - e^-5 (cos 15 - 3 sin 15)) / 10
    const double exact = (1 - std::exp(-5.0) * (std::cos(15.0) - 3 * std::sin(15.0))) / 10 + 10;
    EXPECT_NEAR(integrateAdaptive(f, 0.0, 5.0, 1e-13), exact, 1e-12);
}

TEST(Quadrature, NarrowPeaksAreFoundWhereverTheyAre) {
    // A Lorentzian of width w at x0: integral over [a, b] = w (atan((b-x0)/w) - atan((a-x0)/w)).
    for (double width : {1e-1, 1e-4, 1e-8}) {
        for (double x0 : {0.0, 0.3137, 1.0, 1.7}) {
            auto f = [&](double x) { return 1 / (1 + (x - x0) * (x - x0) / (width * width)); };
            // atan x - atan y without cancellation when x and y share a sign.
            const double x = (1 - x0) / width, y = (0 - x0) / width;
            const double exact = width * (x * y > 0 ? std::atan((x - y) / (1 + x * y))
                                                    : std::atan(x) - std::atan(y));
            const double got = integrateAroundPeak(f, 0.0, 1.0, x0, width, 1e-13);
            EXPECT_NEAR(got / exact, 1.0, 1e-10) << "width " << width << " at " << x0;
        }
    }
}

}  // namespace
}  // namespace dlls
