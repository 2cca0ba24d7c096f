// Gesture maths, handle layout and hit-testing, light JSON and the light stored in an SVG.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "document/svg_light_metadata.h"
#include "edit/gestures.h"

namespace dlls {
namespace {

// A 2x zoom with a pan: screen = 2 canvas + (30, 10).
const Affine kView{2, 0, 0, 2, 30, 10};

LightParams baseLight() {
    LightParams p;
    p.textureRect = {100, 50, 200, 100};
    p.shadowDir = {1, 0};
    p.alphaS = 0.8;
    p.blurA = 6;
    p.blurB = 3;
    p.blurAngleDeg = 0;
    p.gelHeight = 80;
    return p;
}

Point2 screenOf(const LightParams &p, Handle h, const EditOptions &o = {},
                const Affine &view = kView) {
    return view.apply(layoutOverlay(p, o, view).handles[size_t(h)].canvas);
}

// Drags handle h by (dx, dy) screen pixels.
LightParams drag(const LightParams &p, Handle h, Vector2 d, uint32_t mods = 0,
                 const EditOptions &o = {}, const Affine &view = kView) {
    DragStart s{h, p, o, view, screenOf(p, h, o, view)};
    return dragTo(s, s.pointerStart + d, mods);
}

bool allFinite(const LightParams &p) {
    for (double v : {p.textureRect.x, p.textureRect.y, p.textureRect.width, p.textureRect.height,
                     p.shadowDir.x, p.shadowDir.y, p.alphaS, p.blurA, p.blurB, p.blurAngleDeg,
                     p.alphaE, p.gelHeight})
        if (!std::isfinite(v)) return false;
    return true;
}

TEST(Handles, LayoutFollowsTheParametersAndTheView) {
    const LightParams p = baseLight();
    EditOptions o;
    o.referenceHeight = 20;
    const Overlay ov = layoutOverlay(p, o, kView);
    EXPECT_EQ(ov.handles[size_t(Handle::TopLeft)].canvas.x, 100);
    EXPECT_EQ(ov.handles[size_t(Handle::BottomRight)].canvas.y, 150);
    EXPECT_EQ(ov.handles[size_t(Handle::Right)].canvas.x, 300);
    // Shadow: length h_ref tan(theta) = 20 * 0.75 = 15 along +x from the centre (200, 100).
    EXPECT_NEAR(ov.shadowLength, 15, 1e-12);
    EXPECT_NEAR(ov.handles[size_t(Handle::Shadow)].canvas.x, 215, 1e-12);
    // Blur a handle at k_a = 6 (12 px > the 14 px floor? no: 12 < 14, so 7 canvas units).
    EXPECT_NEAR(ov.handles[size_t(Handle::BlurA)].canvas.x, 207, 1e-12);
    // Gel-height stem: up the screen, 80 * 0.5 = 40 units.
    EXPECT_NEAR(ov.handles[size_t(Handle::GelHeight)].canvas.y, 60, 1e-12);
    // Slider 22 px (11 units) under the bottom edge; alpha_e 0 at its left end.
    EXPECT_NEAR(ov.handles[size_t(Handle::AlphaE)].canvas.x, 100, 1e-12);
    EXPECT_NEAR(ov.handles[size_t(Handle::AlphaE)].canvas.y, 161, 1e-12);
}

TEST(Handles, HitTestPicksTheNearestHandleThenEdgesThenInside) {
    const LightParams p = baseLight();
    EditOptions o;
    o.rotationHandle = true;  // every handle (dlls.edit/2's)
    for (int h = int(Handle::TopLeft); h < kHandleCount; ++h) {
        const Point2 at = screenOf(p, Handle(h), o);
        EXPECT_EQ(hitTest(p, o, kView, at + Vector2{1.5, -1}, 6), Handle(h)) << h;
    }
    // Along the top edge, away from its midpoint: the edge.
    EXPECT_EQ(hitTest(p, o, kView, kView.apply({130, 50}) + Vector2{0, 3}, 6), Handle::Top);
    // Inside, away from every handle: move. Outside everything: none.
    EXPECT_EQ(hitTest(p, o, kView, kView.apply({130, 130}), 6), Handle::RectMove);
    EXPECT_EQ(hitTest(p, o, kView, kView.apply({20, 20}), 6), Handle::None);
    // Tolerance is in screen pixels: the same canvas offset misses when zoomed in.
    const Affine zoom{8, 0, 0, 8, 0, 0};
    const Point2 corner = zoom.apply({100, 50});
    EXPECT_EQ(hitTest(p, o, zoom, corner + Vector2{-4, -4}, 6), Handle::TopLeft);
    EXPECT_EQ(hitTest(p, o, zoom, corner + Vector2{-16, -16}, 6), Handle::None);
}

TEST(Gestures, RectMoveCornersAndEdges) {
    const LightParams p = baseLight();
    // Move by (20, -10) px = (10, -5) canvas units; Shift keeps the larger axis only.
    LightParams m = drag(p, Handle::RectMove, {20, -10});
    EXPECT_EQ(m.textureRect.x, 110);
    EXPECT_EQ(m.textureRect.y, 45);
    m = drag(p, Handle::RectMove, {20, -10}, kModifierShift);
    EXPECT_EQ(m.textureRect.y, 50);
    // Bottom-right corner by (40, 20) px: the top-left stays.
    LightParams c = drag(p, Handle::BottomRight, {40, 20});
    EXPECT_EQ(c.textureRect.x, 100);
    EXPECT_EQ(c.textureRect.width, 220);
    EXPECT_EQ(c.textureRect.height, 110);
    // Shift keeps the 2:1 aspect; Alt resizes about the centre.
    c = drag(p, Handle::BottomRight, {40, 100}, kModifierShift);
    EXPECT_NEAR(c.textureRect.width / c.textureRect.height, 2, 1e-12);
    EXPECT_NEAR(c.textureRect.height, 150, 1e-12);
    c = drag(p, Handle::TopLeft, {-20, -20}, kModifierAlt);
    EXPECT_NEAR(c.textureRect.center().x, 200, 1e-12);
    EXPECT_NEAR(c.textureRect.center().y, 100, 1e-12);
    EXPECT_NEAR(c.textureRect.width, 220, 1e-12);
    c = drag(p, Handle::TopLeft, {-20, -20}, kModifierAlt | kModifierShift);
    EXPECT_NEAR(c.textureRect.width / c.textureRect.height, 2, 1e-12);
    // Dragging a corner past the opposite one flips the rectangle.
    c = drag(p, Handle::BottomRight, {-500, 0});
    EXPECT_NEAR(c.textureRect.x, 50, 1e-12);
    EXPECT_NEAR(c.textureRect.width, 50, 1e-12);
    // Edges move one side; Alt moves both.
    LightParams e = drag(p, Handle::Left, {-20, 33});
    EXPECT_EQ(e.textureRect.x, 90);
    EXPECT_EQ(e.textureRect.width, 210);
    EXPECT_EQ(e.textureRect.height, 100);
    e = drag(p, Handle::Bottom, {0, 20}, kModifierAlt);
    EXPECT_EQ(e.textureRect.y, 40);
    EXPECT_EQ(e.textureRect.height, 120);
}

TEST(Gestures, ARectCollapsedToZeroKeepsTheLeastSize) {
    const LightParams p = baseLight();
    const double least = EditOptions{}.minRectSizePx / kView.scale();
    for (const auto &[h, d] : {std::pair{Handle::BottomRight, Vector2{-400, -200}},
                               {Handle::Right, Vector2{-400, 0}},
                               {Handle::Top, Vector2{0, 200}},
                               {Handle::TopLeft, Vector2{400, 200}}})
        for (uint32_t mods : {0u, uint32_t(kModifierShift), uint32_t(kModifierAlt),
                              uint32_t(kModifierShift | kModifierAlt)}) {
            const LightParams r = drag(p, h, d, mods);
            EXPECT_TRUE(allFinite(r));
            EXPECT_GE(r.textureRect.width, least * (1 - 1e-9)) << int(h) << " " << mods;
            EXPECT_GE(r.textureRect.height, least * (1 - 1e-9)) << int(h) << " " << mods;
        }
    // Exactly onto the anchor, too.
    const LightParams r = drag(p, Handle::BottomRight, {-400, -200}, 0);
    EXPECT_NEAR(r.textureRect.width, least, 1e-12);
}

TEST(Gestures, ShadowHandleSetsDirectionAndLength) {
    const LightParams p = baseLight();
    EditOptions o;
    o.referenceHeight = 20;
    // Handle at (215, 100); drag it to (200 + 0, 100 + 40) canvas: down, length 40.
    const Point2 target = kView.apply({200, 140});
    DragStart s{Handle::Shadow, p, o, kView, screenOf(p, Handle::Shadow, o)};
    LightParams r = dragTo(s, target, 0);
    EXPECT_NEAR(r.shadowDir.x, 0, 1e-12);
    EXPECT_NEAR(r.shadowDir.y, 1, 1e-12);
    EXPECT_NEAR(shadowLengthFromAlphaS(r.alphaS, 20), 40, 1e-9);
    // Round trip: the handle lands where it was dropped.
    EXPECT_NEAR(screenOf(r, Handle::Shadow, o).x, target.x, 1e-9);
    EXPECT_NEAR(screenOf(r, Handle::Shadow, o).y, target.y, 1e-9);
    // Shift snaps to 15 degrees.
    r = dragTo(s, kView.apply({200 + 40, 100 + 12}), kModifierShift);
    EXPECT_NEAR(std::atan2(r.shadowDir.y, r.shadowDir.x) * 180 / M_PI, 15, 1e-9);
    // A zero shadow vector: overhead light, direction kept, finite.
    r = dragTo(s, kView.apply({200, 100}), 0);
    EXPECT_EQ(r.alphaS, 1);
    EXPECT_EQ(r.shadowDir, p.shadowDir);
    // Absurdly far: the least alpha_s, never zero.
    r = dragTo(s, {1e300, 1e300}, 0);
    EXPECT_TRUE(allFinite(r));
    EXPECT_GE(r.alphaS, kMinAlphaS);
}

TEST(Gestures, BlurHandlesSetAxesAndAngleWithoutAJumpOnGrab) {
    LightParams p = baseLight();
    // Grabbing without moving changes nothing, even for a zero blur (handle drawn 14 px out).
    EXPECT_EQ(drag(p, Handle::BlurA, {0, 0}).blurA, 6);
    LightParams zero = p;
    zero.blurA = zero.blurB = 0;
    EXPECT_EQ(drag(zero, Handle::BlurA, {0, 0}).blurA, 0);
    EXPECT_EQ(drag(zero, Handle::BlurB, {0, 0}).blurB, 0);
    // Rotating the a handle by 90 degrees around the centre keeps its length.
    p.blurA = 20;  // 40 px: above the floor
    const Point2 c = kView.apply({200, 100});
    DragStart s{Handle::BlurA, p, {}, kView, screenOf(p, Handle::BlurA)};
    LightParams r = dragTo(s, c + Vector2{0, 40}, 0);
    EXPECT_NEAR(r.blurAngleDeg, 90, 1e-9);
    EXPECT_NEAR(r.blurA, 20, 1e-9);
    EXPECT_EQ(r.blurB, 3);
    // Outward by 20 px = 10 units; Alt scales b with it; Shift snaps the angle.
    r = dragTo(s, s.pointerStart + Vector2{20, 0}, kModifierAlt);
    EXPECT_NEAR(r.blurA, 30, 1e-9);
    EXPECT_NEAR(r.blurB, 4.5, 1e-9);
    r = dragTo(s, c + Vector2{40, 9}, kModifierShift);
    EXPECT_NEAR(r.blurAngleDeg, 15, 1e-9);
    // b: along its axis only; dragged through the centre it stops at zero.
    r = drag(p, Handle::BlurB, {5, 20});
    EXPECT_NEAR(r.blurB, 13, 1e-9);
    r = drag(p, Handle::BlurB, {0, -400});
    EXPECT_EQ(r.blurB, 0);
    r = drag(p, Handle::BlurB, {0, 20}, kModifierShift);
    EXPECT_EQ(r.blurA, r.blurB);
}

TEST(Gestures, AlphaESliderAndGelHeightStem) {
    const LightParams p = baseLight();
    EditOptions o;
    o.maxAlphaE = 0.8;
    o.minGelHeight = 30;
    // Half way along the 200-unit (400 px) track: 0.4.
    EXPECT_NEAR(drag(p, Handle::AlphaE, {200, 7}, 0, o).alphaE, 0.4, 1e-12);
    EXPECT_EQ(drag(p, Handle::AlphaE, {-100, 0}, 0, o).alphaE, 0);
    EXPECT_NEAR(drag(p, Handle::AlphaE, {5000, 0}, 0, o).alphaE, 0.8, 1e-12);
    // Up the screen by 20 px = 10 units of stem = 20 units of height.
    EXPECT_NEAR(drag(p, Handle::GelHeight, {3, -20}, 0, o).gelHeight, 100, 1e-9);
    // Pulled down through the centre: clamped above min_gel_height.
    const double z = drag(p, Handle::GelHeight, {0, 500}, 0, o).gelHeight;
    EXPECT_GT(z, 30);
    EXPECT_LT(z, 30.001);
    // Automatic gel height: the stem shows the automatic value; a drag makes it explicit.
    LightParams automatic = p;
    automatic.gelHeight = 0;
    o.automaticGelHeight = 120;
    EXPECT_NEAR(drag(automatic, Handle::GelHeight, {0, 0}, 0, o).gelHeight, 120, 1e-9);
}

TEST(Gestures, RejectBadInputWithAClearError) {
    const LightParams p = baseLight();
    DragStart s{Handle::Shadow, p, {}, kView, {0, 0}};
    EXPECT_THROW(dragTo(s, {NAN, 0}, 0), Error);
    s.screenFromCanvas = {0, 0, 0, 0, 0, 0};
    EXPECT_THROW(dragTo(s, {1, 1}, 0), Error);
    s.screenFromCanvas = kView;
    s.handle = Handle::None;
    EXPECT_THROW(dragTo(s, {1, 1}, 0), Error);
    s.handle = Handle::Shadow;
    s.options.referenceHeight = -1;
    EXPECT_THROW(dragTo(s, {1, 1}, 0), Error);
}

StoredLight storedLight() {
    StoredLight s;
    s.params = baseLight();
    // Values that only round-trip with full precision.
    s.params.alphaS = 0.1 + 0.2;
    s.params.blurAngleDeg = -1.0 / 3.0;
    s.params.alphaE = 1e-300;
    s.params.shadowDir = {-0.0, 5e-324};
    s.params.normalization = Normalization::Paper;
    s.gel = "gels/blinds & \"stripes\" <1>.svg";
    return s;
}

TEST(LightJson, RoundTripsExactly) {
    const StoredLight s = storedLight();
    const std::string json = lightToJson(s);
    const StoredLight back = lightFromJson(json);
    EXPECT_TRUE(back == s);
    EXPECT_TRUE(std::signbit(back.params.shadowDir.x));
    EXPECT_EQ(lightToJson(back), json);
    // Absent fields are the defaults.
    const StoredLight minimal = lightFromJson(R"({"format":"dlls.light","version":1})");
    EXPECT_TRUE(minimal == StoredLight{});
}

// What the writer writes, the reader reads: the largest set there is (16 lights, each with the
// longest gel path and name, of characters JSON escapes six bytes long) round-trips (a
// 101 901-byte set had been written and then refused).
TEST(LightJson, TheLargestSetReadsBack) {
    StoredLightSet set;
    for (int k = 0; k < 16; ++k) {
        StoredSetLight l;
        l.light.params.textureRect = {0, 0, 10, 10};
        l.light.gel = std::string(kMaxGelPathBytes - 2, '\x01') + std::to_string(k % 10) + "x";
        l.name = std::string(kMaxLightNameBytes - 2, '\x1f') + char('a' + k) + "z";
        set.lights.push_back(l);
    }
    const std::string json = lightSetToJson(set);
    EXPECT_GT(json.size(), size_t(65536));
    EXPECT_LE(json.size(), kMaxLightJsonBytes);
    EXPECT_TRUE(lightSetFromJson(json) == set);
}

TEST(LightJson, RejectsMalformedAndHostileInputNamingTheField) {
    auto message = [](const std::string &json) {
        try {
            lightFromJson(json);
        } catch (const Error &e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    const std::string head = R"({"format":"dlls.light","version":1,)";
    EXPECT_NE(message("{").find("malformed"), std::string::npos);
    EXPECT_NE(message("[1,2]").find("object"), std::string::npos);
    // A number beyond double range names its field, in our words.
    const std::string overflow =
        message(R"({"format":"dlls.light","version":1,"intensity":1e999})");
    EXPECT_NE(overflow.find("malformed light JSON in \"intensity\""), std::string::npos)
        << overflow;
    EXPECT_EQ(overflow.find("json.exception"), std::string::npos) << overflow;
    EXPECT_NE(message(R"({"format":"other","version":1})").find("format"), std::string::npos);
    EXPECT_NE(message(R"({"format":"dlls.light","version":2})").find("version 2"),
              std::string::npos);
    EXPECT_NE(message(head + R"("alpha_s":"0.5"})").find("alpha_s"), std::string::npos);
    EXPECT_NE(message(head + R"("alpha_s":0})").find("alpha_s"), std::string::npos);
    EXPECT_NE(message(head + R"("alpha_s":1e999})").find("1e999"), std::string::npos);
    EXPECT_NE(message(head + R"("texture_rect":[1,2,3]})").find("texture_rect"), std::string::npos);
    EXPECT_NE(message(head + R"("texture_rect":[0,0,-5,5]})").find("width"), std::string::npos);
    EXPECT_NE(message(head + R"("colour":1})").find("colour"), std::string::npos);
    EXPECT_NE(message(head + R"("alpha_e":0.1,"alpha_e":0.2})").find("twice"), std::string::npos);
    EXPECT_NE(message(head + R"("gel":{"a":[[[[1]]]]}})").find("deeply"), std::string::npos);
    EXPECT_NE(message(head + R"("normalize":"fast"})").find("normalize"), std::string::npos);
    EXPECT_NE(message(std::string(kMaxLightJsonBytes + 1, ' ')).find("larger"), std::string::npos);
    EXPECT_NE(message(head + "\"gel\":\"" + std::string(2000, 'a') + "\"}").find("gel path"),
              std::string::npos);
}

std::span<const uint8_t> bytes(const std::string &s) {
    return {reinterpret_cast<const uint8_t *>(s.data()), s.size()};
}

TEST(SvgLight, StoresReadsReplacesAndRemovesLeavingTheRestUntouched) {
    const std::string svg =
        "<?xml version=\"1.0\"?>\n<!-- a <svg> in a comment -->\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" data-note='a > b' viewBox=\"0 0 10 10\">\n"
        "  <rect width=\"10\" height=\"10\"/>\n</svg>\n";
    EXPECT_FALSE(readSvgLight(bytes(svg)));
    const StoredLight a = storedLight();
    const std::string with = writeSvgLight(bytes(svg), &a);
    ASSERT_TRUE(readSvgLight(bytes(with)));
    EXPECT_TRUE(*readSvgLight(bytes(with)) == a);
    // Replacing keeps one light; removing gives back the original bytes.
    StoredLight b = a;
    b.params.alphaS = 0.5;
    const std::string replaced = writeSvgLight(bytes(with), &b);
    EXPECT_TRUE(*readSvgLight(bytes(replaced)) == b);
    EXPECT_EQ(writeSvgLight(bytes(replaced), nullptr), svg);
    // A self-closing root gets a body, and closes itself again when the light goes; an empty
    // root that was not self-closing stays as it was.
    for (const std::string empty : {"<svg xmlns='http://www.w3.org/2000/svg'/>",
                                    "<svg xmlns='http://www.w3.org/2000/svg' />\n",
                                    "<svg xmlns='http://www.w3.org/2000/svg'></svg>",
                                    "<svg xmlns='http://www.w3.org/2000/svg'>\n</svg>"}) {
        const std::string stored = writeSvgLight(bytes(empty), &a);
        EXPECT_TRUE(*readSvgLight(bytes(stored)) == a);
        EXPECT_EQ(writeSvgLight(bytes(writeSvgLight(bytes(stored), &b)), nullptr), empty);
    }
    // Someone else's <metadata id="dlls-light"> (RDF, no DLLS light) is kept through store,
    // replace and remove.
    const std::string foreign =
        "<svg xmlns='http://www.w3.org/2000/svg'>\n  <metadata id=\"dlls-light\"><rdf:RDF "
        "xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'/></metadata>\n</svg>";
    EXPECT_FALSE(readSvgLight(bytes(foreign)));
    const std::string withForeign = writeSvgLight(bytes(foreign), &a);
    EXPECT_NE(withForeign.find("rdf:RDF"), std::string::npos);
    EXPECT_EQ(writeSvgLight(bytes(writeSvgLight(bytes(withForeign), &b)), nullptr), foreign);
    EXPECT_EQ(writeSvgLight(bytes(foreign), nullptr), foreign);
}

// A copy of the stored block inside a comment, a CDATA section or a processing instruction is
// text, not the block: storing, replacing and removing keep it byte for byte (it had been cut).
TEST(SvgLight, CopiesOfTheBlockInCommentsAndCdataAreKept) {
    const StoredLight a = storedLight();
    const std::string plain =
        writeSvgLight(bytes("<svg xmlns='http://www.w3.org/2000/svg'>\n</svg>"), &a);
    const size_t from = plain.find("<metadata"), to = plain.find("</metadata>") + 11;
    ASSERT_NE(from, std::string::npos);
    const std::string block = plain.substr(from, to - from);
    const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg'>\n<!-- " + block +
                            " -->\n<style><![CDATA[" + block + "]]></style>\n<?note " + block +
                            " ?>\n<rect width='4' height='4'/>\n</svg>\n";
    EXPECT_FALSE(readSvgLight(bytes(svg)));
    StoredLight b = a;
    b.params.alphaS = 0.5;
    const std::string with = writeSvgLight(bytes(svg), &b);
    EXPECT_TRUE(*readSvgLight(bytes(with)) == b);
    EXPECT_NE(with.find("<!-- " + block + " -->"), std::string::npos);
    EXPECT_NE(with.find("<![CDATA[" + block + "]]>"), std::string::npos);
    EXPECT_NE(with.find("<?note " + block + " ?>"), std::string::npos);
    const std::string replaced = writeSvgLight(bytes(with), &a);
    EXPECT_TRUE(*readSvgLight(bytes(replaced)) == a);
    EXPECT_EQ(writeSvgLight(bytes(replaced), nullptr), svg);
}

// A document another writer re-serialized (Inkscape: the namespace on the root, the tags
// broken across lines, quotes as entities): storing replaces its light, removing removes it
// with the metadata block that held only it.
TEST(SvgLight, ReplacesALightAnotherWriterReserialized) {
    const std::string inkscape =
        "<svg\n   xmlns=\"http://www.w3.org/2000/svg\"\n   xmlns:dlls=\"urn:dlls:light:1\">\n"
        "  <metadata\n     id=\"dlls-light\">\n    <dlls:light>{&quot;format&quot;:"
        "&quot;dlls.light&quot;,&quot;version&quot;:1}</dlls:light>\n  </metadata>\n"
        "  <rect\n     width=\"4\"\n     height=\"4\" />\n</svg>\n";
    ASSERT_TRUE(readSvgLight(bytes(inkscape)));
    StoredLight b = storedLight();
    b.params.alphaS = 0.5;
    const std::string replaced = writeSvgLight(bytes(inkscape), &b);
    EXPECT_TRUE(*readSvgLight(bytes(replaced)) == b);
    const std::string removed = writeSvgLight(bytes(inkscape), nullptr);
    EXPECT_FALSE(readSvgLight(bytes(removed)));
    EXPECT_EQ(removed.find("metadata"), std::string::npos) << removed;
    EXPECT_NE(removed.find("<rect"), std::string::npos);
    // A metadata block holding something else too keeps it.
    const std::string shared =
        "<svg xmlns='http://www.w3.org/2000/svg' xmlns:d='urn:dlls:light:1'><metadata>"
        "<title>t</title><d:light>{\"format\":\"dlls.light\",\"version\":1}</d:light>"
        "</metadata></svg>";
    const std::string kept = writeSvgLight(bytes(shared), nullptr);
    EXPECT_FALSE(readSvgLight(bytes(kept)));
    EXPECT_NE(kept.find("<title>t</title>"), std::string::npos) << kept;
}

TEST(SvgLight, RejectsMalformedOrHostileMetadata) {
    const std::string open =
        "<svg xmlns='http://www.w3.org/2000/svg' "
        "xmlns:d='urn:dlls:light:1'><metadata>";
    auto code = [&](const std::string &svg) {
        try {
            readSvgLight(bytes(svg));
        } catch (const Error &e) {
            return int(e.code());
        }
        return 0;
    };
    EXPECT_EQ(code(open + "<d:light>{not json</d:light></metadata></svg>"), int(ErrorCode::Parse));
    EXPECT_EQ(code(open + "<d:light>{\"format\":\"dlls.light\",\"version\":1,\"alpha_e\":3}"
                          "</d:light></metadata></svg>"),
              int(ErrorCode::InvalidArgument));
    const std::string one = "<d:light>{\"format\":\"dlls.light\",\"version\":1}</d:light>";
    EXPECT_EQ(code(open + one + one + "</metadata></svg>"), int(ErrorCode::Parse));
    EXPECT_EQ(code(open + one + "</metadata>"), int(ErrorCode::Parse));  // not well-formed
    // Entities (a billion laughs) are refused before anything is expanded.
    EXPECT_EQ(code("<!DOCTYPE svg [<!ENTITY a 'aaaaaaaaaa'><!ENTITY b '&a;&a;&a;&a;'>]>" + open +
                   "<d:light>&b;</d:light></metadata></svg>"),
              int(ErrorCode::Parse));
    // The same element name in another namespace is not a light.
    EXPECT_EQ(code("<svg xmlns='http://www.w3.org/2000/svg'><light>junk</light></svg>"), 0);
}

}  // namespace
}  // namespace dlls
