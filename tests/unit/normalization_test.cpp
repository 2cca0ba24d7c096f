// The exact centre irradiance against closed forms, brute-force quadrature and the contour
// (Stokes) form, and its limits.
#include "light/normalization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "light/light.h"

namespace dlls {
namespace {

// Midpoint rule in polar coordinates of the unit disk: O(h^2), no adaptivity, no peaks.
double bruteForceMean(const Light &l, int n) {
    const double scale = l.oneMinusAlphaE / l.gelHeight;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double r = (i + 0.5) / n;
        for (int j = 0; j < n; ++j) {
            const double t = 2 * M_PI * (j + 0.5) / n;
            const Vector2 kappa = l.kappaFromDisk({r * std::cos(t), r * std::sin(t)});
            sum += r * l.geometryRatio(l.centerSlope + kappa * scale);
        }
    }
    return sum * (1.0 / n) * (2 * M_PI / n) / M_PI;
}

// Stokes: integral over R of (1 + |s|^2)^-2 dA = 1/2 contour integral of (s x ds) / (1 + |s|^2).
// Trapezoid rule on the periodic boundary converges geometrically for moderate ellipses.
double contourMean(const Light &l, int n) {
    const double scale = l.oneMinusAlphaE / l.gelHeight;
    const Vector2 a = l.kernelAxisA * scale, b = l.kernelAxisB * scale;
    double sum = 0;
    for (int j = 0; j < n; ++j) {
        const double t = 2 * M_PI * j / n;
        const Vector2 s = l.centerSlope + a * std::cos(t) + b * std::sin(t);
        const Vector2 ds = a * -std::sin(t) + b * std::cos(t);
        sum += cross(s, ds) / (1 + lengthSquared(s));
    }
    const double integral = 0.5 * sum * (2 * M_PI / n);
    const double area = M_PI * std::abs(cross(a, b));
    return integral / area * l.onePlusTan2 * l.onePlusTan2;
}

Light lightWith(double alphaS, double ka, double kb, double angle, double alphaE, double zg,
                Vector2 dir = {1, 1}) {
    LightParams p;
    p.alphaS = alphaS;
    p.blurA = ka;
    p.blurB = kb;
    p.blurAngleDeg = angle;
    p.alphaE = alphaE;
    p.gelHeight = zg;
    p.shadowDir = dir;
    return Light::derive(p);
}

TEST(Normalization, CircularEmitterOverheadMatchesTheDiskFormFactor) {
    // A disk of slope radius r straight above: the form factor is r^2 / (r^2 + 1), so the mean
    // geometry ratio over the disk is 1 / (1 + r^2).
    for (double k : {1e-3, 0.5, 10.0, 67.0, 100.0, 400.0, 1e5}) {
        for (double alphaE : {0.0, 0.5}) {
            const Light l = lightWith(1.0, k, k, 0, alphaE, 100);
            const double r = k * (1 - alphaE) / 100;
            EXPECT_NEAR(l.centerIrradiancePaper * (1 + r * r), 1, 1e-11) << "k " << k;
            EXPECT_NEAR(l.normalizationFactor, 1 + r * r, 1e-11 * (1 + r * r));
        }
    }
}

TEST(Normalization, OffsetDiskMatchesTheLateralFormFactor) {
    // A disk of radius r at lateral offset a, height 1: F = (1 - (a^2 + 1 - r^2) /
    // sqrt((a^2 + 1 + r^2)^2 - 4 r^2 a^2)) / 2; the mean ratio is F / (r^2 a_s^4).
    for (double alphaS : {0.9, 0.7, 0.3}) {
        for (double k : {5.0, 30.0, 67.0, 250.0}) {
            const Light l = lightWith(alphaS, k, k, 0, 0.0, 100, {0.6, -0.8});
            const double r = k / 100, a = l.tanTheta;
            const double f =
                0.5 * (1 - (a * a + 1 - r * r) /
                               std::sqrt(std::pow(a * a + 1 + r * r, 2) - 4 * r * r * a * a));
            const double expected = f / (r * r) * l.onePlusTan2 * l.onePlusTan2;
            EXPECT_NEAR(l.centerIrradiancePaper / expected, 1, 1e-9) << alphaS << " " << k;
        }
    }
}

TEST(Normalization, AgreesWithBruteForceAndContourQuadrature) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 20; ++i) {
        const Light l =
            lightWith(0.2 + 0.8 * u(rng), 1 + 60 * u(rng), 1 + 60 * u(rng), 360 * u(rng),
                      0.9 * u(rng), 50 + 100 * u(rng), {u(rng) - 0.5, u(rng) - 0.5});
        EXPECT_NEAR(l.centerIrradiancePaper / contourMean(l, 4096), 1, 1e-10);
        EXPECT_NEAR(l.centerIrradiancePaper / bruteForceMean(l, 1500), 1, 2e-6);
    }
}

