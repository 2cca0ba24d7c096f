// The derived light against the poster's equations, and the stable slope form against a
// direct 3-D construction of the two layers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "light/light.h"

namespace dlls {
namespace {

struct V3 {
    double x, y, z;
    V3 operator+(V3 o) const { return {x + o.x, y + o.y, z + o.z}; }
    V3 operator-(V3 o) const { return {x - o.x, y - o.y, z - o.z}; }
    V3 operator*(double s) const { return {x * s, y * s, z * s}; }
    double norm() const { return std::sqrt(x * x + y * y + z * z); }
};

LightParams randomParams(std::mt19937_64 &rng, bool finiteEmitter) {
    std::uniform_real_distribution<double> u(0, 1);
    LightParams p;
    p.textureRect = {-200 + 400 * u(rng), -200 + 400 * u(rng), 10 + 300 * u(rng),
                     10 + 300 * u(rng)};
    const double phi = 2 * M_PI * u(rng);
    p.shadowDir = {std::cos(phi) * (0.1 + 5 * u(rng)), std::sin(phi) * (0.1 + 5 * u(rng))};
    p.alphaS = 0.05 + 0.95 * u(rng);
    p.blurA = 40 * u(rng);
    p.blurB = 40 * u(rng);
    p.blurAngleDeg = -180 + 360 * u(rng);
    p.alphaE = finiteEmitter ? 0.02 + 0.96 * u(rng) : 0.0;
    p.gelHeight = 20 + 300 * u(rng);
    p.intensity = 0.1 + 3 * u(rng);
    return p;
}

TEST(LightGeometry, MatchesThePostersEquations) {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200; ++i) {
        const LightParams p = randomParams(rng, true);
        const Light l = Light::derive(p);
        const double n = std::hypot(p.shadowDir.x, p.shadowDir.y);
        const double xs = p.shadowDir.x / n, ys = p.shadowDir.y / n;
        const double sinT = std::sqrt(1 - p.alphaS * p.alphaS);
        // omega_l = (-x_s sqrt(1 - a_s^2), -y_s sqrt(1 - a_s^2), a_s), a unit vector.
        EXPECT_NEAR(l.omegaL.x, -xs * sinT, 1e-12);
        EXPECT_NEAR(l.omegaL.y, -ys * sinT, 1e-12);
        EXPECT_DOUBLE_EQ(l.omegaL.z, p.alphaS);
        EXPECT_NEAR(std::hypot(std::hypot(l.omegaL.x, l.omegaL.y), l.omegaL.z), 1, 1e-14);
        // Gel at (x_t, y_t, 0) + (z_g / a_s) omega_l, with z kept at z_g.
        const double cx = p.textureRect.x + p.textureRect.width / 2;
        const double cy = p.textureRect.y + p.textureRect.height / 2;
        const double zg = p.gelHeight, ze = zg / p.alphaE;
        EXPECT_NEAR(l.gelCenter.x, cx + zg / p.alphaS * l.omegaL.x, 1e-9 * (1 + std::abs(cx)));
        EXPECT_NEAR(l.gelCenter.y, cy + zg / p.alphaS * l.omegaL.y, 1e-9 * (1 + std::abs(cy)));
        EXPECT_DOUBLE_EQ(l.gelCenter.z, zg);
        EXPECT_NEAR(l.gelSize.x, (1 - p.alphaE) * p.textureRect.width, 1e-12 * p.textureRect.width);
        // Emitter at z_e = z_g / a_e, centre (x_t, y_t, 0) + (z_e / a_s) omega_l, semi-axes
        // (1/a_e - 1) k.
        EXPECT_FALSE(l.emitterAtInfinity());
        EXPECT_NEAR(l.zE, ze, 1e-12 * ze);
        EXPECT_NEAR(l.emitterCenter.x, cx + ze / p.alphaS * l.omegaL.x,
                    1e-9 * (1 + std::abs(l.emitterCenter.x)));
        EXPECT_NEAR(l.emitterCenter.y, cy + ze / p.alphaS * l.omegaL.y,
                    1e-9 * (1 + std::abs(l.emitterCenter.y)));
        EXPECT_NEAR(l.emitterSemiAxes.x, (1 / p.alphaE - 1) * p.blurA,
                    1e-10 * (1 + p.blurA / p.alphaE));
        EXPECT_NEAR(l.emitterSemiAxes.y, (1 / p.alphaE - 1) * p.blurB,
                    1e-10 * (1 + p.blurB / p.alphaE));
        // L_e = I z_g^2 / (pi (1 - a_e)^2 a_s^4 k_a k_b).
        const double le =
            p.intensity * zg * zg /
            (M_PI * std::pow(1 - p.alphaE, 2) * std::pow(p.alphaS, 4) * p.blurA * p.blurB);
        EXPECT_NEAR(l.lePaper / le, 1, 1e-12);
        EXPECT_NEAR(l.leExact * l.centerIrradiancePaper / le, 1, 1e-12);
        // The poster's approximation: I ~ L_e A_e a_s^2 / (z_e / a_s)^2.
        const double area = M_PI * l.emitterSemiAxes.x * l.emitterSemiAxes.y;
        EXPECT_NEAR(l.lePaper * area * std::pow(p.alphaS, 4) / (ze * ze) / p.intensity, 1, 1e-9);
    }
}

// Builds the two layers in 3-D with no slope algebra and checks every stable quantity.
TEST(LightGeometry, SlopeFormAgreesWithADirect3DConstruction) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 500; ++i) {
        const LightParams p = randomParams(rng, true);
        const Light l = Light::derive(p);
        const V3 omega{l.omegaL.x, l.omegaL.y, l.omegaL.z};
        const V3 ct{l.textureCenter.x, l.textureCenter.y, 0};
        const double zg = p.gelHeight, ze = zg / p.alphaE;
        const V3 gel = ct + omega * (zg / p.alphaS);
        const V3 ec = ct + omega * (ze / p.alphaS);
        const double ae = (1 / p.alphaE - 1) * p.blurA, be = (1 / p.alphaE - 1) * p.blurB;
        const double phi = p.blurAngleDeg * M_PI / 180;
        const double ca = std::cos(phi), sa = std::sin(phi);

        for (int j = 0; j < 8; ++j) {
            // A uniform point v of the unit disk, placed on the emitter and on the kernel.
            const double r = std::sqrt(u(rng)), t = 2 * M_PI * u(rng);
            const Vector2 v{r * std::cos(t), r * std::sin(t)};
            const V3 xe = ec + V3{ca * ae * v.x - sa * be * v.y, sa * ae * v.x + ca * be * v.y, 0};
            const Vector2 kappa = l.kappaFromDisk(v);
            const Point2 pc{l.textureCenter.x + (u(rng) - 0.5) * 2 * p.textureRect.width,
                            l.textureCenter.y + (u(rng) - 0.5) * 2 * p.textureRect.height};
            const V3 pp{pc.x, pc.y, 0};

            // The ray p -> x_e meets the gel plane at x_g.
            const V3 d = xe - pp;
            const V3 xg = pp + d * (zg / ze);
            const double scale = std::abs(d.x) + std::abs(d.y) + 1;
            const Vector2 slope = l.slope(pc, kappa);
            EXPECT_NEAR(slope.x, d.x / ze, 1e-10 * scale / ze * 100);
            EXPECT_NEAR(slope.y, d.y / ze, 1e-10 * scale / ze * 100);

            const Point2 uv = l.gelCoord(pc, kappa);
            EXPECT_NEAR(uv.x, (xg.x - gel.x) / l.gelSize.x + 0.5, 1e-8);
            EXPECT_NEAR(uv.y, (xg.y - gel.y) / l.gelSize.y + 0.5, 1e-8);

            // G = cos(theta_p) cos(theta_e) / d^2, relative to the centre ray.
            auto geometry = [&](V3 a, V3 b) {
                const double dist = (b - a).norm();
                return (ze / dist) * (ze / dist) / (dist * dist);
            };
            const double ratio = geometry(pp, xe) / geometry(ct, ec);
            EXPECT_NEAR(l.geometryRatio(slope) / ratio, 1, 1e-9);
        }
    }
}

