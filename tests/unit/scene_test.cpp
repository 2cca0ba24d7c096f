// The SVG scene: heights, overrides, ids, and refusal of hostile documents.
#include <gtest/gtest.h>

#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"

namespace dlls {
namespace {

std::shared_ptr<const Scene> load(const std::string &svg,
                                  std::vector<HeightOverride> overrides = {}) {
    return Scene::load({reinterpret_cast<const uint8_t *>(svg.data()), svg.size()}, "", overrides);
}

void expectRejected(const std::string &svg, const std::string &needle) {
    try {
        load(svg);
        ADD_FAILURE() << "accepted; expected '" << needle << "'";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

const char *kHead = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='10 20 300 200'>";

TEST(Scene, HeightsElevationsGroupsAndOverrides) {
    const auto scene =
        load(std::string(kHead) +
             "<rect id='flat' x='0' y='0' width='10' height='10'/>"
             "<rect id='tall' x='20' y='30' width='10' height='10' data-height='12.5'/>"
             "<g id='group' data-height='4' data-elevation='3'><rect x='50' y='50' width='5' "
             "height='5'/>"
             "<rect x='70' y='50' width='5' height='5' data-height='99'/></g>"
             "<circle cx='100' cy='100' r='5' data-height='2'/></svg>");
    EXPECT_EQ(scene->canvas().x, 10);
    EXPECT_EQ(scene->canvas().width, 300);
    ASSERT_EQ(scene->objects().size(), 3u);
    EXPECT_EQ(scene->objects()[0].id, "tall");
    EXPECT_EQ(scene->objects()[0].height, 12.5);
    EXPECT_NEAR(scene->objects()[0].bounds.x, 20, 1e-9);
    EXPECT_EQ(scene->objects()[1].id, "group");  // one object: the union of its children
    EXPECT_EQ(scene->objects()[1].elevation, 3);
    EXPECT_NEAR(scene->objects()[1].bounds.width, 25, 1e-9);
    EXPECT_EQ(scene->objects()[2].id.rfind("dlls-object-", 0), 0u);  // an id was assigned
    EXPECT_EQ(scene->tallestTop(), 12.5);

    const auto overridden =
        load(std::string(kHead) +
                 "<rect id='a' x='0' y='0' width='10' height='10'/>"
                 "<rect id='b' x='20' y='0' width='10' height='10' data-height='5'/></svg>",
             {{"a", 7, 1}, {"b", 0, 0}});
    ASSERT_EQ(overridden->objects().size(), 1u);
    EXPECT_EQ(overridden->objects()[0].id, "a");
    EXPECT_EQ(overridden->objects()[0].top(), 8);
    EXPECT_THROW(load(std::string(kHead) + "</svg>", {{"missing", 1, 0}}), Error);
}

// A raised object's shape is drawn at full opacity through its ancestors (its coverage is its
// mask); the flat art beside it in a translucent group keeps the group's opacity.
TEST(Scene, FlatArtKeepsTheOpacityOfGroupsWithRaisedObjects) {
    const auto scene = load(std::string(kHead) +
                            "<g opacity='0.5' style='fill:#000000'><rect x='10' y='20' width='20' "
                            "height='20'/><rect x='60' y='20' width='20' height='20' "
                            "data-height='3'/></g><g opacity='0.5'><rect x='110' y='20' "
                            "width='20' height='20'/><rect x='160' y='20' width='20' height='20' "
                            "data-height='3'/></g></svg>");
    ASSERT_EQ(scene->objects().size(), 2u);
    auto alphaAt = [](const std::function<void(cairo_t *)> &draw, int x, int y) {
        cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 300, 200);
        cairo_t *cr = cairo_create(s);
        draw(cr);
        cairo_destroy(cr);
        cairo_surface_flush(s);
        const uint32_t pixel = reinterpret_cast<const uint32_t *>(
            cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s))[x];
        cairo_surface_destroy(s);
        return int(pixel >> 24);
    };
    const PixelGrid grid{{10, 20}, 1};
    for (const int x : {10, 110}) {  // (canvas x + 10, y + 10 in the window)
        EXPECT_NEAR(alphaAt([&](cairo_t *cr) { scene->drawFlat(cr, grid, 0, 0); }, x, 10), 128, 1)
            << x;
        EXPECT_EQ(alphaAt([&](cairo_t *cr) { scene->drawFlat(cr, grid, 0, 0); }, x + 50, 10), 0);
    }
    for (size_t k = 0; k < 2; ++k)
        EXPECT_EQ(alphaAt([&](cairo_t *cr) { scene->drawObjectShape(k, cr, grid, 0, 0); },
                          60 + 100 * int(k), 10),
                  255)
            << k;
}

// A render's output saved into the document (the marker, or the older layer's id) is not part
// of the scene: not an object, not drawn, its images not read.
TEST(Scene, AHostsRenderOutputInTheDocumentIsSkipped) {
    const std::string design = "<rect x='10' y='20' width='20' height='20' fill='#000'/>"
                               "<rect id='raised' x='60' y='20' width='20' height='20' "
                               "data-height='3'/>";
    const std::string output =
        "<g data-dlls-output='light-layer'><image x='10' y='20' width='300' height='200' "
        "href='missing.png'/><rect x='100' y='20' width='20' height='20' data-height='9'/></g>"
        "<defs><clipPath data-dlls-output='clip' id='c'><rect width='5' height='5'/></clipPath>"
        "</defs><g id='dlls-light-layer'><rect x='150' y='20' width='20' height='20' "
        "fill='#000'/></g>";
    const auto plain = load(std::string(kHead) + design + "</svg>");
    const auto saved = load(std::string(kHead) + design + output + "</svg>");
    ASSERT_EQ(saved->objects().size(), 1u);
    EXPECT_EQ(saved->objects()[0].id, "raised");
    auto flat = [](const Scene &scene) {
        cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 300, 200);
        cairo_t *cr = cairo_create(s);
        scene.drawFlat(cr, PixelGrid{{10, 20}, 1}, 0, 0);
        cairo_destroy(cr);
        cairo_surface_flush(s);
        const auto *data = cairo_image_surface_get_data(s);
        std::vector<uint8_t> pixels(data, data + cairo_image_surface_get_stride(s) * 200);
        cairo_surface_destroy(s);
        return pixels;
    };
    EXPECT_EQ(flat(*saved), flat(*plain));
}

TEST(Scene, IdsLibrsvgCannotLookUpStillCastShadows) {
    // An id with a quote, '#' and a space once failed the whole scene.
    const auto scene =
        load(std::string(kHead) +
             "<rect id='a&quot;#b c' x='20' y='30' width='10' height='10' data-height='4'/>"
             "<rect id='plain' x='60' y='30' width='10' height='10' data-height='4'/></svg>");
    ASSERT_EQ(scene->objects().size(), 2u);
    EXPECT_EQ(scene->objects()[0].id, "a\"#b c");  // reported as the document names it
    EXPECT_NEAR(scene->objects()[0].bounds.x, 20, 1e-9);
    EXPECT_EQ(scene->objects()[1].layerId, "plain");
}

TEST(Scene, RefusesMalformedAndHostileDocuments) {
    expectRejected("", "empty");
    expectRejected("<svg xmlns='http://www.w3.org/2000/svg'><rect></svg>", "malformed SVG");
    expectRejected("<html/>", "not <svg>");
    expectRejected(std::string(kHead) + "<rect data-height='tall'/></svg>", "data-height");
    expectRejected(std::string(kHead) + "<rect data-height='-3'/></svg>", "data-height");
    expectRejected(std::string(kHead) + "<rect data-height='1' data-elevation='nan'/></svg>",
                   "data-elevation");
    // Billion laughs: entity declarations are refused before anything expands.
    expectRejected(
        "<?xml version='1.0'?><!DOCTYPE svg [<!ENTITY a 'aaaaaaaaaa'>"
        "<!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'><!ENTITY c '&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;'>]>"
        "<svg xmlns='http://www.w3.org/2000/svg'><text>&c;</text></svg>",
        "entit");
    expectRejected(
        "<!DOCTYPE svg [<!ENTITY x SYSTEM 'file:///etc/passwd'>]>"
        "<svg xmlns='http://www.w3.org/2000/svg'><text>&x;</text></svg>",
        "entities");
    expectRejected(std::string(kHead) +
                       "<xi:include xmlns:xi='http://www.w3.org/2001/XInclude' href='/etc/passwd' "
                       "parse='text'/></svg>",
                   "XInclude");
    expectRejected(
        std::string(kHead) + "<filter><feTurbulence numOctaves='100000'/></filter></svg>",
        "numOctaves");
    expectRejected(std::string(kHead) +
                       "<image href='data:image/bmp;base64,Qk0=' width='1' height='1'/></svg>",
                   "PNG, JPEG or SVG");
    expectRejected("<svg xmlns='http://www.w3.org/2000/svg' width='0' height='10'/>", "canvas");
    std::string flood(kHead);
    for (int i = 0; i < 200001; ++i) flood += "<g/>";
    expectRejected(flood + "</svg>", "more than 200000 elements");
}

}  // namespace
}  // namespace dlls
