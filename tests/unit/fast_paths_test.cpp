// The fast paths against the reference path: the ellipse kernel, the sheared shadow sweep,
// every quality level per region, progressive convergence, tiling and thread invariance.
#include <gtest/gtest.h>

#include <functional>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "render/levels/quality_levels.h"
#include "render/levels/reference_level.h"
#include "render/sampling/irradiance.h"
#include "render/shadows/hard_shadows.h"
#include "render/shadows/radial_sweep.h"
#include "render/shadows/shadow_sweep.h"
#include "render/state/render_state.h"
#include "render/unshadowed/gel_filter.h"
#include "scene/occluders.h"
#include "scene/scene.h"
#include "test_scene.h"

namespace dlls {
namespace {

using testing::sceneFrom;

// A smooth two-colour gel (converges fast under the reference, still coloured and varying).
std::shared_ptr<const Gel> gradientGel() {
    const int w = 32, h = 32;
    std::vector<float> rgb(size_t(w) * h * 3);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            float *t = &rgb[(size_t(j) * w + i) * 3];
            t[0] = 0.4f + 0.6f * float(i) / (w - 1);
            t[1] = 0.9f - 0.5f * float(j) / (h - 1);
            t[2] = 0.7f;
        }
    return std::make_shared<Gel>(w, h, std::move(rgb));
}

const char *kObjects =
    "<rect id='card' x='40' y='30' width='30' height='40' data-height='15'/>"
    "<circle id='float' cx='110' cy='70' r='14' data-height='5' data-elevation='10' opacity='0.6'/>"
    "<rect id='post' x='120' y='20' width='6' height='6' data-height='20'/>";

LightParams softLight() {
    LightParams p;
    p.textureRect = {0, 0, 160, 120};
    p.shadowDir = {1, 0.4};
    p.alphaS = 0.7;
    p.blurA = 3;
    p.blurB = 1.5;
    p.blurAngleDeg = 20;
    p.gelHeight = 40;
    return p;
}

struct Images {
    std::vector<float> e;
    int w, h;
};

Images renderLevel(const RenderInputs &in, Quality q, RenderState *state = nullptr,
                   PassReport *report = nullptr) {
    Images out{
        std::vector<float>(size_t(in.window.x1 - in.window.x0) * (in.window.y1 - in.window.y0) * 3),
        in.window.x1 - in.window.x0, in.window.y1 - in.window.y0};
    RenderState local;
    WorkCounters work;
    const PassReport r =
        dlls::renderLevel(state ? *state : local, in, q, out.e.data(), int64_t(out.w) * 3, work);
    if (report) *report = r;
    return out;
}

Images renderReference(const RenderInputs &in, int samples) {
    Images out{
        std::vector<float>(size_t(in.window.x1 - in.window.x0) * (in.window.y1 - in.window.y0) * 3),
        in.window.x1 - in.window.x0, in.window.y1 - in.window.y0};
    const IrradianceEstimator estimator(in.light, in.gel.get(), in.occluders.get(), samples,
                                        in.seed);
    EXPECT_TRUE(renderIrradiance(estimator, in.grid, in.window.x0, in.window.y0, in.window.x1,
                                 in.window.y1, out.e.data(), int64_t(out.w) * 3, 3, 2, nullptr));
    return out;
}

double relRmse(const Images &a, const Images &ref) {
    double err = 0, sum = 0;
    for (size_t i = 0; i < a.e.size(); ++i) {
        err += (a.e[i] - ref.e[i]) * double(a.e[i] - ref.e[i]);
        sum += ref.e[i] * double(ref.e[i]);
    }
    return std::sqrt(err / sum);
}

// Per region, from the reference and its unshadowed twin (same samples, so the ratio is the
// sampled visibility). Lit and umbra interiors exclude pixels within `margin` of another
// region and the light's own soft border (the blur band along the rectangle's edge, where a
// 1024-sample reference is itself ~1 % noisy).
struct RegionErrors {
    double maxLit = 0, maxUmbra = 0;
    size_t lit = 0, umbra = 0;
};
RegionErrors regionErrors(const Images &a, const Images &ref, const Images &unshadowed, int margin,
                          int border) {
    const int w = ref.w, h = ref.h;
    std::vector<int> cls(size_t(w) * h);  // 0 lit, 1 umbra, 2 other
    for (size_t p = 0; p < cls.size(); ++p) {
        const double v = ref.e[p * 3] / std::max(1e-9f, unshadowed.e[p * 3]);
        cls[p] = v > 0.9999 ? 0 : v < 1e-4 ? 1 : 2;
    }
    RegionErrors r;
    const int edge = std::max(margin, border);
    for (int j = edge; j < h - edge; ++j)
        for (int i = edge; i < w - edge; ++i) {
            const int c = cls[size_t(j) * w + i];
            bool interior = c != 2;
            for (int dj = -margin; dj <= margin && interior; ++dj)
                for (int di = -margin; di <= margin; ++di)
                    interior &= cls[size_t(j + dj) * w + i + di] == c;
            if (!interior) continue;
            double worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, double(std::abs(a.e[(size_t(j) * w + i) * 3 + k] -
                                                        ref.e[(size_t(j) * w + i) * 3 + k])));
            if (c == 0) {
                r.maxLit = std::max(r.maxLit, worst);
                ++r.lit;
            } else {
                r.maxUmbra = std::max(r.maxUmbra, worst);
                ++r.umbra;
            }
        }
    return r;
}

