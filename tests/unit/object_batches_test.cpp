// Objects drawn from their batch documents against the same objects drawn by librsvg from the
// whole document: the same pixels, whatever they reference (gradients in defs or in a flat
// group, <use> of a flat element, clip paths, a style sheet, patterns) and wherever they sit
// (nested groups with transforms and opacity), over several batches.
#include <gtest/gtest.h>
#include <librsvg/rsvg.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "image/cairo_image.h"
#include "scene/scene.h"
#include "scene/svg_objects.h"

namespace dlls {
namespace {

std::string documentWithReferences(int objects) {
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' "
           "viewBox='0 0 400 300' width='400' height='300'>"
           "<style>.warm { fill: url(#sunset); } #o7 { stroke: url(#inFlat); stroke-width: 3 }"
           "</style>"
           "<defs><linearGradient id='sunset'><stop offset='0' stop-color='#f80'/>"
           "<stop offset='1' stop-color='#802'/></linearGradient>"
           "<clipPath id='half'><rect x='0' y='0' width='400' height='150'/></clipPath>"
           "<pattern id='dots' width='6' height='6' patternUnits='userSpaceOnUse'>"
           "<circle cx='3' cy='3' r='2' fill='#036'/></pattern></defs>"
           "<rect width='400' height='300' fill='#eee'/>"
           // A flat group that holds a gradient and a shape others use.
           "<g id='flatGroup' transform='translate(5 5)'>"
           "<radialGradient id='inFlat'><stop offset='0' stop-color='#0f0'/>"
           "<stop offset='1' stop-color='#00f'/></radialGradient>"
           "<path id='star' d='M0 -8 L3 -2 L9 -2 L4 2 L6 8 L0 4 L-6 8 L-4 2 L-9 -2 L-3 -2 Z'/>"
           "</g>"
           "<g transform='rotate(7 200 150)' opacity='0.8'>";
    for (int k = 0; k < objects; ++k) {
        const int x = 10 + (k * 37) % 360, y = 10 + (k * 53) % 260;
        svg << "<g id='o" << k << "' data-height='" << 1 + k % 9 << "'";
        if (k % 5 == 0) svg << " class='warm'";
        if (k % 6 == 1) svg << " clip-path='url(#half)'";
        svg << " transform='translate(" << x << " " << y << ")'>";
        if (k % 4 == 2)
            svg << "<use xlink:href='#star' fill='url(#dots)'/>";
        else
            svg << "<rect width='18' height='11' rx='3' fill='url(#" << (k % 3 ? "inFlat" : "sunset")
                << ")'/>";
        svg << "</g>";
    }
    svg << "</g></svg>";
    return svg.str();
}

TEST(ObjectBatches, AnObjectDrawsAsFromTheWholeDocument) {
    const int n = 80;  // several batches
    const std::string svg = documentWithReferences(n);
    const std::span<const uint8_t> bytes{reinterpret_cast<const uint8_t *>(svg.data()),
                                         svg.size()};
    const SvgDocuments docs = prepareSvg(bytes, {}, Confinement{"", {}});
    ASSERT_GT(docs.objectBatches.documents.size(), 1u);
    ASSERT_EQ(docs.objects.size(), size_t(n));
    // Each batch holds its objects and not the others' (the point of batching).
    const std::string &first = docs.objectBatches.documents[0];
    EXPECT_NE(first.find("id=\"o0\""), std::string::npos);
    EXPECT_EQ(first.find("id=\"o" + std::to_string(n - 1) + "\""), std::string::npos);
    EXPECT_LT(first.size(), svg.size() / 2);
    EXPECT_TRUE(docs.full.empty());  // (no data-receives region to draw from it)

    // (Every object has its own id, so librsvg finds it in the document as written.)
    RsvgHandle *whole = rsvg_handle_new_from_data(
        reinterpret_cast<const guint8 *>(svg.data()), svg.size(), nullptr);
    ASSERT_NE(whole, nullptr);
    const auto scene = Scene::load(bytes, "", {});
    ASSERT_EQ(scene->objects().size(), size_t(n));
    const PixelGrid grid{{0, 0}, 1.5};
    const RsvgRectangle viewport{0, 0, 400 * grid.scale, 300 * grid.scale};
    int differing = 0;
    for (size_t k = 0; k < scene->objects().size(); ++k) {
        CairoImage expected(CAIRO_FORMAT_ARGB32, 600, 450), got(CAIRO_FORMAT_ARGB32, 600, 450);
        expected.draw([&](cairo_t *cr) {
            ASSERT_TRUE(rsvg_handle_render_layer(
                whole, cr, ("#" + scene->objects()[k].layerId).c_str(), &viewport, nullptr));
        });
        got.draw([&](cairo_t *cr) { scene->drawObject(k, cr, grid, 0, 0); });
        bool inked = false;
        for (int j = 0; j < 450; ++j) {
            const uint8_t *a = expected.data() + size_t(j) * expected.stride();
            const uint8_t *b = got.data() + size_t(j) * got.stride();
            differing += std::memcmp(a, b, 600 * 4) != 0;
            for (int i = 0; i < 600 * 4 && !inked; ++i) inked = a[i] != 0;
        }
        EXPECT_TRUE(inked) << "object " << k << " draws nothing";
    }
    EXPECT_EQ(differing, 0);
    g_object_unref(whole);
}

}  // namespace
}  // namespace dlls
