// The reference renderer against analytic irradiance, energy conservation, penumbrae of a
// straight wall, floating and partial occluders.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "composite/composite.h"
#include "light/normalization.h"
#include "render/sampling/irradiance.h"
#include "scene/occluders.h"
#include "scene/scene.h"
#include "test_scene.h"

namespace dlls {
namespace {

using testing::sceneFrom;

// Irradiance of a row or area rendered by the estimator.
std::vector<Rgb> renderRegion(const IrradianceEstimator &e, const PixelGrid &g, int x0, int y0,
                              int x1, int y1) {
    std::vector<float> buffer(size_t(x1 - x0) * (y1 - y0) * 3);
    EXPECT_TRUE(
        renderIrradiance(e, g, x0, y0, x1, y1, buffer.data(), int64_t(x1 - x0) * 3, 3, 2, nullptr));
    std::vector<Rgb> out;
    for (size_t i = 0; i < buffer.size(); i += 3)
        out.push_back({buffer[i], buffer[i + 1], buffer[i + 2]});
    return out;
}

TEST(Render, WhiteGelWithoutObjectsIsTheExactUnshadowedIrradiance) {
    LightParams p;
    p.textureRect = {0, 0, 400, 400};
    p.alphaS = 0.7;
    p.shadowDir = {1, 0.5};
    p.blurA = 12;
    p.blurB = 5;
    p.blurAngleDeg = 30;
    p.alphaE = 0.4;
    p.gelHeight = 120;
    p.intensity = 1.7;
    const Light light = Light::derive(p);
    const IrradianceEstimator estimator(light, nullptr, nullptr, 1024, 3);
    const PixelGrid grid{{0, 0}, 1};
    const double scale = light.oneMinusAlphaE / light.gelHeight;
    for (const Point2 q : {Point2{199.5, 199.5}, Point2{120.5, 300.5}, Point2{330.5, 90.5}}) {
        // Exact: I N mean over the kernel of the geometry ratio, at the pixel centre (the pixel
        // is far smaller than the variation of E).
        const Vector2 sigma0 = light.slope(q, {0, 0});
        const double exact =
            p.intensity * light.normalizationFactor *
            meanGeometryRatioOverEllipse(sigma0, light.kernelAxisA * scale,
                                         light.kernelAxisB * scale, light.onePlusTan2);
        const Rgb e = estimator.pixel(grid, int64_t(q.x - 0.5), int64_t(q.y - 0.5));
        EXPECT_NEAR(e[0] / exact, 1, 2e-3) << q.x << "," << q.y;
        EXPECT_EQ(e[0], e[1]);
    }
    // The centre keeps the intensity (exact normalization): the four pixels around c_t.
    double centre = 0;
    for (int j : {199, 200})
        for (int i : {199, 200}) centre += estimator.pixel(grid, i, j)[0] / 4;
    EXPECT_NEAR(centre / p.intensity, 1, 2e-3);
}

TEST(Render, FluxThroughTheGelEqualsTheCanvasIntegral) {
    LightParams p;
    p.textureRect = {150, 150, 100, 60};
    p.alphaS = 0.8;
    p.shadowDir = {0.3, 1};
    p.blurA = 15;
    p.blurB = 15;
    p.alphaE = 0.5;
    p.gelHeight = 100;
    const Light light = Light::derive(p);
    // Canvas integral of E (the footprint is the rectangle grown by the kernel).
    const IrradianceEstimator estimator(light, nullptr, nullptr, 64, 1);
    const PixelGrid grid{{0, 0}, 1};
    double canvasFlux = 0;
    for (const Rgb &e : renderRegion(estimator, grid, 100, 100, 300, 260)) canvasFlux += e[0];
    // Flux through the gel window from the 3-D construction: L_e times the double integral of
    // (z_e - z_g)^2 / d^4 over emitter x gel (parallel planes), by a midpoint rule.
    const double dz = light.zE - light.gelHeight;
    double sum = 0;
    const int ne = 48, ng = 120;
    for (int a = 0; a < ne; ++a) {
        for (int b = 0; b < ne; ++b) {
            const double r = std::sqrt((a + 0.5) / ne), t = 2 * M_PI * (b + 0.5) / ne;
            const double ex = light.emitterCenter.x + light.emitterSemiAxes.x * r * std::cos(t);
            const double ey = light.emitterCenter.y + light.emitterSemiAxes.y * r * std::sin(t);
            for (int i = 0; i < ng; ++i) {
                for (int j = 0; j < ng; ++j) {
                    const double gx = light.gelCenter.x + light.gelSize.x * ((i + 0.5) / ng - 0.5);
                    const double gy = light.gelCenter.y + light.gelSize.y * ((j + 0.5) / ng - 0.5);
                    const double d2 = (gx - ex) * (gx - ex) + (gy - ey) * (gy - ey) + dz * dz;
                    sum += dz * dz / (d2 * d2);
                }
            }
        }
    }
    const double emitterArea = M_PI * light.emitterSemiAxes.x * light.emitterSemiAxes.y;
    const double gelArea = light.gelSize.x * light.gelSize.y;
    const double gelFlux = light.leExact * sum * (emitterArea / (ne * ne)) * (gelArea / (ng * ng));
    EXPECT_NEAR(canvasFlux / gelFlux, 1, 3e-3);
}

TEST(Render, StraightWallPenumbraIsTheVisibleFractionOfTheEllipse) {
    // A wall x in [100, 104], height 40, light from -x (shadows fall toward +x), circular blur.
    const auto scene = sceneFrom(
        "<rect x='100' y='-50' width='4' height='400' fill='black' data-height='40'/>", 400, 300);
    LightParams p;
    p.textureRect = {0, 0, 400, 300};
    p.alphaS = 0.9;
    p.shadowDir = {1, 0};
    p.blurA = 20;
    p.blurB = 20;
    p.gelHeight = 300;
    const Light light = Light::derive(p);
    const OccluderSet occluders(*scene, 4.0);
    const IrradianceEstimator shadowed(light, nullptr, &occluders, 4096, 5);
    const IrradianceEstimator open(light, nullptr, nullptr, 4096, 5);
    const PixelGrid grid{{0, 0}, 4};  // 4 pixels per unit: narrow pixels across the penumbra
    const double k = 20, zg = 300, h = 40, tau = light.tanTheta;
    int inPenumbra = 0;
    for (int i = 4 * 104; i < 4 * 140; i += 2) {
        const double x = (i + 0.5) / 4;
        // Analytic visibility: blocked iff kappa_x <= c with c = z_g (tau - (x - 104) / h).
        // The visible part of the disk, weighted by the geometry ratio, by a fine quadrature.
        const double c = zg * (tau - (x - 104) / h);
        double all = 0, lit = 0;
        for (int a = 0; a < 300; ++a) {
            for (int b = 0; b < 300; ++b) {
                const double kx = k * ((a + 0.5) / 150 - 1), ky = k * ((b + 0.5) / 150 - 1);
                if (kx * kx + ky * ky > k * k) continue;
                const double g = light.geometryRatio(light.slope({x, 150}, {kx, ky}));
                all += g;
                if (kx > c) lit += g;
            }
        }
        const double visible = lit / all;
        const double ratio = shadowed.pixel(grid, i, 600)[0] / open.pixel(grid, i, 600)[0];
        EXPECT_NEAR(ratio, visible, 0.02) << "x " << x;
        if (visible > 0.05 && visible < 0.95) ++inPenumbra;
    }
    EXPECT_GT(inPenumbra, 5);  // the profile was actually sampled across the penumbra
}

TEST(Render, FloatingSlabShadowDetachesByElevationTimesTau) {
    const auto scene = sceneFrom(
        "<rect x='100' y='80' width='40' height='40' data-height='10' data-elevation='60'/>", 300,
        200);
    LightParams p;
    p.textureRect = {0, 0, 300, 200};
    p.alphaS = std::sqrt(0.5);  // tau = 1
    p.shadowDir = {1, 0};
    p.gelHeight = 100;
    const Light light = Light::derive(p);
    const OccluderSet occluders(*scene, 2.0);
    const IrradianceEstimator e(light, nullptr, &occluders, 16, 0);
    const PixelGrid grid{{0, 0}, 1};
    // The shadow spans x in [100 + 60, 140 + 70]; light passes under the slab before that.
    for (int x : {90, 110, 130, 150, 157}) EXPECT_GT(e.pixel(grid, x, 100)[0], 0.9) << x;
    for (int x : {162, 180, 200, 208}) EXPECT_EQ(e.pixel(grid, x, 100)[0], 0.0f) << x;
    for (int x : {213, 240}) EXPECT_GT(e.pixel(grid, x, 100)[0], 0.9) << x;
}

TEST(Render, PartialOccludersTransmitOneMinusOpacity) {
    const auto scene = sceneFrom(
        "<rect x='100' y='50' width='40' height='100' data-height='20' opacity='0.5'/>"
        "<rect x='100' y='100' width='40' height='100' data-height='20' fill-opacity='0.5'/>",
        300, 200);
    ASSERT_EQ(scene->objects().size(), 2u);
    EXPECT_DOUBLE_EQ(scene->objects()[0].opacity, 0.5);
    LightParams p;
    p.textureRect = {0, 0, 300, 200};
    p.alphaS = 1;  // overhead: shadows are the footprints
    p.gelHeight = 100;
    const Light light = Light::derive(p);
    const OccluderSet occluders(*scene, 1.0);
    const IrradianceEstimator e(light, nullptr, &occluders, 4, 0);
    const PixelGrid grid{{0, 0}, 1};
    EXPECT_NEAR(e.pixel(grid, 120, 70)[0], 0.5, 1e-6);    // one layer
    EXPECT_NEAR(e.pixel(grid, 120, 120)[0], 0.25, 1e-6);  // both
    EXPECT_NEAR(e.pixel(grid, 120, 180)[0], 0.5, 1e-6);
    EXPECT_NEAR(e.pixel(grid, 60, 120)[0], 1.0, 1e-6);
}

TEST(Render, GrazingLightStaysFiniteAndBounded) {
    const auto scene = sceneFrom("<circle cx='50' cy='100' r='10' data-height='5'/>", 200, 200);
    LightParams p;
    p.textureRect = {0, 0, 200, 200};
    p.alphaS = 1e-4;
    p.gelHeight = 50;
    p.blurA = 2;
    p.blurB = 1;
    const Light light = Light::derive(p);
    const OccluderSet occluders(*scene, 1.0);
    const IrradianceEstimator e(light, nullptr, &occluders, 16, 0);
    const PixelGrid grid{{0, 0}, 1};
    for (int x = 0; x < 200; x += 20) {
        const Rgb v = e.pixel(grid, x, 100);
        EXPECT_TRUE(std::isfinite(v[0]));
        EXPECT_GE(v[0], 0);
    }
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

// A pixel half covered by an opaque object resting on the canvas, on its lit side: the art
// covers half, the canvas beside it is lit on the other half (E there is the pixel mean,
// half of it zero under the object), in both composite modes.
TEST(Render, EdgePixelsAreLitOnTheirUncoveredPart) {
    const auto scene = sceneFrom(
        "<rect width='160' height='120' fill='#fff'/>"
        "<rect id='box' x='40.5' y='30' width='40' height='40' fill='#000' data-height='5'/>");
    LightParams p;
    p.textureRect = {0, 0, 160, 120};
    p.shadowDir = {1, 0};  // the box's left edge faces the light
    p.alphaS = 0.8;
    p.ambient = 0.2;
    const Light light = Light::derive(p, 50);
    const OccluderSet occluders(*scene, 1);
    const IrradianceEstimator estimator(light, nullptr, &occluders, 64, 0);
    const PixelGrid grid{{0, 0}, 1};
    std::vector<float> e(size_t(160) * 120 * 3);
    ASSERT_TRUE(
        renderIrradiance(estimator, grid, 0, 0, 160, 120, e.data(), 160 * 3, 3, 2, nullptr));
    const size_t edge = size_t(50) * 160 + 40;
    EXPECT_NEAR(e[edge * 3], 0.5, 0.02);  // the pixel mean: half under the box
    const ArtLayers layers = rasterizeArtLayers(*scene, grid, 0, 0, 160, 120, {1, 1, 1});
    std::vector<float> under(size_t(160) * 120 * 4), lit(under.size());
    compositeUnderArt(
        layers, e.data(), 160 * 3, {p.ambient, p.ambient, p.ambient},
        [&](int j, const float *row) {
            std::copy(row, row + 160 * 4, &under[size_t(j) * 160 * 4]);
        },
        2);
    CompositeOptions options;
    options.ambient = {p.ambient, p.ambient, p.ambient};
    options.lightArt = true;
    const TopIrradiance tops = [&](const PixelGrid &g, int64_t i, int64_t j, double h, size_t) {
        return estimator.pixel(g, i, j, h);
    };
    compositeWindow(*scene, grid, 0, 0, 160, 120, e.data(), tops, options, lit.data(), 2);
    // Half black art, half white canvas under full light.
    for (const auto *out : {&under, &lit}) {
        EXPECT_NEAR((*out)[edge * 4], 0.5, 0.02);
        EXPECT_NEAR((*out)[(edge - 2) * 4], 1.0, 1e-3);  // open canvas
    }
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

// A channel's objects leave out glass that passes that channel whole (#ff9040 in red): it hides
// nothing there, and its rays need not be traced.
TEST(Render, GlassThatPassesAChannelWholeIsLeftOutOfIt) {
    const auto scene = testing::sceneFrom(
        "<rect x='10' y='10' width='30' height='20' data-height='5' "
        "data-transmittance='#ff9040'/><rect x='60' y='10' width='20' height='20' "
        "data-height='5'/>");
    const OccluderSet all(*scene, 1.0, false);
    const auto red = all.forChannel(0), green = all.forChannel(1);
    ASSERT_EQ(red->occluders().size(), 1u);
    EXPECT_EQ(red->occluders()[0].object, 1u);  // the opaque block stays
    EXPECT_EQ(green->occluders().size(), 2u);
    EXPECT_NEAR(green->occluders()[0].transmittance(), 0.2789, 1e-3);  // 0x90 decoded
}

}  // namespace
}  // namespace dlls