TEST(EllipseKernel, AreaMatchesTheEllipseAndIsSymmetric) {
    for (const auto &[a, b, deg] :
         {std::tuple{6.0, 2.5, 20.0}, {12.0, 12.0, 0.0}, {3.0, 1.0, 75.0}, {40.0, 9.0, 135.0}}) {
        const EllipseKernel k = EllipseKernel::build(a, b, deg);
        EXPECT_NEAR(k.totalWeight / (M_PI * a * b), 1, 0.02) << a << " " << b << " " << deg;
        // Point symmetry: row dy mirrors row -dy.
        double first = 0, second = 0;
        for (const auto &row : k.rows) {
            const double full = std::max(0, row.fullHi - row.fullLo + 1);
            double part = 0;
            for (const auto &t : row.partial) part += t.weight;
            (row.dy < 0 ? first : second) +=
                (full + part) * (row.dy < 0 ? 1 : (row.dy > 0 ? 1 : 0));
        }
        EXPECT_NEAR(first, second, 1e-3 * k.totalWeight);
    }
    // A degenerate (line) blur is widened, never empty.
    const EllipseKernel line = EllipseKernel::build(5, 0, 30);
    EXPECT_GT(line.totalWeight, 0);
}

// The filter's sums (and so F0 and its moments) do not depend on where the window starts:
// a long kernel over a wide noisy gel, the image filtered whole and as windows at odd offsets,
// compared bit for bit where they overlap. Texels span 30 octaves (dark glass beside clear):
// their float sums are not exact even in double.
TEST(FilteredGel, AWindowReadsTheSameBitsAsTheWholeImage) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> texels(size_t(97) * 61 * 3);
    for (float &v : texels) v = std::exp2(-30 * unit(random));
    const auto gel = std::make_shared<const Gel>(97, 61, std::move(texels));
    LightParams p = softLight();
    p.textureRect = {3.3, 1.7, 1900.1, 150.9};
    p.blurA = 320;  // 640 full taps per row, a minor axis below the coarse grid's threshold
    p.blurB = 2.5;
    p.blurAngleDeg = 0;
    const Light light = Light::derive(p);
    const PixelGrid grid{{0, 0}, 1};
    const FilteredGel whole(light, gel, grid, {0, 0, 1910, 160}, 2);
    ASSERT_EQ(whole.factor(), 1);
    for (const TileWindow window : {TileWindow{777, 13, 1401, 97}, TileWindow{1, 50, 523, 160},
                                    TileWindow{1333, 0, 1910, 41}}) {
        const FilteredGel part(light, gel, grid, window, 1);
        size_t differing = 0;
        for (int j = window.y0; j < window.y1; ++j)
            for (int i = window.x0; i < window.x1; ++i) {
                float a[9], b[9];
                whole.sample(i, j, a);
                part.sample(i, j, b);
                differing += std::memcmp(a, b, sizeof a) != 0;
            }
        EXPECT_EQ(differing, 0u) << window.x0 << "," << window.y0;
    }
}

// A fast "does the segment from p hit" against the exact one over a grid of receiver points:
// fewer than 2 % differ, and every difference is near an edge, where nearEdge(p, exact) finds
// a nearby segment whose exact answer differs.
template <class Fast, class Exact, class NearEdge>
void expectAgreementAwayFromEdges(Fast fast, Exact exact, NearEdge nearEdge) {
    int disagree = 0, total = 0, farDisagree = 0;
    for (double y = 0.25; y < 120; y += 1.1)
        for (double x = 0.25; x < 160; x += 1.3) {
            const Point2 p{x, y};
            const bool e = exact(p);
            ++total;
            if (fast(p) == e) continue;
            ++disagree;
            farDisagree += !nearEdge(p, e);
        }
    EXPECT_LT(double(disagree) / total, 0.02);
    EXPECT_EQ(farDisagree, 0);
}

// Whether moving p by `step` along either axis changes the exact answer.
template <class Exact>
bool shiftChanges(Exact exact, Point2 p, double step, bool answer) {
    for (const Vector2 d : {Vector2{1, 0}, Vector2{-1, 0}, Vector2{0, 1}, Vector2{0, -1}})
        if (exact(p + d * step) != answer) return true;
    return false;
}