TEST(LightGeometry, WhatYouDragIsWhereTheLightLands) {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 100; ++i) {
        const LightParams p = randomParams(rng, i % 2 == 0);
        const Light l = Light::derive(p);
        // From the emitter centre (kappa = 0) the gel's corners land on the rectangle's corners.
        for (double cx : {0.0, 1.0}) {
            for (double cy : {0.0, 1.0}) {
                const Point2 corner{p.textureRect.x + cx * p.textureRect.width,
                                    p.textureRect.y + cy * p.textureRect.height};
                const Point2 uv = l.gelCoord(corner, {0, 0});
                EXPECT_NEAR(uv.x, cx, 1e-12);
                EXPECT_NEAR(uv.y, cy, 1e-12);
            }
        }
        // The centre ray has the slope -s tau, and the gel centre lies on it.
        const Vector2 s0 = l.slope(l.textureCenter, {0, 0});
        EXPECT_NEAR(l.gelCenter.x, l.textureCenter.x + s0.x * l.gelHeight,
                    1e-9 * (1 + std::abs(l.gelCenter.x)));
        EXPECT_NEAR(l.gelCenter.y, l.textureCenter.y + s0.y * l.gelHeight,
                    1e-9 * (1 + std::abs(l.gelCenter.y)));
        EXPECT_DOUBLE_EQ(l.geometryRatio(s0), 1.0);
    }
}