TEST(Normalization, HugeAndNeedleEllipsesConverge) {
    // Blur far wider than the gel height, with the vertical-ray peak inside the slope ellipse.
    for (double k : {1e3, 1e5, 1e7}) {
        const Light l = lightWith(0.8, k, 0.3 * k, 20, 0.0, 10);
        EXPECT_NEAR(l.centerIrradiancePaper / contourMean(l, 1 << 22), 1, 1e-8) << k;
    }
    // A segment emitter (k_b = 0) is the limit of thinner and thinner ellipses.
    const Light segment = lightWith(0.6, 40, 0, 30, 0.3, 80);
    const Light thin = lightWith(0.6, 40, 1e-7, 30, 0.3, 80);
    EXPECT_NEAR(segment.centerIrradiancePaper, thin.centerIrradiancePaper, 1e-10);
    EXPECT_NEAR(thin.centerIrradiancePaper / bruteForceMean(thin, 1500), 1, 2e-6);
}

TEST(Normalization, IsContinuousTowardEveryLimit) {
    // k -> 0: the point emitter, ratio 1 (quadratically in k).
    for (double k : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12}) {
        const Light l = lightWith(0.7, k, 0.4 * k, 10, 0.5, 100);
        EXPECT_NEAR(l.centerIrradiancePaper, 1, 1e-3 * k + 1e-14) << k;
    }
    // alpha_e -> 1: the slope ellipse shrinks as (1 - alpha_e): ratio -> 1.
    for (double eps : {1e-2, 1e-5, 1e-9}) {
        const Light l = lightWith(0.7, 50, 20, 10, 1 - eps, 100);
        EXPECT_NEAR(l.centerIrradiancePaper, 1, 2 * eps);
    }
    // alpha_s -> 0 stays finite and positive, and varies smoothly.
    double previous = 0;
    for (double alphaS : {1e-2, 1e-3, 1e-4, 1e-6, 1e-9}) {
        const Light l = lightWith(alphaS, 30, 10, 45, 0.0, 100);
        EXPECT_TRUE(std::isfinite(l.centerIrradiancePaper));
        EXPECT_GT(l.centerIrradiancePaper, 0);
        if (previous > 0) {
            EXPECT_NEAR(l.centerIrradiancePaper / previous, 1, 0.05);
        }
        previous = l.centerIrradiancePaper;
    }
}

TEST(Normalization, ExactModeKeepsTheCentreAtIntensity) {
    LightParams p;
    p.blurA = 40;
    p.blurB = 25;
    p.alphaS = 0.6;
    p.alphaE = 0.3;
    p.intensity = 2.5;
    const Light exact = Light::derive(p);
    p.normalization = Normalization::Paper;
    const Light paper = Light::derive(p);
    EXPECT_EQ(paper.normalizationFactor, 1.0);
    EXPECT_NEAR(exact.normalizationFactor * exact.centerIrradiancePaper, 1, 1e-15);
    EXPECT_NEAR(exact.leExact / paper.lePaper, 1 / paper.centerIrradiancePaper, 1e-12);
}

}  // namespace
// The three forms (disk coordinates; polar about the ratio's peak for large ellipses; the
// segment for a vanishing axis) agree where one hands over to the next, and the extremes of
// the length domain (blur 1e12, gel height 1e-12, alpha_s 1e-9) come out finite, positive and
// quickly (each form's cost is bounded; these took seconds to minutes before).
TEST(Normalization, FormsAgreeAtTheirHandoversAndExtremesAreBounded) {
    // Slope-space axes are k (1 - alpha_e) / z_g: z_g = 1, alpha_e = 0 makes them k.
    for (const auto &[ka, kb] : {std::pair{29.999999, 29.999999}, std::pair{30.000001, 30.000001},
                                 std::pair{9999.99, 3.0}, std::pair{10000.01, 3.0}}) {
        const Light l = lightWith(0.7, ka, kb, 25, 0.0, 1);
        EXPECT_NEAR(l.centerIrradiancePaper / contourMean(l, 1 << 20), 1, 1e-7)
            << ka << " x " << kb;
    }
    for (double ka : {0.01, 1.0, 1e6}) {
        const Light below = lightWith(0.7, ka, 0.999e-4, 25, 0.0, 1);
        const Light above = lightWith(0.7, ka, 1.001e-4, 25, 0.0, 1);
        EXPECT_NEAR(below.centerIrradiancePaper / above.centerIrradiancePaper, 1, 1e-7) << ka;
    }
    for (double alphaS : {0.8, 1e-4, 1e-9})
        for (const auto &[ka, kb] :
             {std::pair{1e12, 0.0}, std::pair{1e12, 1e-8}, std::pair{1e12, 1.0},
              std::pair{1e12, 1e12}, std::pair{60.0, 0.0}})
            for (double zg : {1e-12, 1.0, 1e12}) {
                const Light l = lightWith(alphaS, ka, kb, 25, 0.2, zg);
                EXPECT_TRUE(std::isfinite(l.centerIrradiancePaper) && l.centerIrradiancePaper > 0)
                    << alphaS << " " << ka << " " << kb << " " << zg;
            }
}

}  // namespace dlls