TEST(ShadowSweep, AgreesWithTheExactSegmentTestAwayFromEdges) {
    const auto scene =
        sceneFrom("<path id='s' d='M30 20 L90 30 L70 90 L40 70 Z' data-height='10'/>");
    const OccluderSet set(*scene, 1.5);
    const OccluderMask &mask = *set.occluders()[0].mask;
    for (const Vector2 slope :
         {Vector2{1.2, 0.4}, Vector2{-0.3, 2.0}, Vector2{0.0, 0.0}, Vector2{-3, -3}}) {
        const ShadowSweep sweep(mask, slope);
        auto exact = [&](Point2 q) { return mask.segmentHits(q, q + slope * 10); };
        // Near the boundary: shifting the segment by 1 or 1.5 units along an axis (1.5 or 2.25
        // cells here, a cell or more across any edge) changes its answer. (The sweep's cells
        // are the 0.5 contour, up to half a cell from the true outline, and its digital line
        // wanders half a cell.)
        expectAgreementAwayFromEdges([&](Point2 p) { return sweep.hits(p, 0, 10); }, exact,
                                     [&](Point2 p, bool e) {
                                         return shiftChanges(exact, p, 1, e) ||
                                                shiftChanges(exact, p, 1.5, e);
                                     });
    }
}

// The classification passes see every penumbra's outer fringe: wherever the exact test hides
// 3 % of the emitter or more, some pass within the classification radius (the fringe gap,
// plus a pixel for the sweeps' digital lines) disagreed with the others. Interior emitter
// points alone leave such pixels unseen; the rim passes find them.
TEST(HardShadows, RimPassesFindEveryPenumbraFringe) {
    const auto scene = sceneFrom(
        "<rect id='post' x='70' y='40' width='12' height='12' "
        "data-height='30' data-elevation='5'/>");
    const OccluderSet set(*scene, 1);
    int missedByInteriorOnly = 0;
    for (const double alphaE : {0.0, 0.4}) {
        LightParams p = softLight();
        p.blurA = 14;
        p.blurB = 9;
        p.alphaE = alphaE;
        const Light light = Light::derive(p);
        const PixelGrid grid{{0, 0}, 1};
        const TileWindow window{0, 0, 160, 120};
        HardShadows interior(window), all(window);
        WorkCounters work;
        ASSERT_TRUE(interior.addPasses(light, set, grid, HardShadows::kRimPassesFrom, 1, work));
        ASSERT_TRUE(all.addPasses(light, set, grid, kClassifyPasses, 1, work));
        EXPECT_EQ(all.meanPasses(), HardShadows::kRimPassesFrom);  // the rim is not averaged
        const double width = HardShadows::penumbraWidthPixels(light, set, grid.scale);
        auto mixedNear = [](const HardShadows &h, int i, int j, int radius) {
            for (int y = std::max(0, j - radius); y <= std::min(119, j + radius); ++y)
                for (int x = std::max(0, i - radius); x <= std::min(159, i + radius); ++x)
                    if (h.mixed(x, y)) return true;
            return false;
        };
        const int radius = 1 + int(std::ceil(width / kClassifyPasses));
        int fringe = 0, missedByInterior = 0;  // (8 interior points miss some at alpha_e 0.4)
        for (int j = 0; j < 120; j += 2)
            for (int i = 0; i < 160; i += 2) {
                // The hidden fraction of the emitter at the pixel centre, on a polar grid.
                const Point2 q = grid.canvasFromPixel(i + 0.5, j + 0.5);
                int hidden = 0, total = 0;
                for (int r = 0; r < 12; ++r)
                    for (int a = 0; a < 48; ++a, ++total) {
                        const double rho = std::sqrt((r + 0.5) / 12), angle = 2 * M_PI * a / 48;
                        const Vector2 kappa =
                            light.kappaFromDisk({rho * std::cos(angle), rho * std::sin(angle)});
                        hidden += set.transmittance(q, light.slope(q, kappa), 0) < 1;
                    }
                const double fraction = double(hidden) / total;
                if (fraction < 0.03 || fraction > 0.97) continue;
                ++fringe;
                EXPECT_TRUE(mixedNear(all, i, j, radius))
                    << "alpha_e " << alphaE << " at " << i << ", " << j << ": " << fraction
                    << " hidden";
                missedByInterior += !mixedNear(interior, i, j, radius);
            }
        EXPECT_GT(fringe, 100);
        missedByInteriorOnly += missedByInterior;
    }
    EXPECT_GT(missedByInteriorOnly, 0);
}

