// Canvas units are the SVG's user units whatever its width and height say: the occluders of
// documents in mm, in inches, with a viewBox origin or preserveAspectRatio, and of objects
// under nested transforms, land where librsvg draws the art.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "render/levels/quality_levels.h"
#include "render/state/render_state.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {
namespace {

std::shared_ptr<const Scene> load(const std::string &svg) {
    return Scene::load({reinterpret_cast<const uint8_t *>(svg.data()), svg.size()}, "", {});
}

// Final-quality irradiance of the canvas at one pixel per unit under a sun.
std::vector<float> irradiance(const Scene &scene) {
    LightParams p;
    p.textureRect = scene.canvas();
    p.shadowDir = {1, 0.6};
    p.alphaS = 0.6;
    RenderInputs in;
    in.light = Light::derive(p, 1.5 * scene.tallestTop());
    in.occluders = std::make_shared<OccluderSet>(scene, maskScaleFor(scene, 1));
    in.grid = {{scene.canvas().x, scene.canvas().y}, 1};
    in.window = {0, 0, int(std::ceil(scene.canvas().width)), int(std::ceil(scene.canvas().height))};
    in.threads = 2;
    std::vector<float> e(size_t(in.window.x1) * in.window.y1 * 3);
    RenderState state;
    WorkCounters work;
    renderLevel(state, in, Quality::Final, e.data(), int64_t(in.window.x1) * 3, work);
    return e;
}

double relDifference(const std::vector<float> &a, const std::vector<float> &b) {
    double err = 0, sum = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        err += double(a[k] - b[k]) * (a[k] - b[k]);
        sum += double(b[k]) * b[k];
    }
    return std::sqrt(err / sum);
}

double shadowedArea(const std::vector<float> &e) {
    double s = 0;
    for (size_t k = 0; k < e.size(); k += 3) s += 1 - e[k];
    return s;
}

const char *kCard =
    "<g transform='rotate(20 105 148)'><rect x='80' y='120' width='50' height='40' "
    "data-height='12'/></g>";

TEST(DocumentUnits, MillimetreDocumentsCastTheShadowsOfTheirPixelTwins) {
    const std::string body = std::string(kCard) + "</svg>";
    const auto px = load(
        "<svg xmlns='http://www.w3.org/2000/svg' width='210' height='297' "
        "viewBox='0 0 210 297'>" +
        body);
    // Inkscape's default document: A4 in mm, a layer group, namedview.
    const auto mm = load(
        "<svg xmlns='http://www.w3.org/2000/svg' "
        "xmlns:inkscape='http://www.inkscape.org/namespaces/inkscape' "
        "xmlns:sodipodi='http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd' width='210mm' "
        "height='297mm' viewBox='0 0 210 297' version='1.1'><sodipodi:namedview id='namedview1' "
        "inkscape:document-units='mm'/><defs id='defs1'/><g inkscape:label='Layer 1' "
        "inkscape:groupmode='layer' id='layer1'>" +
        std::string(kCard) + "</g></svg>");
    const auto wide = load(
        "<svg xmlns='http://www.w3.org/2000/svg' width='420' height='594' "
        "viewBox='0 0 210 297'>" +
        body);
    const auto none = load("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 210 297'>" + body);
    ASSERT_EQ(mm->objects().size(), 1u);
    EXPECT_NEAR(mm->pxPerUnit(), 96 / 25.4, 1e-12);
    EXPECT_NEAR(wide->pxPerUnit(), 2, 1e-12);
    EXPECT_EQ(none->pxPerUnit(), 1);
    // The rotated card's bounds are where it is drawn, in user units: its centre (105, 140)
    // turned 20 degrees about (105, 148).
    const Rect &b = mm->objects()[0].bounds;
    const double t = 20 * M_PI / 180;
    EXPECT_NEAR(b.x + b.width / 2, 105 + 8 * std::sin(t), 0.5);
    EXPECT_NEAR(b.y + b.height / 2, 148 - 8 * std::cos(t), 0.5);
    const std::vector<float> reference = irradiance(*px);
    EXPECT_GT(shadowedArea(reference), 2000);  // a real shadow
    for (const auto &scene : {mm, wide, none})
        EXPECT_LT(relDifference(irradiance(*scene), reference), 1e-6);
}

