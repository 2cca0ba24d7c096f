// Every quality level against exact shadows that share none of the renderer's occluder code:
// analytic prisms (tests/unit/exact_geometry.h), each pixel's shadowed area clipped exactly per
// emitter point. 320 x 240 canvases at one pixel per unit, white gel, exact normalization.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "exact_geometry.h"
#include "render/base/quality.h"
#include "render/levels/quality_levels.h"
#include "render/sampling/irradiance.h"
#include "render/state/render_state.h"
#include "scene/occluders.h"
#include "test_scene.h"

namespace dlls {
namespace {

constexpr int kW = 320, kH = 240;

struct Case {
    std::string name, svg;
    std::vector<exact::Prism> prisms;
    double alphaS = 0.7, blurA = 0, blurB = 0, blurDeg = 0, alphaE = 0, gelHeight = 100;
    Vector2 dir{1, 0.5};
    // Relative RMSE bounds of the levels (reference, final, preview, draft).
    double bounds[4] = {0.005, 0.01, 0.05, 0.10};
};

std::vector<Case> cases() {
    using namespace exact;
    std::vector<Case> c;
    c.push_back({"rotated rect, sun",
                 "<rect x='120' y='90' width='70' height='40' transform='rotate(25 155 110)' "
                 "data-height='20'/>",
                 {{{rotatedRect(155, 110, 70, 40, 25)}, 0, 20}}});
    c.push_back({"circle, sun",
                 "<circle cx='140' cy='110' r='30' data-height='40'/>",
                 {{{ellipse(140, 110, 30, 30, 0)}, 0, 40}}});
    c.back().dir = {1, -0.3};
    c.push_back({"ellipse, blurred sun",
                 "<ellipse cx='150' cy='120' rx='40' ry='18' transform='rotate(30 150 120)' "
                 "data-height='15'/>",
                 {{{ellipse(150, 120, 40, 18, 30)}, 0, 15}}});
    c.back().blurA = 4, c.back().blurB = 2, c.back().blurDeg = 30;
    c.push_back({"triangle, lamp",
                 "<polygon points='120,70 200,95 140,160' data-height='30'/>",
                 {{{{{120, 70}, {140, 160}, {200, 95}}}, 0, 30}}});
    c.back().alphaE = 0.5, c.back().dir = {-0.6, 1};
    // A chevron: the union of two triangles meeting along the notch's axis.
    c.push_back(
        {"concave polygon, blurred sun",
         "<polygon points='100,60 200,100 100,140 130,100' data-height='20'/>",
         {{{{{100, 60}, {130, 100}, {200, 100}}, {{130, 100}, {100, 140}, {200, 100}}}, 0, 20}}});
    c.back().blurA = 3, c.back().blurB = 3, c.back().dir = {1, 0.2};
    c.push_back({"floating slab, blurred lamp",
                 "<rect x='110' y='80' width='90' height='50' transform='rotate(-15 155 105)' "
                 "data-height='8' data-elevation='20'/>",
                 {{{rotatedRect(155, 105, 90, 50, -15)}, 20, 28}}});
    c.back().alphaE = 0.3, c.back().blurA = 5, c.back().blurB = 3, c.back().blurDeg = 60;
    c.push_back({"tall circle, blurred lamp",
                 "<circle cx='150' cy='110' r='22' data-height='80'/>",
                 {{{ellipse(150, 110, 22, 22, 0)}, 0, 80}}});
    c.back().alphaE = 0.5, c.back().blurA = 3, c.back().blurB = 3, c.back().alphaS = 0.85;
    // Many small blocks under a hard sun: most of the shadow is edge (their shadows stay apart,
    // so the exact pieces multiply exactly). Edges are where every level errs: final's 32
    // samples an edge pixel leave 1.1 %, draft's one coarse pass 10 %; preview stays within 5 %.
    c.push_back({"96 small blocks, sun", "", {}});
    c.back().bounds[1] = 0.015, c.back().bounds[3] = 0.12;
    for (int k = 0; k < 96; ++k) {
        const double cx = 22 + 25 * (k % 12) + 0.37 * (k % 5), cy = 24 + 26 * (k / 12) + 0.21 * (k % 3),
                     deg = 17.0 * k, height = 4 + k % 5;
        char element[200];
        std::snprintf(element, sizeof element,
                      "<rect x='%.2f' y='%.2f' width='9' height='5' transform='rotate(%.1f %.2f "
                      "%.2f)' data-height='%.0f'/>",
                      cx - 4.5, cy - 2.5, deg, cx, cy, height);
        c.back().svg += element;
        c.back().prisms.push_back({{rotatedRect(cx, cy, 9, 5, deg)}, 0, height});
    }
    return c;
}

LightParams paramsOf(const Case &c) {
    LightParams p;
    p.textureRect = {-400, -400, 1120, 1040};  // holds every ray of every view: never clips
    p.shadowDir = c.dir;
    p.alphaS = c.alphaS;
    p.blurA = c.blurA;
    p.blurB = c.blurB;
    p.blurAngleDeg = c.blurDeg;
    p.alphaE = c.alphaE;
    p.gelHeight = c.gelHeight;
    return p;
}

// The rendered window: kW x kH pixels of `scale` pixels per unit from canvas point `origin`.
struct View {
    exact::Vec origin{0, 0};
    double scale = 1;
};

// The exact irradiance of the view's pixels: the scene mapped to one unit per pixel (the
// physics is scale-invariant: lengths and heights scale together, slopes stay).
std::vector<double> exactOf(const Case &c, const View &view = {}) {
    const double k = view.scale;
    auto map = [&](exact::Vec v) { return (v - view.origin) * k; };
    std::vector<exact::Prism> prisms = c.prisms;
    for (exact::Prism &prism : prisms) {
        for (exact::Polygon &piece : prism.pieces)
            for (exact::Vec &v : piece) v = map(v);
        prism.bottom *= k;
        prism.top *= k;
    }
    exact::ExactLight l;
    l.shadowDir = {c.dir.x, c.dir.y};
    l.alphaS = c.alphaS;
    l.blurA = c.blurA * k;
    l.blurB = c.blurB * k;
    l.blurDegrees = c.blurDeg;
    l.alphaE = c.alphaE;
    l.gelHeight = c.gelHeight * k;
    l.textureCenter = map({160, 120});
    return exact::exactIrradiance(l, prisms, kW, kH);
}

std::vector<double> render(const Case &c, Quality q, const View &view = {}) {
    const auto scene = testing::sceneFrom(c.svg, kW, kH);
    RenderInputs in;
    in.light = Light::derive(paramsOf(c));
    in.occluders = std::make_shared<OccluderSet>(*scene, maskScaleFor(*scene, view.scale));
    in.coarseOccluders =
        std::make_shared<OccluderSet>(*scene, maskScaleFor(*scene, view.scale / kCoarseFactor));
    in.grid = {{view.origin.x, view.origin.y}, view.scale};
    in.window = {0, 0, kW, kH};
    in.threads = 2;
    std::vector<float> rgb(size_t(kW) * kH * 3);
    if (q == Quality::Reference) {
        const IrradianceEstimator estimator(in.light, nullptr, in.occluders.get(),
                                            defaultSamples(q, in.light.hasBlur()), 0);
        EXPECT_TRUE(
            renderIrradiance(estimator, in.grid, 0, 0, kW, kH, rgb.data(), kW * 3, 3, 2, nullptr));
    } else {
        RenderState state;
        WorkCounters work;
        renderLevel(state, in, q, rgb.data(), kW * 3, work);
    }
    std::vector<double> e(size_t(kW) * kH);
    for (size_t k = 0; k < e.size(); ++k) e[k] = rgb[k * 3];
    return e;
}

double relRmse(const std::vector<double> &a, const std::vector<double> &truth) {
    double err = 0, sum = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        err += (a[k] - truth[k]) * (a[k] - truth[k]);
        sum += truth[k] * truth[k];
    }
    return std::sqrt(err / sum);
}

// The mean outward offset of the shadow's edge, in pixels: the extra shadowed area (against
// an unshadowed twin) over the length of the edge (the exact shadowed area's perimeter, from
// its pixel gradient). Only meaningful for hard shadows.
double edgeOffset(const std::vector<double> &a, const std::vector<double> &truth,
                  const std::vector<double> &unshadowed) {
    double extra = 0, perimeter = 0;
    for (int j = 0; j < kH; ++j)
        for (int i = 0; i < kW; ++i) {
            const size_t k = size_t(j) * kW + i;
            extra += (truth[k] - a[k]) / unshadowed[k];
            if (i + 1 < kW && j + 1 < kH) {
                const double gx = (truth[k + 1] - truth[k]) / unshadowed[k],
                             gy = (truth[k + kW] - truth[k]) / unshadowed[k];
                perimeter += std::hypot(gx, gy);
            }
        }
    return extra / perimeter;
}

TEST(ExactShadows, EveryLevelWithinItsBoundOfTheExactShadows) {
    struct Bound {
        Quality q;
        const char *name;
        double rel;
    };
    for (const Case &c : cases()) {
        const Bound bounds[] = {{Quality::Reference, "reference", c.bounds[0]},
                                {Quality::Final, "final", c.bounds[1]},
                                {Quality::Preview, "preview", c.bounds[2]},
                                {Quality::Draft, "draft", c.bounds[3]}};
        const std::vector<double> truth = exactOf(c);
        Case flat = c;
        flat.prisms.clear();
        const std::vector<double> unshadowed = exactOf(flat);
        for (const Bound &b : bounds) {
            const std::vector<double> e = render(c, b.q);
            const double rel = relRmse(e, truth);
            const bool hard = c.blurA == 0 && c.blurB == 0;
            const double offset = hard ? edgeOffset(e, truth, unshadowed) : 0;
            std::printf("[exact] %-28s %-9s rel. RMSE %.3f %%%s\n", c.name.c_str(), b.name,
                        100 * rel,
                        hard ? (", edge offset " + std::to_string(offset) + " px").c_str() : "");
            EXPECT_LT(rel, b.rel) << c.name << " at " << b.name;
            // Sharp shadows' preview samples its edges as final does (kSharpPenumbraPixels).
            if (hard && b.q != Quality::Draft) {
                EXPECT_LT(std::abs(offset), 0.05) << c.name << " at " << b.name;
            }
        }
    }
}

// The reference level refines each pixel until its estimated standard error is within 0.3 % of
// its mean: on the blurred cases it lands closer to the exact shadows than the fixed 256
// samples per pixel it starts from, and reports how far it went.
TEST(ExactShadows, TheReferenceRefinesToItsStatedError) {
    for (const Case &c : cases()) {
        if (c.blurA == 0 && c.blurB == 0) continue;
        const std::vector<double> truth = exactOf(c);
        const std::vector<double> fixed = render(c, Quality::Reference);
        const auto scene = testing::sceneFrom(c.svg, kW, kH);
        RenderInputs in;
        in.light = Light::derive(paramsOf(c));
        in.occluders = std::make_shared<OccluderSet>(*scene, maskScaleFor(*scene, 1.0));
        in.grid = {{0, 0}, 1.0};
        in.window = {0, 0, kW, kH};
        in.threads = 2;
        std::vector<float> rgb(size_t(kW) * kH * 3);
        RenderState state;
        WorkCounters work;
        const PassReport report =
            renderLevel(state, in, Quality::Reference, rgb.data(), kW * 3, work);
        std::vector<double> refined(size_t(kW) * kH);
        double brightest = 0;
        for (size_t k = 0; k < refined.size(); ++k) {
            refined[k] = rgb[k * 3];
            brightest = std::max(brightest, refined[k]);
        }
        const double before = relRmse(fixed, truth), after = relRmse(refined, truth);
        std::printf("[exact] %-28s reference fixed %.3f %% -> refined %.3f %% (up to %d spp, "
                    "largest standard error %.2e)\n",
                    c.name.c_str(), 100 * before, 100 * after, report.pixelSamples,
                    report.estimatedError);
        EXPECT_LT(after, before) << c.name;
        EXPECT_LT(after, 0.003) << c.name;
        EXPECT_GT(report.pixelSamples, 256) << c.name;  // the penumbrae asked for more
        EXPECT_GT(report.estimatedError, 0) << c.name;
        EXPECT_LE(report.estimatedError, 0.003 * brightest) << c.name;
        EXPECT_GT(work.shadowRays, uint64_t(256) * kW * kH) << c.name;
    }
}

// The outline stays within 0.05 px at other render scales: magnified (the mask follows the
// output resolution) and reduced (the mask keeps one cell per unit, two per pixel).
TEST(ExactShadows, EdgeOffsetAtOtherScales) {
    const std::vector<Case> all = cases();
    for (const Case &c : {all[0], all[1], all[3]})
        for (const View view : {View{{75, 55}, 2.0}, View{{60, 50}, 3.5}, View{{0, 0}, 0.5}}) {
            const std::vector<double> truth = exactOf(c, view);
            Case flat = c;
            flat.prisms.clear();
            const std::vector<double> unshadowed = exactOf(flat, view);
            for (const Quality q : {Quality::Reference, Quality::Final}) {
                const std::vector<double> e = render(c, q, view);
                const double offset = edgeOffset(e, truth, unshadowed);
                std::printf(
                    "[exact] %-28s scale %.1f %-9s rel. RMSE %.3f %%, edge offset %+.4f px\n",
                    c.name.c_str(), view.scale, q == Quality::Final ? "final" : "reference",
                    100 * relRmse(e, truth), offset);
                EXPECT_LT(std::abs(offset), 0.05) << c.name << " at scale " << view.scale;
                EXPECT_LT(relRmse(e, truth), q == Quality::Final ? 0.01 : 0.005) << c.name;
            }
        }
}

// The exact shadows are themselves right: with no prism they are the unshadowed light, whose
// centre is I_c and whose shadowed area matches the prism's swept area in a hard case.
TEST(ExactShadows, TheExactShadowsAreSelfConsistent) {
    const Case c = cases()[0];
    Case flat = c;
    flat.prisms.clear();
    const std::vector<double> unshadowed = exactOf(flat);
    EXPECT_NEAR(unshadowed[size_t(120) * kW + 160], 1, 1e-9);  // sun: uniform
    const std::vector<double> truth = exactOf(c);
    double shadowed = 0;
    for (size_t k = 0; k < truth.size(); ++k) shadowed += 1 - truth[k] / unshadowed[k];
    // Sun, hard: the rectangle swept by its shadow vector: area + |d x edge| projections.
    const double tau = std::sqrt(1 - 0.7 * 0.7) / 0.7, len = std::hypot(1, 0.5);
    const exact::Vec d{20 * tau / len, 20 * tau * 0.5 / len};
    const exact::Polygon r = exact::rotatedRect(155, 110, 70, 40, 25);
    double swept = exact::area(r);
    // A convex polygon swept by d gains |d x e| summed over the edges facing d, i.e. half of
    // the sum over all edges.
    for (size_t i = 0; i < r.size(); ++i)
        swept += 0.5 * std::abs(exact::crossZ(d, r[(i + 1) % r.size()] - r[i]));
    EXPECT_NEAR(shadowed, swept, 1e-6 * swept);
}

}  // namespace
}  // namespace dlls