TEST(RadialSweep, AgreesWithTheExactSegmentTestAwayFromEdges) {
    const auto scene =
        sceneFrom("<path id='s' d='M30 20 L90 30 L70 90 L40 70 Z' data-height='10'/>");
    const OccluderSet set(*scene, 1.5);
    const OccluderMask &mask = *set.occluders()[0].mask;
    // Emitter feet outside the shape (one face or two), inside it, and far away.
    // (No structured bindings: lambdas below capture them, which clang 14 refuses.)
    for (const std::pair<Point2, double> &emitter : {std::pair{Point2{140, 60}, 0.02},
                                                     {Point2{-20, -30}, 0.05},
                                                     {Point2{60, 50}, 0.03},
                                                     {Point2{5000, 900}, 0.001}}) {
        const Point2 c = emitter.first;
        const double a = emitter.second;
        const RadialSweep sweep(mask, c, a);
        auto end = [&](Point2 q, double z) { return c + (q - c) * (1 - z * a); };
        auto exact = [&](Point2 q) { return mask.segmentHits(end(q, 2), end(q, 10)); };
        expectAgreementAwayFromEdges(
            [&](Point2 p) { return sweep.hits(p, 2, 10); }, exact,
            [&](Point2 p, bool e) {
                // Within two cells of the boundary, or of a run's end (nearest-cell resampling
                // and run rounding each move an end by half a cell).
                const double dz = 2 / (mask.scale() * a * std::hypot(p.x - c.x, p.y - c.y));
                return shiftChanges(exact, p, 1.5, e) ||
                       mask.segmentHits(end(p, 2 - dz), end(p, 10 + dz)) != e ||
                       mask.segmentHits(end(p, 2 + dz), end(p, 10 - dz)) != e;
            });
    }
}

class FastPaths : public ::testing::Test {
  protected:
    // The scene, light and converged references are shared by the suite (1024 spp each).
    static void SetUpTestSuite() {
        shared_ = new Shared;
        Shared &s = *shared_;
        s.scene = sceneFrom(std::string("<rect width='160' height='120' fill='#ccc'/>") + kObjects);
        s.in.light = Light::derive(softLight());
        s.in.occluders = std::make_shared<OccluderSet>(*s.scene, 2.0);
        s.in.coarseOccluders = std::make_shared<OccluderSet>(*s.scene, 1.0);
        s.in.gel = gradientGel();
        s.in.grid = {{0, 0}, 2.0};
        s.in.window = {0, 0, 320, 240};
        s.in.threads = 2;
        s.in.seed = 5;
        s.reference = renderReference(s.in, 1024);
        RenderInputs flat = s.in;
        flat.occluders = nullptr;
        s.unshadowed = renderReference(flat, 1024);
    }
    static void TearDownTestSuite() {
        delete shared_;
        shared_ = nullptr;
    }
    FastPaths()
        : in_(shared_->in), reference_(shared_->reference), unshadowed_(shared_->unshadowed) {}

    struct Shared {
        std::shared_ptr<const Scene> scene;
        RenderInputs in;
        Images reference, unshadowed;
    };
    static inline Shared *shared_ = nullptr;
    RenderInputs in_;
    const Images &reference_, &unshadowed_;
};

TEST_F(FastPaths, EveryLevelAgainstTheReferencePerRegion) {
    struct Bound {
        Quality q;
        double rel, region;
        int margin;  // preview's half-resolution edges sit within ~2 output pixels
    };
    // Lit and umbra interiors within 1/255 at preview and final; draft only in total.
    const int border = 8;  // blur semi-axis 3 units = 6 px, plus 2
    for (const Bound b :
         {Bound{Quality::Draft, 0.06, 1.0, 2}, Bound{Quality::Preview, 0.05, 1.0 / 255, 4},
          Bound{Quality::Final, 0.01, 1.0 / 255, 2}}) {
        const Images img = renderLevel(in_, b.q);
        EXPECT_LT(relRmse(img, reference_), b.rel) << int(b.q);
        const RegionErrors r = regionErrors(img, reference_, unshadowed_, b.margin, border);
        EXPECT_GT(r.lit, 1000u);
        EXPECT_GT(r.umbra, 100u);
        EXPECT_LT(r.maxLit, b.region) << int(b.q);
        EXPECT_LT(r.maxUmbra, b.region) << int(b.q);
    }
}

// A lamp at finite distance (alpha_e > 0): every pass's rays fan out (RadialSweep).
TEST_F(FastPaths, FanRaysEveryLevelAgainstTheReferencePerRegion) {
    LightParams p = softLight();
    p.alphaE = 0.3;
    RenderInputs in = in_;
    in.light = Light::derive(p);
    const Images reference = renderReference(in, 1024);
    RenderInputs flat = in;
    flat.occluders = flat.coarseOccluders = nullptr;
    const Images unshadowed = renderReference(flat, 1024);
    for (const auto &[q, rel, region, margin] :
         {std::tuple{Quality::Preview, 0.05, 1.0 / 255, 4}, {Quality::Final, 0.01, 1.0 / 255, 2}}) {
        const Images img = renderLevel(in, q);
        EXPECT_LT(relRmse(img, reference), rel) << int(q);
        const RegionErrors r = regionErrors(img, reference, unshadowed, margin, 8);
        EXPECT_GT(r.lit, 1000u);
        EXPECT_GT(r.umbra, 100u);
        EXPECT_LT(r.maxLit, region) << int(q);
        EXPECT_LT(r.maxUmbra, region) << int(q);
    }
    // And the fan is continuous into parallel rays as alpha_e -> 0.
    LightParams nearly = softLight(), parallel = softLight();
    nearly.alphaE = 1e-9;
    RenderInputs a = in_, b = in_;
    a.light = Light::derive(parallel);
    b.light = Light::derive(nearly);
    for (Quality q : {Quality::Preview, Quality::Final})
        EXPECT_LT(relRmse(renderLevel(b, q), renderLevel(a, q)), 1e-3) << int(q);
}

