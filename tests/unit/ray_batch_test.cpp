// The batched sample path against the single-ray forms: the two-level segment walk against a
// cell-by-cell reference, batched transmittance and occluder culling against single rays, and
// sample batches that do not depend on how a pixel's sequence is cut.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "image/gel.h"
#include "render/sampling/irradiance.h"
#include "scene/occluders.h"
#include "test_scene.h"

namespace dlls {
namespace {

using testing::sceneFrom;

// Every cell against the segment, one by one (each cell's own test: empty, full, or its
// outline's sub-cells).
bool referenceHits(const OccluderMask &mask, Point2 a, Point2 b) {
    for (int j = 0; j < mask.height(); ++j)
        for (int i = 0; i < mask.width(); ++i)
            if (mask.cellMeetsSegment(i, j, a, b)) return true;
    return false;
}

TEST(RayBatch, SegmentWalkMatchesEveryCellTested) {
    // A shape with holes, spikes and blocks of every kind (empty, mixed, full).
    const auto scene = sceneFrom(
        "<path data-height='10' fill-rule='evenodd' d='M20 15 L140 25 L120 100 L60 80 L30 105 Z "
        "M60 40 L90 45 L80 60 Z'/>");
    const OccluderSet set(*scene, 0.7);
    const OccluderMask &mask = *set.occluders()[0].mask;
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> x(-20, 180), y(-20, 140), shortStep(-6, 6);
    int hits = 0, cases = 0;
    for (int n = 0; n < 4000; ++n) {
        Point2 a{x(random), y(random)}, b;
        switch (n % 4) {
            case 0:
                b = {x(random), y(random)};
                break;  // long
            case 1:
                b = a + Vector2{shortStep(random), shortStep(random)};
                break;  // short
            case 2:
                b = {a.x, y(random)};
                break;  // vertical
            default:
                b = a;
                break;  // a point
        }
        const bool expected = referenceHits(mask, a, b);
        EXPECT_EQ(mask.segmentHits(a, b), expected)
            << a.x << "," << a.y << " -> " << b.x << "," << b.y;
        hits += expected;
        ++cases;
    }
    // Both outcomes are well represented.
    EXPECT_GT(hits, cases / 5);
    EXPECT_LT(hits, cases * 4 / 5);
}

// A shape that is all outline (a fine hatch: every cell crossed) exceeds the outline budget
// (eight box perimeters of cells) and keeps whole cells throughout; its walk still agrees with
// every cell tested one by one. A plain shape keeps its outline.
TEST(RayBatch, OutlineBudgetFallsBackToWholeCells) {
    std::string hatch = "<g data-height='10'>";
    for (int x = 20; x < 140; ++x)
        hatch += "<rect x='" + std::to_string(x) + ".25' y='10' width='0.5' height='100'/>";
    const auto scene = sceneFrom(hatch + "</g><circle cx='80' cy='60' r='20' data-height='5'/>");
    const OccluderSet set(*scene, 1);
    const OccluderMask &fine = *set.occluders()[0].mask, &circle = *set.occluders()[1].mask;
    EXPECT_EQ(fine.edgeCells(), 0u);
    EXPECT_GT(circle.edgeCells(), 100u);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> x(0, 160), y(0, 120), step(-4, 4);
    int hits = 0;
    for (int n = 0; n < 500; ++n) {
        const Point2 a{x(random), y(random)}, b = a + Vector2{step(random), step(random)};
        const bool expected = referenceHits(fine, a, b);
        EXPECT_EQ(fine.segmentHits(a, b), expected);
        hits += expected;
    }
    EXPECT_GT(hits, 50);
}

TEST(RayBatch, BatchedTransmittanceIsTheSingleRayOneBitForBit) {
    // Opaque, translucent and floating objects, one beyond the rays' reach.
    const auto scene = sceneFrom(
        "<rect x='30' y='30' width='30' height='40' data-height='12'/>"
        "<circle cx='100' cy='60' r='18' data-height='20' opacity='0.6'/>"
        "<rect x='70' y='20' width='20' height='20' data-height='6' data-elevation='8' "
        "opacity='0.5'/>"
        "<rect x='150' y='110' width='6' height='6' data-height='2'/>");
    const OccluderSet set(*scene, 1.3);
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> px(20, 120), py(10, 100), slope(-2.5, 2.5), unit(0, 1);
    for (const double receiverHeight : {0.0, 7.0}) {
        for (int round = 0; round < 40; ++round) {
            // 100 rays from a small neighbourhood (a pixel's samples) or from anywhere.
            const bool local = round % 2 == 0;
            const Point2 centre{px(random), py(random)};
            std::vector<double> x(100), y(100), sx(100), sy(100), v(100, -1);
            std::array<bool, 100> active{};
            for (int k = 0; k < 100; ++k) {
                x[size_t(k)] = local ? centre.x + unit(random) : px(random);
                y[size_t(k)] = local ? centre.y + unit(random) : py(random);
                sx[size_t(k)] = slope(random);
                sy[size_t(k)] = slope(random);
                active[size_t(k)] = k % 7 != 3;
            }
            const auto [xMin, xMax] = std::minmax_element(x.begin(), x.end());
            const auto [yMin, yMax] = std::minmax_element(y.begin(), y.end());
            const auto [sxMin, sxMax] = std::minmax_element(sx.begin(), sx.end());
            const auto [syMin, syMax] = std::minmax_element(sy.begin(), sy.end());
            const OccluderCandidates reach = set.candidates(
                {*xMin, *yMin}, {*xMax, *yMax}, {*sxMin, *syMin}, {*sxMax, *syMax}, receiverHeight);
            EXPECT_FALSE(reach.all);
            if (local) {
                EXPECT_LT(reach.index.size(), 4u);  // the far rect is never a candidate
            }
            const RayColumns rays{x.data(), y.data(), sx.data(), sy.data(), active.data()};
            for (const OccluderCandidates &candidates : {reach, OccluderCandidates{}}) {
                std::fill(v.begin(), v.end(), -1.0);
                set.transmittance(100, rays, receiverHeight, candidates, v.data());
                for (size_t k = 0; k < 100; ++k) {
                    if (!active[k]) {
                        EXPECT_EQ(v[k], -1.0);  // inactive rays are left alone
                        continue;
                    }
                    EXPECT_EQ(v[k],
                              set.transmittance({x[k], y[k]}, {sx[k], sy[k]}, receiverHeight));
                }
            }
        }
    }
}

// The per-channel form traces each ray once for the three channels: channel c is what the
// channel's own set (forChannel, a scalar test per object) gives, bit for bit, and a grey set
// gives its scalar transmittance three times.
TEST(RayBatch, PerChannelTransmittanceIsEachChannelsOwnSetBitForBit) {
    const auto scene = sceneFrom(
        "<rect x='30' y='30' width='30' height='40' data-height='12' "
        "data-transmittance='#ff9040'/>"
        "<circle cx='70' cy='60' r='18' data-height='20' data-transmittance='#3070ff'/>"
        "<rect x='50' y='20' width='30' height='25' data-height='6' data-elevation='8' "
        "opacity='0.5'/>"
        "<rect x='90' y='40' width='20' height='20' data-height='9' data-transmittance='#888'/>"
        "<rect x='40' y='75' width='12' height='12' data-height='4'/>");
    const OccluderSet set(*scene, 1.3);
    ASSERT_TRUE(set.tinted());
    const std::shared_ptr<const OccluderSet> channels[3] = {set.forChannel(0), set.forChannel(1),
                                                            set.forChannel(2)};
    for (const auto &c : channels) EXPECT_FALSE(c->tinted());
    // #ff9040 passes red whole: the red set leaves it out (and takes the same path).
    EXPECT_EQ(channels[0]->occluders().size(), 4u);
    EXPECT_EQ(channels[0]->sourceSize(), 5u);
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> px(20, 120), py(10, 100), slope(-2.5, 2.5);
    constexpr int n = 64;
    int coloured = 0;
    for (const double receiverHeight : {0.0, 7.0}) {
        for (int round = 0; round < 30; ++round) {
            std::vector<double> x(n), y(n), sx(n), sy(n);
            std::array<bool, n> active{};
            for (int k = 0; k < n; ++k) {
                x[size_t(k)] = px(random);
                y[size_t(k)] = py(random);
                sx[size_t(k)] = slope(random);
                sy[size_t(k)] = slope(random);
                active[size_t(k)] = k % 5 != 2;
            }
            const RayColumns rays{x.data(), y.data(), sx.data(), sy.data(), active.data()};
            std::vector<double> r(n, -1), g(n, -1), b(n, -1);
            double *const v[3] = {r.data(), g.data(), b.data()};
            set.transmittance(n, rays, receiverHeight, OccluderCandidates{}, v);
            for (size_t k = 0; k < size_t(n); ++k) {
                if (!active[k]) {
                    EXPECT_EQ(r[k], -1.0);
                    continue;
                }
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(v[c][k], channels[c]->transmittance({x[k], y[k]}, {sx[k], sy[k]},
                                                                  receiverHeight))
                        << "ray " << k << " channel " << c;
                coloured += r[k] != g[k] || g[k] != b[k];
            }
        }
    }
    EXPECT_GT(coloured, 100);  // the rays do meet the glass
    // A grey set (data-transmittance #888 is one transmittance, like an opacity).
    const auto greyScene = sceneFrom(
        "<rect x='30' y='30' width='30' height='40' data-height='12' "
        "data-transmittance='#888'/><rect x='50' y='20' width='30' height='25' "
        "data-height='6'/>");
    const OccluderSet grey(*greyScene, 1.3);
    EXPECT_FALSE(grey.tinted());
    EXPECT_NEAR(grey.occluders()[0].transmittance(), 0.2462, 1e-4);  // 0x88 decoded
    std::vector<double> x(n, 45), y(n), sx(n, 0.3), sy(n, -0.2), r(n), g(n), b(n), scalar(n);
    for (int k = 0; k < n; ++k) y[size_t(k)] = 15 + k;
    std::array<bool, n> active;
    active.fill(true);
    const RayColumns rays{x.data(), y.data(), sx.data(), sy.data(), active.data()};
    double *const v[3] = {r.data(), g.data(), b.data()};
    grey.transmittance(n, rays, 0, OccluderCandidates{}, v);
    grey.transmittance(n, rays, 0, OccluderCandidates{}, scalar.data());
    EXPECT_EQ(r, scalar);
    EXPECT_EQ(g, scalar);
    EXPECT_EQ(b, scalar);
}

TEST(RayBatch, GelColumnsAreTheSingleLookupBitForBit) {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<float> texel(0, 1);
    std::vector<float> rgb(size_t(5) * 3 * 3);
    for (float &t : rgb) t = texel(random);
    const Gel gel(5, 3, rgb);
    std::uniform_real_distribution<double> inside(0, 1), around(-0.3, 1.3);
    const double nan = std::nan("");
    for (int round = 0; round < 50; ++round) {
        double x[Gel::kColumns], y[Gel::kColumns];
        bool active[Gel::kColumns];
        Rgb out[Gel::kColumns];
        for (int k = 0; k < Gel::kColumns; ++k) {
            x[k] = round % 2 ? inside(random) : around(random);
            y[k] = round % 3 ? inside(random) : around(random);
            active[k] = k % 5 != 1;
            out[k] = {-1, -1, -1};
        }
        // Edges, corners and NaN.
        x[0] = 0, y[0] = 1, x[2] = 1, y[2] = 1, x[3] = nan, y[4] = nan, x[5] = 1.0000001;
        gel.sample(Gel::kColumns, x, y, active, out);
        for (int k = 0; k < Gel::kColumns; ++k) {
            if (!active[k]) {
                EXPECT_EQ(out[k], (Rgb{-1, -1, -1}));
                continue;
            }
            EXPECT_EQ(out[k], gel.sample(Point2{x[k], y[k]})) << x[k] << ", " << y[k];
        }
    }
}

TEST(RayBatch, SamplesDoNotDependOnHowThePixelSequenceIsCut) {
    const auto scene = sceneFrom("<rect x='40' y='40' width='30' height='30' data-height='15'/>");
    const OccluderSet set(*scene, 1);
    LightParams p;
    p.textureRect = {20, 20, 100, 80};
    p.blurA = 12;
    p.blurB = 5;
    p.blurAngleDeg = 20;
    p.alphaE = 0.3;
    p.gelHeight = 60;
    const Light light = Light::derive(p);
    const std::vector<float> texels{1, 0.5f, 0.2f, 0.1f, 0.9f, 0.4f, 0.3f, 0.3f, 1, 0.8f, 0.8f, 0};
    const Gel gel(2, 2, texels);
    const IrradianceEstimator estimator(light, &gel, &set, 37, 9);
    const PixelGrid grid{{0, 0}, 1};
    int shadowed = 0;
    for (const auto &[i, j] : {std::pair{75, 55}, {72, 72}, {30, 30}, {118, 98}}) {
        const PixelSampler sampler = estimator.samplerFor(i, j);
        // 37 samples in one cut (16 + 16 + 5) and in another (5 + 16 + 16).
        SampleBatch whole[3], cut[3];
        estimator.samples(grid, sampler, i, j, 0, 16, 0, whole[0]);
        estimator.samples(grid, sampler, i, j, 16, 16, 0, whole[1]);
        estimator.samples(grid, sampler, i, j, 32, 5, 0, whole[2]);
        estimator.samples(grid, sampler, i, j, 0, 5, 0, cut[0]);
        estimator.samples(grid, sampler, i, j, 5, 16, 0, cut[1]);
        estimator.samples(grid, sampler, i, j, 21, 99, 0, cut[2]);  // clamped to 16
        EXPECT_EQ(cut[2].count, 16);
        double sum[3] = {0, 0, 0};
        for (int n = 0; n < 37; ++n) {
            const SampleBatch &a = whole[n / 16];
            const int ka = n % 16;
            const SampleBatch &b = n < 5 ? cut[0] : n < 21 ? cut[1] : cut[2];
            const int kb = n < 5 ? n : n < 21 ? n - 5 : n - 21;
            ASSERT_EQ(a.onGel[ka], b.onGel[kb]);
            if (!a.onGel[ka]) continue;
            for (int c = 0; c < 3; ++c) EXPECT_EQ(a.v[c][ka], b.v[c][kb]);
            EXPECT_EQ(a.fg[ka], b.fg[kb]);
            shadowed += a.v[0][ka] < 1;
            for (int c = 0; c < 3; ++c) sum[c] += double(a.fg[ka][c]) * a.v[c][ka];
        }
        // pixel() is the same sum, scaled.
        const Rgb e = estimator.pixel(grid, i, j);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(e[c], float(sum[c] * (estimator.scale() / 37)));
    }
    EXPECT_GT(shadowed, 0);  // some samples are in the shadow
}

}  // namespace
}  // namespace dlls
