// Hard-shadow passes through one occluder field (render/shadows/field_shadow_pass.h) against the
// exact segment test (a yardstick that shares none of their code), against the per-object sweeps,
// under window splits and thread counts (bit for bit), with partial objects multiplying once
// per object, and with memory that does not grow with the number of resting objects.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "light/light_params.h"
#include "render/base/work_counters.h"
#include "render/scene_render.h"
#include "render/shadows/field_shadow_pass.h"
#include "render/shadows/hard_shadows.h"
#include "render/shadows/occluder_field.h"
#include "scene/occluders.h"
#include "test_scene.h"

namespace dlls {
namespace {

using testing::sceneFrom;

// About 120 objects of every kind: opaque, translucent, floating, turned, overlapping.
std::string mixedObjects() {
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> x(0, 300), y(0, 200), size(3, 18), height(1, 12),
        angle(0, 180);
    std::ostringstream svg;
    for (int k = 0; k < 120; ++k) {
        const double cx = x(random), cy = y(random), w = size(random), h = size(random);
        svg << "<rect x='" << cx - w / 2 << "' y='" << cy - h / 2 << "' width='" << w
            << "' height='" << h << "' transform='rotate(" << angle(random) << " " << cx << " "
            << cy << ")' data-height='" << height(random) << "'";
        if (k % 4 == 1) svg << " opacity='0.5'";
        if (k % 5 == 2) svg << " data-elevation='3'";
        svg << "/>";
    }
    svg << "<circle cx='150' cy='100' r='25' data-height='6' opacity='0.7'/>";
    return svg.str();
}

Light sun(const Scene &scene, Vector2 direction, double alphaS, double blur = 0,
          double alphaE = 0) {
    LightParams p;
    p.alphaE = alphaE;
    p.shadowDir = direction;
    p.alphaS = alphaS;
    p.blurA = blur;
    p.blurB = blur * 0.6;
    p.blurAngleDeg = 25;
    p.textureRect = {0, 0, 300, 200};
    return deriveForScene(p, scene);
}

// The mean visibility of `passes` passes over `region`, field or sweeps, on `threads` threads.
std::vector<float> visibility(const Light &light, const OccluderSet &set, const PixelGrid &grid,
                              const TileWindow &region, int passes, bool field, int threads) {
    HardShadows shadows(region);
    shadows.setFieldPasses(field, 0);
    WorkCounters work;
    EXPECT_TRUE(shadows.addPasses(light, set, grid, passes, threads, work));
    std::vector<float> v;
    for (int j = region.y0; j < region.y1; ++j)
        for (int i = region.x0; i < region.x1; ++i) v.push_back(shadows.visibility(i, j));
    return v;
}

const std::vector<Vector2> kDirections{{1, 0.7}, {-1, 0.3}, {0.2, 1}, {-0.4, -1}, {1, -1}};

// Pixels where one pass (pixel centre, no blur) disagrees with the exact segment test, and those
// of them away from every edge of the exact shadow (its value constant within two pixels).
struct Misses {
    int all = 0, inside = 0, shadowed = 0;
};
Misses missesOf(const std::vector<float> &v, const std::vector<double> &truth, int w, int h) {
    Misses m;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const size_t q = size_t(j) * w + i;
            m.shadowed += truth[q] < 1;
            if (std::abs(v[q] - truth[q]) < 1e-4) continue;
            ++m.all;
            bool edge = false;
            for (int dj = -2; dj <= 2 && !edge; ++dj)
                for (int di = -2; di <= 2 && !edge; ++di) {
                    const int ii = std::clamp(i + di, 0, w - 1), jj = std::clamp(j + dj, 0, h - 1);
                    edge = truth[size_t(jj) * w + ii] != truth[q];
                }
            m.inside += !edge;
        }
    return m;
}

// One pass at the pixel centres (the emitter's centre) by the exact segment test: w x h pixels.
std::vector<double> exactPass(const OccluderSet &set, const Light &light, const PixelGrid &grid,
                              int w, int h) {
    std::vector<double> truth(size_t(w) * h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const Point2 p = grid.canvasFromPixel(i + 0.5, j + 0.5);
            truth[size_t(j) * w + i] = set.transmittance(p, light.slope(p, {0, 0}));
        }
    return truth;
}

TEST(FieldShadows, OnePassMissesTheExactTestNoMoreThanTheSweepsDo) {
    // The digital lines of both place a ray within a cell of its true line: both miss the exact
    // test at edges (and at a ray grazing a corner); the field no more often.
    const auto scene = sceneFrom(mixedObjects(), 300, 200);
    const OccluderSet binary(*scene, 2.0, false), exact(*scene, 2.0, true);
    const PixelGrid grid{{0, 0}, 2.0};
    const TileWindow region{0, 0, 600, 400};
    for (const double alphaE : {0.0, 0.4})
    for (const Vector2 direction : kDirections)
        for (const double alphaS : {0.9, 0.5}) {
            const Light light = sun(*scene, direction, alphaS, 0, alphaE);
            const std::vector<double> truth = exactPass(exact, light, grid, 600, 400);
            const Misses field =
                missesOf(visibility(light, binary, grid, region, 1, true, 2), truth, 600, 400);
            const Misses sweeps =
                missesOf(visibility(light, binary, grid, region, 1, false, 2), truth, 600, 400);
            SCOPED_TRACE(::testing::Message() << direction.x << "," << direction.y << " alpha_s "
                                            << alphaS << " alpha_e " << alphaE << ": field " << field.all << " ("
                                            << field.inside << " inside), sweeps " << sweeps.all
                                            << " (" << sweeps.inside << ")");
            EXPECT_GT(field.shadowed, 20000);
            EXPECT_LT(field.all, field.shadowed / 8);
            // (Converging rays: the field's lines fan from the centre, the sweeps' faces are
            // resampled; within a fifth of each other.)
            EXPECT_LE(field.all, sweeps.all + sweeps.all / (alphaE > 0 ? 5 : 10) + 20);
            EXPECT_LE(field.inside, sweeps.inside + 8);
        }
}

TEST(FieldShadows, AgreeWithThePerObjectSweeps) {
    const auto scene = sceneFrom(mixedObjects(), 300, 200);
    const OccluderSet set(*scene, 1.0, false);
    const PixelGrid grid{{0, 0}, 1.0};
    const TileWindow region{0, 0, 300, 200};
    for (const double alphaE : {0.0, 0.4})
    for (const Vector2 direction : kDirections) {
        const Light light = sun(*scene, direction, 0.6, 2.5, alphaE);
        const std::vector<float> field = visibility(light, set, grid, region, 16, true, 2);
        const std::vector<float> sweeps = visibility(light, set, grid, region, 16, false, 2);
        double sumField = 0, sumSweeps = 0;
        int far = 0;
        for (size_t q = 0; q < field.size(); ++q) {
            sumField += field[q];
            sumSweeps += sweeps[q];
            far += std::abs(field[q] - sweeps[q]) > 0.25f;
        }
        const double n = double(field.size());
        // (Converging rays: the sweeps resample each object on faces around the centre, the
        // field walks lines through it; their digital errors differ more.)
        const bool lamp = alphaE > 0;
        EXPECT_NEAR(sumField / n, sumSweeps / n, lamp ? 0.008 : 0.004)
            << direction.x << "," << direction.y << " alpha_e " << alphaE;
        EXPECT_LT(far, int(field.size()) / (lamp ? 55 : 100))
            << direction.x << "," << direction.y << " alpha_e " << alphaE;
    }
}

TEST(FieldShadows, TheSameBitsWhateverTheWindowSplitAndThreads) {
    const auto scene = sceneFrom(mixedObjects(), 300, 200);
    const OccluderSet set(*scene, 1.0, false);
    const PixelGrid grid{{-3.25, 1.5}, 1.0};
    const TileWindow whole{0, 0, 300, 200};
    for (const double alphaE : {0.0, 0.5})
    for (const Vector2 direction : {Vector2{1, 0.7}, Vector2{-0.3, -1}}) {
        const Light light = sun(*scene, direction, 0.5, 2, alphaE);
        const std::vector<float> one = visibility(light, set, grid, whole, 16, true, 1);
        EXPECT_EQ(visibility(light, set, grid, whole, 16, true, 2), one);
        for (const TileWindow tile : {TileWindow{0, 0, 137, 91}, TileWindow{137, 91, 300, 200},
                                      TileWindow{40, 150, 41, 151}}) {
            const std::vector<float> part = visibility(light, set, grid, tile, 16, true, 2);
            for (int j = tile.y0; j < tile.y1; ++j)
                for (int i = tile.x0; i < tile.x1; ++i)
                    ASSERT_EQ(part[size_t(j - tile.y0) * (tile.x1 - tile.x0) + (i - tile.x0)],
                              one[size_t(j) * 300 + i])
                        << i << "," << j;
        }
    }
}

TEST(FieldShadows, PartialObjectsMultiplyOncePerObject) {
    // A long translucent bar along the light: every ray through it crosses many of its cells.
    const auto scene = sceneFrom(
        "<rect x='20' y='40' width='120' height='10' data-height='30' opacity='0.5'/>"
        "<rect x='20' y='80' width='120' height='10' data-height='30' opacity='0.5'/>"
        "<rect x='20' y='84' width='120' height='10' data-height='30' opacity='0.5'/>",
        200, 120);
    const OccluderSet set(*scene, 1.0, false);
    const PixelGrid grid{{0, 0}, 1.0};
    const TileWindow region{0, 0, 200, 120};
    const Light light = sun(*scene, {1, 0}, 0.7);
    const std::vector<float> v = visibility(light, set, grid, region, 1, true, 2);
    auto at = [&](int i, int j) { return v[size_t(j) * 200 + i]; };
    // Shadows fall toward +x, 30 tan(theta) = 30.6 units beyond each bar's end at x = 140.
    EXPECT_NEAR(at(30, 45), 0.5f, 1e-6);    // under one bar, in its own shadow
    EXPECT_NEAR(at(150, 45), 0.5f, 1e-6);   // beyond it
    EXPECT_NEAR(at(150, 87), 0.25f, 1e-6);  // where two bars' shadows overlap
    EXPECT_NEAR(at(150, 82), 0.5f, 1e-6);
    EXPECT_EQ(at(10, 45), 1.0f);   // toward the light: lit
    EXPECT_EQ(at(190, 45), 1.0f);  // past the shadow's end
}

TEST(FieldShadows, ALampFarFromItsObjectsSweepsThemInstead) {
    // The lamp's centre is over the view; one object lies 4.5 million cells away, which would
    // space the field's lines for that distance: the passes sweep each object instead (the
    // sweeps' bits exactly). Without the far object the field is walked (other bits).
    const std::string near = "<rect x='100' y='60' width='40' height='30' data-height='12'/>"
                             "<circle cx='200' cy='120' r='20' data-height='8'/>";
    const std::string far = "<rect x='4500000' y='50' width='10' height='10' data-height='3'/>";
    const PixelGrid grid{{0, 0}, 1.0};
    const TileWindow region{0, 0, 300, 200};
    for (const bool withFar : {true, false}) {
        const auto scene = sceneFrom(near + (withFar ? far : ""), 4600000, 200);
        const OccluderSet set(*scene, 1.0, false);
        LightParams p;
        p.shadowDir = {1, 0.5};
        p.alphaS = 0.95;
        p.alphaE = 0.5;
        p.textureRect = {0, 0, 300, 200};
        const Light light = deriveForScene(p, *scene);
        const std::vector<float> field = visibility(light, set, grid, region, 4, true, 2);
        const std::vector<float> sweeps = visibility(light, set, grid, region, 4, false, 2);
        if (withFar)
            EXPECT_EQ(field, sweeps);
        else
            EXPECT_NE(field, sweeps);
    }
}

TEST(FieldShadows, RestingObjectsAddNoMemory) {
    // 2000 opaque resting objects, stacked and side by side: the field keeps one occluder per
    // cell for all of them; floating and partial ones are listed.
    std::ostringstream svg;
    for (int k = 0; k < 2000; ++k)
        svg << "<rect x='" << (k * 7) % 190 << "' y='" << (k * 13) % 110
            << "' width='9' height='9' data-height='" << 1 + k % 7 << "'/>";
    const auto resting = sceneFrom(svg.str(), 200, 120);
    const OccluderSet set(*resting, 1.0, false);
    const PixelGrid grid{{0, 0}, 1.0};
    const TileWindow box{0, 0, 200, 120};
    const OccluderField field(set, grid, box, 2);
    EXPECT_EQ(field.bytes(), size_t(200 * 120) * 8 + 4);
    size_t covered = 0;
    for (int j = 0; j < 120; ++j)
        for (int i = 0; i < 200; ++i) {
            covered += field.tallestOpaque(i, j) != OccluderField::kNone;
            EXPECT_TRUE(field.others(i, j).empty());
        }
    EXPECT_GT(covered, 20000u);
    // The tallest stands for the others: its top is the highest over the cell.
    const uint32_t o = field.tallestOpaque(100, 60);
    ASSERT_NE(o, OccluderField::kNone);
    for (const Occluder &other : set.occluders()) {
        if (other.mask->binaryAt(grid.canvasFromPixel(100.5, 60.5))) {
            EXPECT_LE(other.top, set.occluders()[o].top);
        }
    }
    const auto floating = sceneFrom(
        "<rect x='10' y='10' width='20' height='20' data-height='5' data-elevation='2'/>"
        "<rect x='15' y='15' width='20' height='20' data-height='5' opacity='0.4'/>",
        200, 120);
    const OccluderSet listed(*floating, 1.0, false);
    const OccluderField both(listed, grid, box, 1);
    EXPECT_EQ(both.others(20, 20).size(), 2u);
    EXPECT_EQ(both.tallestOpaque(20, 20), OccluderField::kNone);
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

// Shaped tops: the field's per-cell tops and the sweeps' fallback (each pixel's ray against the
// solid) both agree with the exact test, one pass at the pixel centres, away from the edges.
TEST(FieldShadows, ShapedTopsCastTheirSolidsShadowInTheFieldAndInTheFallback) {
    const auto scene = testing::sceneFrom(
        "<circle cx='70' cy='80' r='30' data-height='30' data-profile='dome'/>"
        "<rect x='150' y='40' width='60' height='50' data-height='10' data-profile='bevel 12'/>"
        "<rect x='160' y='120' width='80' height='40' data-height='8'"
        " data-profile='plane 0.1 200'/>",
        300, 200);
    const OccluderSet set(*scene, 2.0, true);
    const PixelGrid grid{{0, 0}, 2.0};
    const TileWindow region{0, 0, 600, 400};
    for (const double alphaE : {0.0, 0.4})
        for (const Vector2 direction : kDirections) {
            const Light light = sun(*scene, direction, 0.6, 0, alphaE);
            const std::vector<double> truth = exactPass(set, light, grid, 600, 400);
            const Misses field =
                missesOf(visibility(light, set, grid, region, 1, true, 2), truth, 600, 400);
            const Misses fallback =
                missesOf(visibility(light, set, grid, region, 1, false, 2), truth, 600, 400);
            SCOPED_TRACE(::testing::Message()
                         << direction.x << "," << direction.y << " alpha_e " << alphaE << ": field "
                         << field.all << " (" << field.inside << " inside), fallback "
                         << fallback.all << " (" << fallback.inside << ")");
            EXPECT_GT(field.shadowed, 8000);
            EXPECT_LT(field.all, field.shadowed / 20);
            EXPECT_LE(field.inside, 8);
            EXPECT_EQ(fallback.all, 0);  // the same exact test, pixel by pixel
        }
}

}  // namespace
}  // namespace dlls