TEST_F(FastPaths, UnshadowedLightMatchesTheReferenceWithoutObjects) {
    RenderInputs flat = in_;
    flat.occluders = flat.coarseOccluders = nullptr;
    // Preview and final filter the gel at full resolution; draft twice coarser.
    const Images fast = renderLevel(flat, Quality::Preview);
    EXPECT_LT(relRmse(fast, unshadowed_), 0.004);
    EXPECT_LT(relRmse(renderLevel(flat, Quality::Draft), unshadowed_), 0.006);
    // Exactly zero beside the footprint: a rect in the middle leaves the border dark.
    LightParams p = softLight();
    p.textureRect = {60, 40, 40, 30};
    flat.light = Light::derive(p);
    const Images small = renderLevel(flat, Quality::Preview);
    EXPECT_EQ(small.e[0], 0.0f);
    EXPECT_GT(small.e[(size_t(110) * small.w + 160) * 3], 0.5f);
}

// The same inputs without the (costly) references.
class FastPathsNoReference : public ::testing::Test {
  protected:
    FastPathsNoReference() {
        scene_ = sceneFrom(std::string("<rect width='160' height='120' fill='#ccc'/>") + kObjects);
        in_.light = Light::derive(softLight());
        in_.occluders = std::make_shared<OccluderSet>(*scene_, 2.0);
        in_.coarseOccluders = std::make_shared<OccluderSet>(*scene_, 1.0);
        in_.gel = gradientGel();
        in_.grid = {{0, 0}, 2.0};
        in_.window = {0, 0, 320, 240};
        in_.threads = 2;
        in_.seed = 5;
    }
    std::shared_ptr<const Scene> scene_;
    RenderInputs in_;
};

// A oneShot call filters the gel and composes E0 band by band instead of keeping the
// full-window filter (final: E0 first, then the penumbra samples, then the ratio in place): the
// same bits, for suns and lamps, sharp and wide blurs (the latter on the filter's coarser
// grid), with and without a gel, whole windows and odd ones.
TEST_F(FastPathsNoReference, OneShotBandsAreTheSameBitsAsTheKeptFilter) {
    LightParams lamp = softLight(), wide = softLight(), sharp = softLight();
    lamp.alphaE = 0.3;
    wide.blurA = 20;
    wide.blurB = 12;
    wide.alphaE = 0.15;
    sharp.blurA = sharp.blurB = 0;
    for (const LightParams &p : {softLight(), lamp, wide, sharp})
        for (bool gel : {true, false})
            for (const TileWindow &window :
                 {TileWindow{0, 0, 320, 240}, TileWindow{13, 7, 301, 233}})
                for (Quality q : {Quality::Draft, Quality::Preview, Quality::Final}) {
                    RenderInputs kept = in_;
                    kept.light = Light::derive(p);
                    kept.window = window;
                    if (!gel) kept.gel = nullptr;
                    RenderInputs once = kept;
                    once.oneShot = true;
                    const Images a = renderLevel(kept, q), b = renderLevel(once, q);
                    ASSERT_EQ(std::memcmp(a.e.data(), b.e.data(), a.e.size() * 4), 0)
                        << "blur " << p.blurA << " alpha_e " << p.alphaE << " gel " << gel
                        << " window x0 " << window.x0 << " level " << int(q);
                }
}