TEST(LightGeometry, TheEmitterCastsTheBlurEllipseThroughEveryGelPoint) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 100; ++i) {
        const LightParams p = randomParams(rng, true);
        const Light l = Light::derive(p);
        // A fixed gel point x_g seen from the emitter boundary lands on c + kappa(boundary).
        const double ze = l.zE;
        const V3 xg{l.gelCenter.x + (u(rng) - 0.5) * l.gelSize.x,
                    l.gelCenter.y + (u(rng) - 0.5) * l.gelSize.y, l.gelHeight};
        auto landing = [&](V3 xe) {  // extend the ray x_e -> x_g down to z = 0
            const double t = xe.z / (xe.z - xg.z);
            return V3{xe.x + (xg.x - xe.x) * t, xe.y + (xg.y - xe.y) * t, 0};
        };
        const V3 ec{l.emitterCenter.x, l.emitterCenter.y, ze};
        const V3 c0 = landing(ec);
        const double phi = p.blurAngleDeg * M_PI / 180;
        for (int j = 0; j < 4; ++j) {
            const double t = 2 * M_PI * u(rng);
            const double ex = l.emitterSemiAxes.x * std::cos(t),
                         ey = l.emitterSemiAxes.y * std::sin(t);
            const V3 xe = ec + V3{std::cos(phi) * ex - std::sin(phi) * ey,
                                  std::sin(phi) * ex + std::cos(phi) * ey, 0};
            const V3 c = landing(xe);
            // The landing offset is minus kappa (the ray crosses over at the gel).
            const Vector2 kappa = l.kappaFromDisk({std::cos(t), std::sin(t)});
            EXPECT_NEAR(c.x - c0.x, -kappa.x, 1e-8 * (1 + p.blurA + p.blurB));
            EXPECT_NEAR(c.y - c0.y, -kappa.y, 1e-8 * (1 + p.blurA + p.blurB));
        }
    }
}

TEST(LightGeometry, DistantEmitterHasNoPositionButAFixedPattern) {
    LightParams p;
    p.blurA = 5;
    p.blurB = 2;
    p.alphaE = 0;
    const Light l = Light::derive(p);
    EXPECT_TRUE(l.emitterAtInfinity());
    EXPECT_EQ(l.zE, 0);
    // Parallel light: the slope does not depend on p, and the footprint is exactly the rect.
    EXPECT_EQ(l.slope({0, 0}, {1, 1}), l.slope({77, -3}, {1, 1}));
    for (double a : {1.0, 0.5, 1e-3, 1e-6}) {
        p.alphaS = a;
        const Light la = Light::derive(p);
        const Point2 uv0 = la.gelCoord({p.textureRect.x, p.textureRect.y}, {0, 0});
        const Point2 uv1 = la.gelCoord(
            {p.textureRect.x + p.textureRect.width, p.textureRect.y + p.textureRect.height},
            {0, 0});
        EXPECT_EQ(uv0.x, 0);
        EXPECT_EQ(uv0.y, 0);
        EXPECT_EQ(uv1.x, 1);
        EXPECT_EQ(uv1.y, 1);
    }
}

