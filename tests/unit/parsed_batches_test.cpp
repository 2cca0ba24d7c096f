// Batch documents parsed on demand within a budget of bytes: the least recently used go first,
// a document parsed again draws what it drew, and librsvg's refusal is an error.
#include <gtest/gtest.h>
#include <librsvg/rsvg.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/cairo_image.h"
#include "scene/parsed_batches.h"

namespace dlls {
namespace {

std::string documentWithSquare(int k) {
    return "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 40'><rect id='r' x='" +
           std::to_string(k) + "' y='" + std::to_string(9 - k) +
           "' width='9' height='7' fill='#336699'/></svg>";
}

std::vector<uint8_t> drawn(RsvgHandle *handle) {
    CairoImage image(CAIRO_FORMAT_ARGB32, 40, 40);
    const RsvgRectangle viewport{0, 0, 40, 40};
    image.draw([&](cairo_t *cr) {
        EXPECT_TRUE(rsvg_handle_render_layer(handle, cr, "#r", &viewport, nullptr));
    });
    std::vector<uint8_t> pixels;
    for (int j = 0; j < 40; ++j)
        pixels.insert(pixels.end(), image.data() + size_t(j) * image.stride(),
                      image.data() + size_t(j) * image.stride() + 160);
    return pixels;
}

TEST(ParsedBatches, KeepsTheRecentlyUsedWithinItsBudgetAndParsesTheRestAgain) {
    std::vector<std::string> documents;
    for (int k = 0; k < 6; ++k) documents.push_back(documentWithSquare(k));
    const size_t size = documents[0].size();
    std::vector<std::vector<uint8_t>> first;
    {
        ParsedBatches all(documents, 6 * size);
        for (size_t b = 0; b < 6; ++b) first.push_back(drawn(all.handle(b)));
        for (size_t b = 0; b < 6; ++b) all.handle(b);
        EXPECT_EQ(all.parses(), 6u);  // all fit: each parsed once
    }
    ParsedBatches three(documents, 3 * size);
    for (size_t b = 0; b < 3; ++b) three.handle(b);
    three.handle(0);  // 0 is now the most recent: 1 goes first
    three.handle(3);
    EXPECT_EQ(three.parses(), 4u);
    three.handle(0);
    three.handle(2);
    EXPECT_EQ(three.parses(), 4u);  // both kept
    three.handle(1);                // dropped before, parsed again (dropping 3)
    EXPECT_EQ(three.parses(), 5u);
    for (size_t b = 0; b < 6; ++b) EXPECT_EQ(drawn(three.handle(b)), first[b]) << b;
    // A budget smaller than one document still keeps the one asked for.
    ParsedBatches none(documents, 1);
    EXPECT_EQ(drawn(none.handle(4)), first[4]);
    EXPECT_EQ(drawn(none.handle(5)), first[5]);
    EXPECT_EQ(drawn(none.handle(4)), first[4]);
    EXPECT_EQ(none.parses(), 3u);
}

TEST(ParsedBatches, ADocumentLibrsvgRefusesIsAnError) {
    ParsedBatches batches({documentWithSquare(1), "<svg xmlns='http://www.w3.org/2000/svg'><rect"},
                          1 << 20);
    EXPECT_NE(batches.handle(0), nullptr);
    try {
        batches.handle(1);
        ADD_FAILURE() << "parsed";
    } catch (const Error &e) {
        EXPECT_EQ(e.code(), ErrorCode::Parse);
        EXPECT_NE(std::string(e.what()).find("librsvg cannot load the SVG"), std::string::npos);
    }
}

}  // namespace
}  // namespace dlls