// The levels sit side by side behind renderLevel: Reference through it is the per-pixel
// estimator itself (64 samples a pixel: the yardstick, computed here without the level), not
// a final render.
TEST_F(FastPathsNoReference, RenderLevelReachesEveryLevelTheReferenceIncluded) {
    RenderInputs in = in_;
    in.window = {100, 60, 180, 120};
    // Uncapped, the reference is the estimator refining each pixel to its target; capped, the
    // estimator at that count; both bit for bit.
    const Images reference = renderLevel(in, Quality::Reference);
    Images refined{std::vector<float>(reference.e.size()), reference.w, reference.h};
    const IrradianceEstimator estimator(in.light, in.gel.get(), in.occluders.get(), 1, in.seed);
    const IrradianceEstimator::Refinement target = referenceRefinement(in);
    EXPECT_TRUE(renderIrradiance(estimator, in.grid, in.window.x0, in.window.y0, in.window.x1,
                                 in.window.y1, refined.e.data(), int64_t(refined.w) * 3, 3, 2,
                                 nullptr, &target));
    ASSERT_EQ(std::memcmp(reference.e.data(), refined.e.data(), reference.e.size() * 4), 0);
    RenderInputs capped = in;
    capped.sampleCap = 96;
    ASSERT_EQ(std::memcmp(renderLevel(capped, Quality::Reference).e.data(),
                          renderReference(capped, 96).e.data(), reference.e.size() * 4),
              0);
    // (A pixel the default count already settles is the estimator at that count.)
    const Images fixedCount =
        renderReference(in, defaultSamples(Quality::Reference, in.light.hasBlur()));
    size_t same = 0;
    for (size_t k = 0; k < reference.e.size(); ++k) same += reference.e[k] == fixedCount.e[k];
    EXPECT_GT(same, reference.e.size() / 4);
    EXPECT_LT(same, reference.e.size());
    const Images draft = renderLevel(in, Quality::Draft),
                 preview = renderLevel(in, Quality::Preview),
                 final = renderLevel(in, Quality::Final);
    for (const Images *a : {&draft, &preview, &final}) {
        for (const Images *b : {&draft, &preview, &final, &reference}) {
            if (a == b) continue;
            EXPECT_NE(std::memcmp(a->e.data(), b->e.data(), a->e.size() * 4), 0);
        }
    }
}

// A state writes the best shadow ratio it holds: a preview of a light it has rendered at final
// shows the final's image (not a worse one), and a fresh preview is the preview.
TEST_F(FastPathsNoReference, AStateNeverWritesWorseThanItHolds) {
    RenderState state;
    const Images final = renderLevel(in_, Quality::Final, &state);
    const Images after = renderLevel(in_, Quality::Preview, &state);
    EXPECT_EQ(std::memcmp(final.e.data(), after.e.data(), final.e.size() * 4), 0);
    const Images fresh = renderLevel(in_, Quality::Preview);
    EXPECT_NE(std::memcmp(fresh.e.data(), after.e.data(), fresh.e.size() * 4), 0);
}

// Sharp shadows' preview is a smaller final on the same full-resolution passes: a final after it
// on the same state adds the passes it lacks, classifies and samples again, and writes the bits a
// fresh final writes; the preview itself samples the edges (it differs from the coarse passes'
// interpolation, which a blurred light keeps).
TEST_F(FastPathsNoReference, ASharpPreviewIsAFinalsFirstPasses) {
    LightParams p = softLight();
    p.blurA = p.blurB = 0;
    RenderInputs in = in_;
    in.light = Light::derive(p);
    RenderState state;
    PassReport report;
    const Images preview = renderLevel(in, Quality::Preview, &state, &report);
    EXPECT_EQ(report.hardPasses, kPreviewPasses);
    EXPECT_GT(report.penumbraPixels, 0u);
    EXPECT_EQ(report.penumbraSamples, kSharpPreviewSamples);
    const Images final = renderLevel(in, Quality::Final, &state, &report);
    EXPECT_EQ(report.hardPasses, kClassifyPasses);
    const Images fresh = renderLevel(in, Quality::Final);
    EXPECT_EQ(std::memcmp(final.e.data(), fresh.e.data(), final.e.size() * 4), 0);
    EXPECT_NE(std::memcmp(final.e.data(), preview.e.data(), final.e.size() * 4), 0);
    // Blurred by more than kSharpPenumbraPixels, the preview keeps the coarse passes.
    RenderState blurred;
    renderLevel(in_, Quality::Preview, &blurred, &report);
    EXPECT_EQ(report.penumbraPixels, 0u);
}

// A drag reuses one state: the sweeps' tables and the replaced gel filter's buffers are
// recycled from frame to frame. Every frame must be the image a fresh state renders.
TEST_F(FastPathsNoReference, ADragsFramesAreTheImagesOfFreshStates) {
    for (double alphaE : {0.0, 0.3})
    for (const bool sharp : {false, true})
        for (Quality q : {Quality::Draft, Quality::Preview}) {
            RenderState dragged;
            LightParams p = softLight();
            p.alphaE = alphaE;
            if (sharp) p.blurA = p.blurB = 0;
            for (int frame = 0; frame < 6; ++frame) {
                // Shadow turned, rect moved, blur grown: each frame changes what it keys on.
                const double turn = 0.05 * frame;
                p.shadowDir = {std::cos(turn), 0.4 + std::sin(turn)};
                if (frame % 3 == 1) p.textureRect.x += 1.5;
                if (frame % 3 == 2) p.blurA *= 1.1;
                RenderInputs in = in_;
                in.light = Light::derive(p);
                const Images kept = renderLevel(in, q, &dragged), fresh = renderLevel(in, q);
                ASSERT_EQ(std::memcmp(kept.e.data(), fresh.e.data(), kept.e.size() * 4), 0)
                    << "alpha_e " << alphaE << " sharp " << sharp << " level " << int(q)
                    << " frame " << frame;
            }
        }
}