TEST(LightGeometry, ExtremesStayFinite) {
    for (double alphaS : {1.0, 0.5, 1e-2, 1e-4, 1e-7, kMinAlphaS}) {
        for (double alphaE : {0.0, 1e-300, 1e-12, 0.5, 1 - 1e-9, 1 - 1e-15}) {
            for (double k : {0.0, 1e-12, 1.0, 1e4}) {
                LightParams p;
                p.alphaS = alphaS;
                p.alphaE = alphaE;
                p.blurA = k;
                p.blurB = k / 2;
                const Light l = Light::derive(p);
                const Vector2 s = l.slope({3, 4}, l.kappaFromDisk({0.5, -0.5}));
                const Point2 uv = l.gelCoord({3, 4}, l.kappaFromDisk({0.5, -0.5}));
                const double g = l.geometryRatio(s);
                for (double v : {s.x, s.y, uv.x, uv.y, g, l.gelCenter.x, l.gelCenter.y, l.gelSize.x,
                                 l.centerIrradiancePaper, l.normalizationFactor, l.emitterCenter.x,
                                 l.zE, l.emitterSemiAxes.x})
                    EXPECT_TRUE(std::isfinite(v))
                        << "alpha_s " << alphaS << " alpha_e " << alphaE << " k " << k;
                EXPECT_GT(l.centerIrradiancePaper, 0);
            }
        }
    }
}

TEST(LightGeometry, PointEmitterLimitKeepsTheEmitterHeight) {
    // k -> 0 at fixed alpha_e: the emitter shrinks to a point at the same z_e and centre.
    LightParams p;
    p.alphaE = 0.4;
    p.alphaS = 0.6;
    p.blurA = 0;
    p.blurB = 0;
    const Light point = Light::derive(p);
    EXPECT_FALSE(point.emitterAtInfinity());
    EXPECT_FALSE(point.emitterHasArea());
    for (double k : {1e-2, 1e-5, 1e-9}) {
        p.blurA = k;
        p.blurB = 0.5 * k;
        const Light l = Light::derive(p);
        EXPECT_EQ(l.zE, point.zE);
        EXPECT_EQ(l.emitterCenter.x, point.emitterCenter.x);
        EXPECT_NEAR(l.emitterSemiAxes.x, 1.5 * k, 1e-15);
        EXPECT_NEAR(l.centerIrradiancePaper, 1, 10 * k);
        const Vector2 kappa = l.kappaFromDisk({1, 0});
        EXPECT_NEAR(length(l.slope({10, 20}, kappa) - point.slope({10, 20}, {0, 0})), 0,
                    1.01 * k * 0.6 / l.gelHeight);
    }
}

TEST(LightGeometry, DistantEmitterLimitIsContinuousInAlphaE) {
    LightParams p;
    p.alphaS = 0.7;
    p.blurA = 12;
    p.blurB = 4;
    p.blurAngleDeg = 25;
    p.alphaE = 0;
    const Light infinite = Light::derive(p);
    for (double alphaE : {1e-3, 1e-6, 1e-9, 1e-12}) {
        p.alphaE = alphaE;
        const Light l = Light::derive(p);
        const Point2 q{-30, 170};
        const Vector2 kappa = l.kappaFromDisk({0.3, 0.8});
        EXPECT_NEAR(length(l.slope(q, kappa) - infinite.slope(q, kappa)), 0, 10 * alphaE);
        EXPECT_NEAR(length(l.gelCoord(q, kappa) - infinite.gelCoord(q, kappa)), 0, 1e-12);
        EXPECT_NEAR(l.centerIrradiancePaper / infinite.centerIrradiancePaper, 1, 10 * alphaE);
        EXPECT_NEAR(l.gelSize.x, infinite.gelSize.x, 101 * alphaE);  // (1 - alpha_e) w
    }
}

}  // namespace
}  // namespace dlls