TEST(DocumentUnits, ViewBoxOriginAndPreserveAspectRatio) {
    // The same card in a viewBox that starts at (-50, 30), in a page of another aspect.
    const std::string card = "<rect x='20' y='80' width='40' height='30' data-height='10'/></svg>";
    const auto plain =
        load("<svg xmlns='http://www.w3.org/2000/svg' viewBox='-50 30 200 150'>" + card);
    const auto meet = load(
        "<svg xmlns='http://www.w3.org/2000/svg' width='4in' height='2in' "
        "viewBox='-50 30 200 150' preserveAspectRatio='xMaxYMid meet'>" +
        card);
    const auto slice = load(
        "<svg xmlns='http://www.w3.org/2000/svg' width='4in' height='2in' "
        "viewBox='-50 30 200 150' preserveAspectRatio='xMinYMin slice'>" +
        card);
    const auto stretch = load(
        "<svg xmlns='http://www.w3.org/2000/svg' width='4in' height='2in' "
        "viewBox='-50 30 200 150' preserveAspectRatio='none'>" +
        card);
    EXPECT_EQ(meet->canvas().x, -50);
    EXPECT_EQ(meet->canvas().y, 30);
    EXPECT_NEAR(meet->pxPerUnit(), 192.0 / 150, 1e-12);   // height limits
    EXPECT_NEAR(slice->pxPerUnit(), 384.0 / 200, 1e-12);  // width limits
    EXPECT_NEAR(stretch->pxPerUnit(), 384.0 / 200, 1e-12);
    ASSERT_EQ(meet->objects().size(), 1u);
    EXPECT_NEAR(meet->objects()[0].bounds.x, 20, 0.5);
    EXPECT_NEAR(meet->objects()[0].bounds.y, 80, 0.5);
    const std::vector<float> reference = irradiance(*plain);
    EXPECT_GT(shadowedArea(reference), 1000);
    for (const auto &scene : {meet, slice, stretch})
        EXPECT_LT(relDifference(irradiance(*scene), reference), 1e-6);
}

// Each transform moves the occluder as it moves the art: a quadrilateral under a transform
// casts the shadow of the same quadrilateral with the transform applied to its points.
TEST(DocumentUnits, TransformsMoveTheOccluderExactly) {
    struct Affine {
        double a, b, c, d, e, f;  // SVG matrix(a b c d e f)
        std::string svg;
    };
    const double r = 25 * M_PI / 180, k = std::tan(20 * M_PI / 180);
    const std::vector<Affine> transforms = {
        {1, 0, 0, 1, 30, -12, "translate(30 -12)"},
        {std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0, "rotate(25)"},
        {1.6, 0, 0, 0.7, 0, 0, "scale(1.6 0.7)"},
        {1, 0, k, 1, 0, 0, "skewX(20)"},
        {0.9, 0.3, -0.2, 1.1, 14, 9, "matrix(0.9 0.3 -0.2 1.1 14 9)"},
        // Nested: a group's translate, then the element's rotate and scale.
        {1.2 * std::cos(r), 1.2 * std::sin(r), -0.8 * std::sin(r), 0.8 * std::cos(r), 20, 10,
         "translate(20 10)'><g transform='rotate(25) scale(1.2 0.8)"}};
    const double pts[4][2] = {{90, 60}, {150, 70}, {140, 120}, {100, 110}};
    const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 320 240'>";
    for (const Affine &t : transforms) {
        std::string baked;
        for (const auto &p : pts)
            baked += std::to_string(t.a * p[0] + t.c * p[1] + t.e) + "," +
                     std::to_string(t.b * p[0] + t.d * p[1] + t.f) + " ";
        std::string original;
        for (const auto &p : pts)
            original += std::to_string(p[0]) + "," + std::to_string(p[1]) + " ";
        const bool nested = t.svg.find("<g") != std::string::npos;
        const auto transformed =
            load(head + "<g transform='" + t.svg + "'><polygon points='" + original +
                 "' data-height='15'/></g>" + (nested ? "</g>" : "") + "</svg>");
        const auto reference =
            load(head + "<polygon points='" + baked + "' data-height='15'/></svg>");
        const std::vector<float> want = irradiance(*reference);
        EXPECT_GT(shadowedArea(want), 1500) << t.svg;
        // Both are rasterized by Cairo from the same outline in other coordinates: they agree
        // to the rasterizer's rounding.
        EXPECT_LT(relDifference(irradiance(*transformed), want), 2e-3) << t.svg;
    }
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

// Strokes, clip paths and text are occluders as drawn: a stroked line casts the shadow of the
// rectangle it paints, a square clipped to a circle that of the circle, text a shadow.
TEST(DocumentUnits, StrokesClipPathsAndTextCastWhatTheyDraw) {
    const std::string head = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 320 240'>";
    auto shadowOf = [&](const std::string &body) {
        return irradiance(*load(head + body + "</svg>"));
    };
    const std::vector<float> stroke = shadowOf(
        "<line x1='100' y1='80' x2='200' y2='80' stroke='#000' stroke-width='12' "
        "data-height='15'/>");
    const std::vector<float> rect =
        shadowOf("<rect x='100' y='74' width='100' height='12' data-height='15'/>");
    EXPECT_GT(shadowedArea(rect), 1000);
    EXPECT_LT(relDifference(stroke, rect), 2e-3);
    const std::vector<float> clipped = shadowOf(
        "<defs><clipPath id='c'><circle cx='150' cy='120' r='30'/></clipPath></defs>"
        "<rect x='100' y='70' width='100' height='100' clip-path='url(#c)' data-height='20'/>");
    const std::vector<float> circle =
        shadowOf("<circle cx='150' cy='120' r='30' data-height='20'/>");
    EXPECT_GT(shadowedArea(circle), 2000);
    EXPECT_LT(relDifference(clipped, circle), 2e-3);
    const std::vector<float> text = shadowOf(
        "<text x='40' y='140' font-family='DejaVu Sans' font-size='60' "
        "data-height='10'>DLLS</text>");
    EXPECT_GT(shadowedArea(text), 1000);
}

}  // namespace
}  // namespace dlls