TEST_F(FastPathsNoReference, EachLevelIsThreadInvariantAndWindowSplitInvariant) {
    LightParams sharp = softLight();
    sharp.blurA = sharp.blurB = 0;  // (its preview samples edges: kSharpPenumbraPixels)
    for (const LightParams &light : {softLight(), sharp})
    for (Quality q : {Quality::Draft, Quality::Preview, Quality::Final}) {
        RenderInputs whole = in_;
        whole.light = Light::derive(light);
        RenderInputs one = whole;
        one.threads = 1;
        const Images a = renderLevel(whole, q), b = renderLevel(one, q);
        EXPECT_EQ(std::memcmp(a.e.data(), b.e.data(), a.e.size() * 4), 0) << int(q);
        // Odd windows, stitched.
        Images stitched{std::vector<float>(a.e.size()), a.w, a.h};
        const int xs[] = {0, 77, 203, 320}, ys[] = {0, 61, 240};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 2; ++j) {
                RenderInputs part = whole;
                part.window = {xs[i], ys[j], xs[i + 1], ys[j + 1]};
                const Images piece = renderLevel(part, q);
                for (int y = 0; y < piece.h; ++y)
                    std::memcpy(&stitched.e[(size_t(ys[j] + y) * a.w + xs[i]) * 3],
                                &piece.e[size_t(y) * piece.w * 3], size_t(piece.w) * 12);
            }
        // Float rounding of the blur filter's prefix sums at most (dlls_render.h).
        double worst = 0;
        for (size_t k = 0; k < a.e.size(); ++k)
            worst = std::max(worst,
                             double(std::abs(a.e[k] - stitched.e[k])) / (1e-2 + std::abs(a.e[k])));
        EXPECT_LT(worst, 1e-5) << int(q);
    }
}

TEST_F(FastPaths, ProgressiveErrorFallsMonotonicallyToTheReference) {
    RenderState state;
    RenderInputs in = in_;
    in.sampleCap = 256;
    in.passBudgetMicros = 1;  // one unit of work per pass: the finest sequence of estimates
    Images img{std::vector<float>(reference_.e.size()), reference_.w, reference_.h};
    double previous = 1e9;
    int passes = 0;
    PassReport report;
    for (; passes < 2000 && !report.converged; ++passes) {
        WorkCounters work;
        report = state.advance(in, img.e.data(), int64_t(img.w) * 3, work);
        const double e = relRmse(img, reference_);
        EXPECT_LE(e, previous * 1.02 + 1e-5) << "pass " << report.pass;
        previous = std::min(previous, e);
        EXPECT_EQ(report.pass, passes + 1);
    }
    EXPECT_TRUE(report.converged);
    EXPECT_GT(passes, 17);  // preview, 16 full-resolution passes, classification, samples
    EXPECT_LT(previous, 0.006);
    // A converged state does no more work.
    WorkCounters work;
    state.advance(in, img.e.data(), int64_t(img.w) * 3, work);
    EXPECT_EQ(work.penumbraSamples, 0u);
    EXPECT_EQ(work.hardPasses, 0u);
}

TEST_F(FastPathsNoReference, ProgressiveConvergesToOneImageWhateverTheThreadsAndPasses) {
    // One unit per pass on one thread against full passes on three: the batches (which tiles,
    // how many samples, their error sums) depend on the state alone, so the converged images
    // agree bit for bit.
    auto converge = [&](int threads, int budgetMicros) {
        RenderState state;
        RenderInputs in = in_;
        in.threads = threads;
        in.passBudgetMicros = budgetMicros;
        in.sampleCap = 128;
        Images img{std::vector<float>(size_t(320) * 240 * 3), 320, 240};
        PassReport report;
        for (int pass = 0; pass < 5000 && !report.converged; ++pass) {
            WorkCounters work;
            report = state.advance(in, img.e.data(), int64_t(img.w) * 3, work);
        }
        EXPECT_TRUE(report.converged);
        EXPECT_GT(report.penumbraSamples, 64);
        return img;
    };
    const Images a = converge(1, 1), b = converge(3, 30000);
    EXPECT_EQ(std::memcmp(a.e.data(), b.e.data(), a.e.size() * 4), 0);
}

TEST_F(FastPathsNoReference, PassesGroupUnitsByTheInjectedClockAlone) {
    // The scheduler reads time only through RenderInputs::clock. A clock that never moves fits
    // every unit into the first pass; one that jumps by a second at every reading fits one unit
    // per pass; a clock that ticks 1 ms per reading groups units the same way every run. The
    // converged image is the same bits whatever the grouping.
    struct Run {
        std::vector<std::pair<int, int>> passes;  // hard passes, penumbra samples shown
        Images img{std::vector<float>(size_t(320) * 240 * 3), 320, 240};
    };
    auto converge = [&](std::function<double()> clock) {
        Run run;
        RenderState state;
        RenderInputs in = in_;
        in.sampleCap = 128;
        in.clock = std::move(clock);
        PassReport report;
        for (int pass = 0; pass < 5000 && !report.converged; ++pass) {
            WorkCounters work;
            report = state.advance(in, run.img.e.data(), int64_t(run.img.w) * 3, work);
            run.passes.emplace_back(report.hardPasses, report.penumbraSamples);
        }
        EXPECT_TRUE(report.converged);
        return run;
    };
    const Run frozen = converge([] { return 0.0; });
    EXPECT_EQ(frozen.passes.size(), 1u);
    double t = 0;
    const Run jumping = converge([&t] { return t += 1e6; });
    EXPECT_GT(jumping.passes.size(), 20u);
    for (size_t k = 1; k < jumping.passes.size(); ++k)  // each pass adds to the last
        EXPECT_GE(jumping.passes[k].second, jumping.passes[k - 1].second) << k;
    double u = 0, v = 0;
    const Run ticking = converge([&u] { return u += 1000; });
    const Run again = converge([&v] { return v += 1000; });
    EXPECT_EQ(ticking.passes, again.passes);
    EXPECT_GT(ticking.passes.size(), 1u);
    EXPECT_LT(ticking.passes.size(), jumping.passes.size());
    for (const Run *r : {&jumping, &ticking})
        EXPECT_EQ(std::memcmp(frozen.img.e.data(), r->img.e.data(), frozen.img.e.size() * 4), 0);
}

TEST_F(FastPathsNoReference, APreviewThatWouldOverrunItsPassShowsTheDraftFirst) {
    RenderState state;
    RenderInputs in = in_;
    Images img{std::vector<float>(size_t(320) * 240 * 3), 320, 240};
    auto pass = [&] {
        WorkCounters work;
        return state.advance(in, img.e.data(), int64_t(img.w) * 3, work);
    };
    // Nothing timed yet: the first pass shows the whole preview (and, one unit per pass, only
    // that).
    in.passBudgetMicros = 1;
    EXPECT_EQ(pass().hardPasses, kPreviewPasses);
    // A shadow drag under a budget no preview fits: the draft's central pass, then the rest.
    LightParams p = softLight();
    p.shadowDir = {0.6, 0.9};
    in.light = Light::derive(p);
    EXPECT_EQ(pass().hardPasses, 1);
    // Then the rest in one unit (after storing E0, itself a unit), never 2-7 passes.
    int shown = 1;
    for (int k = 0; k < 3 && shown == 1; ++k) shown = pass().hardPasses;
    EXPECT_EQ(shown, kPreviewPasses);
    // Under a budget it fits: whole again.
    p.shadowDir = {1, -0.2};
    in.light = Light::derive(p);
    in.passBudgetMicros = 1000000;
    const PassReport whole = pass();
    EXPECT_EQ(whole.pass, 1);
    EXPECT_GE(whole.hardPasses, kPreviewPasses);
}

TEST_F(FastPathsNoReference, ExtremeLightsStayFinite) {
    for (const auto &[alphaS, alphaE, blur] : {std::tuple{1e-4, 0.0, 3.0},
                                               {1.0, 0.0, 0.0},
                                               {0.7, 0.999, 2.0},
                                               {0.7, 0.5, 1e-9},
                                               {0.05, 0.9, 40.0}}) {
        LightParams p = softLight();
        p.alphaS = alphaS;
        p.alphaE = alphaE;
        p.blurA = blur;
        p.blurB = blur / 2;
        RenderInputs in = in_;
        in.light = Light::derive(p);
        for (Quality q : {Quality::Draft, Quality::Preview, Quality::Final}) {
            const Images img = renderLevel(in, q);
            for (float v : img.e)
                ASSERT_TRUE(std::isfinite(v) && v >= 0) << alphaS << " " << alphaE << " " << blur;
        }
    }
}

TEST_F(FastPathsNoReference, ContinuousAsTheBlurVanishes) {
    LightParams sharp = softLight(), tiny = softLight();
    sharp.blurA = sharp.blurB = 0;
    tiny.blurA = 1e-6;
    tiny.blurB = 1e-6;
    RenderInputs a = in_, b = in_;
    a.light = Light::derive(sharp);
    b.light = Light::derive(tiny);
    a.sampleCap = b.sampleCap = 256;  // equal sampling, so only the blur differs
    for (Quality q : {Quality::Draft, Quality::Preview, Quality::Final}) {
        const Images ia = renderLevel(a, q), ib = renderLevel(b, q);
        EXPECT_LT(relRmse(ib, ia), 0.01) << int(q);
    }
    RenderInputs fa = a, fb = b;
    fa.occluders = fb.occluders = fa.coarseOccluders = fb.coarseOccluders = nullptr;
    EXPECT_LT(relRmse(renderLevel(fb, Quality::Final), renderLevel(fa, Quality::Final)), 1e-4);
}

}  // namespace
}  // namespace dlls
