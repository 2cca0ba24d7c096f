// The safety pass over untrusted SVG: caps librsvg 2.54 lacks, confinement of the files a
// document names, and the images it inlines so that librsvg never opens a file itself.
#include <cairo.h>
#include <glib.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "core/error.h"
#include "scene/occluders.h"
#include "scene/scene.h"

namespace dlls {
namespace {

namespace fs = std::filesystem;

const std::string kHead =
    "<svg xmlns='http://www.w3.org/2000/svg' "
    "xmlns:xlink='http://www.w3.org/1999/xlink' viewBox='0 0 40 30'>";

std::shared_ptr<const Scene> load(const std::string &svg, const std::string &baseDir = "") {
    return Scene::load({reinterpret_cast<const uint8_t *>(svg.data()), svg.size()}, baseDir, {});
}

void expectRejected(const std::string &svg, const std::string &needle,
                    const std::string &baseDir = "") {
    try {
        load(svg, baseDir);
        ADD_FAILURE() << "accepted; expected '" << needle << "'";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

std::string base64(const std::string &bytes) {
    gchar *s = g_base64_encode(reinterpret_cast<const guchar *>(bytes.data()), bytes.size());
    std::string out(s);
    g_free(s);
    return out;
}

void writeFile(const fs::path &path, const std::string &bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// A solid w x h PNG of one colour (Cairo writes it).
void writePng(const fs::path &path, int w, int h, double r, double g, double b) {
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_write_to_png(s, path.c_str());
    cairo_surface_destroy(s);
}

// The flat layer's pixel at (x, y), 1 px per unit: 0xAARRGGBB.
uint32_t flatPixel(const Scene &scene, int x, int y) {
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 40, 30);
    cairo_t *cr = cairo_create(s);
    scene.drawFlat(cr, PixelGrid{{0, 0}, 1}, 0, 0);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    const uint32_t v = reinterpret_cast<const uint32_t *>(cairo_image_surface_get_data(s) +
                                                          y * cairo_image_surface_get_stride(s))[x];
    cairo_surface_destroy(s);
    return v;
}

class SvgSafety : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("dlls-svg-safety-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "doc" / "sub");
        fs::create_directories(root_ / "outside");
        doc_ = (root_ / "doc").string();
    }
    void TearDown() override { fs::remove_all(root_); }
    fs::path root_;
    std::string doc_;
};

TEST_F(SvgSafety, UseChainsCyclesAndFanOutAreBoundedBeforeLibrsvgRecurses) {
    // 2000 chained <use> overflowed librsvg's stack.
    std::string chain = kHead + "<defs><rect id='u0' width='1' height='1'/>";
    for (int i = 1; i < 2000; ++i)
        chain += "<use id='u" + std::to_string(i) + "' href='#u" + std::to_string(i - 1) + "'/>";
    expectRejected(chain + "</defs><use href='#u1999'/></svg>", "nests deeper than 128");
    expectRejected(
        kHead + "<g id='a'><use href='#b'/></g><g id='b'><use xlink:href='#a'/></g></svg>",
        "circular");
    // Ten levels of ten references: 10^10 elements once expanded.
    std::string fan = kHead + "<defs><rect id='l0' width='1' height='1'/>";
    for (int l = 1; l <= 10; ++l) {
        fan += "<g id='l" + std::to_string(l) + "'>";
        for (int k = 0; k < 10; ++k) fan += "<use href='#l" + std::to_string(l - 1) + "'/>";
        fan += "</g>";
    }
    expectRejected(fan + "</defs><use href='#l10'/></svg>", "expands to more than");
    // Patterns chained through fill="url(#...)" count the same way.
    std::string patterns =
        kHead +
        "<defs><pattern id='p0' width='1' height='1'><rect width='1' height='1'/></pattern>";
    for (int i = 1; i < 300; ++i)
        patterns += "<pattern id='p" + std::to_string(i) +
                    "' width='1' height='1'><rect width='1' height='1' fill='url(#p" +
                    std::to_string(i - 1) + ")'/></pattern>";
    expectRejected(patterns + "</defs><rect width='9' height='9' fill='url(#p299)'/></svg>",
                   "nests deeper");
    // A chain within the cap renders.
    std::string fine = kHead + "<defs><rect id='u0' width='40' height='30' fill='#ff0000'/>";
    for (int i = 1; i < 60; ++i)
        fine += "<use id='u" + std::to_string(i) + "' href='#u" + std::to_string(i - 1) + "'/>";
    const auto scene = load(fine + "</defs><use href='#u59'/></svg>");
    EXPECT_EQ(flatPixel(*scene, 20, 15), 0xFFFF0000u);
}

// librsvg draws an SVG image into a surface of the inner document's declared size: that size is
// counted in the document's one pixel budget, as a PNG's header is, before librsvg sees it (a
// 500-byte scene had taken 6.9 GB; an inner width of 16000, 2 GB; eight distinct ones, 2.9 GB).
// librsvg computes a filter over its whole region for every draw: a filtered raised object's
// mask is drawn once, at cell resolution (it had been drawn at 16 times the cells, in bands of
// 64 rows, each computing the whole 9-octave turbulence: over 150 s). Filtered objects: their
// own filter, an ancestor's, a descendant's, a style property's, a style sheet's.
TEST_F(SvgSafety, FilteredRaisedObjectsAreMaskedInOneDraw) {
    const std::string turbulence =
        "<filter id='t'><feTurbulence baseFrequency='0.05' numOctaves='9'/></filter>";
    const auto scene =
        load("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 400 300'><defs>" + turbulence +
             "</defs><rect id='own' x='10' y='10' width='300' height='200' filter='url(#t)' "
             "data-height='5'/><g filter='url(#t)'><rect id='inside' x='20' y='20' width='9' "
             "height='9' data-height='5'/></g><g id='holder' data-height='5'><rect x='40' y='40' "
             "width='9' height='9' style='fill:red;filter: url(#t)'/></g><rect id='plain' x='60.3' "
             "y='60.3' width='9' height='9' style='filter:none' data-height='5'/></svg>");
    std::map<std::string, bool> filtered;
    for (const SceneObject &o : scene->objects()) filtered[o.id] = o.filtered;
    EXPECT_EQ(filtered, (std::map<std::string, bool>{
                            {"own", true}, {"inside", true}, {"holder", true}, {"plain", false}}));
    const OccluderSet masks(*scene, 4.0, true);
    for (size_t k = 0; k < scene->objects().size(); ++k) {
        if (scene->objects()[k].filtered) {
            EXPECT_EQ(masks.occluders()[k].mask->edgeCells(), 0u);
        }
    }
    EXPECT_GT(masks.occluders()[3].mask->edgeCells(), 0u);  // the plain one keeps its outline
    // A style sheet that names a filter may apply it to anything.
    const auto sheet = load(
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'><style>"
        ".f { filter: url(#t) }</style><defs>" +
        turbulence + "</defs><rect class='f' width='9' height='9' data-height='5'/></svg>");
    EXPECT_TRUE(sheet->objects().at(0).filtered);
}

TEST_F(SvgSafety, SvgImagesCountTheirDeclaredSizeInThePixelBudget) {
    auto inner = [](const std::string &size) {
        return base64("<svg xmlns='http://www.w3.org/2000/svg' " + size +
                      "><rect width='10' height='10'/></svg>");
    };
    auto image = [&](const std::string &scheme, const std::string &size) {
        return "<image href='" + scheme + ";base64," + inner(size) + "' width='9' height='9'/>";
    };
    expectRejected(kHead + image("data:image/svg+xml", "width='16000' height='16000'") + "</svg>",
                   "more than 64 Mpx");
    expectRejected(kHead + image("DATA:IMAGE/SVG+XML", "width='20000' height='10'") + "</svg>",
                   "declares 20000 x 10 px");
    expectRejected(kHead + image("data:image/svg+xml", "width='1000em' height='1000em'") + "</svg>",
                   "more than 64 Mpx");
    expectRejected(kHead + image("data:image/svg+xml", "viewBox='0 0 16000 16000'") + "</svg>",
                   "more than 64 Mpx");
    std::string eight = kHead;
    for (int k = 0; k < 8; ++k)
        eight +=
            image("data:image/svg+xml", "width='3000' height='" + std::to_string(3000 + k) + "'");
    expectRejected(eight + "</svg>", "more than 64 Mpx");
    expectRejected(kHead + "<filter id='f'><feImage href='data:image/svg+xml;base64," +
                       inner("width='9000' height='9000'") +
                       "'/></filter><rect width='9' height='9' filter='url(#f)'/></svg>",
                   "more than 64 Mpx");
    // An image inside an image counts too; small ones, and relative sizes without a viewBox,
    // pass.
    const std::string nested = base64(
        "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
        "<image href='data:image/svg+xml;base64," +
        inner("width='9000' height='9000'") + "'/></svg>");
    expectRejected(kHead + "<image href='data:image/svg+xml;base64," + nested + "'/></svg>",
                   "more than 64 Mpx");
    EXPECT_NO_THROW(load(kHead + image("data:image/svg+xml", "width='300mm' height='2in'") +
                         image("data:image/svg+xml", "width='100%'") + "</svg>"));
}

TEST_F(SvgSafety, EmbeddedImagesOfAnyCaseAndKindPassTheSameChecks) {
    const std::string turbulence =
        "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'><filter id='f'>"
        "<feTurbulence numOctaves='100000'/></filter><rect width='10' height='10' "
        "filter='url(#f)'/></svg>";
    expectRejected(kHead + "<image href='DATA:IMAGE/SVG+XML;BASE64," + base64(turbulence) +
                       "' width='9' height='9'/></svg>",
                   "numOctaves");
    expectRejected(kHead + "<filter id='f'><feImage xlink:href='data:image/svg+xml;base64," +
                       base64(turbulence) +
                       "'/></filter><rect width='9' height='9' filter='url(#f)'/></svg>",
                   "numOctaves");
    expectRejected(
        kHead +
            "<image href='data:image/gif;base64,R0lGODlhAQABAAAAACw=' width='1' height='1'/></svg>",
        "PNG, JPEG or SVG");
    // A 262-byte PNG header claiming 40000 x 40000 pixels is refused before any decoder runs.
    std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
    png += std::string("\0\0\x9c\x40\0\0\x9c\x40\x08\x06\0\0\0", 13) + std::string(4 + 229, '\0');
    expectRejected(kHead + "<image href='data:image/png;base64," + base64(png) +
                       "' width='1' height='1'/></svg>",
                   "40000 x 40000");
    // A type that lies: bytes are what count.
    expectRejected(kHead + "<image href='data:image/png;base64," + base64(turbulence) +
                       "' width='1' height='1'/></svg>",
                   "numOctaves");
}

TEST_F(SvgSafety, FilesAreReadOnlyInsideTheDocumentsFolderAndInlined) {
    writePng(root_ / "doc" / "sub" / "green.png", 4, 4, 0, 1, 0);
    writePng(root_ / "outside" / "secret.png", 4, 4, 1, 0, 1);
    fs::create_symlink(root_ / "outside" / "secret.png", root_ / "doc" / "link.png");
    const std::string image =
        "' x='0' y='0' width='40' height='30' preserveAspectRatio='none'/></svg>";
    // Inside: read by us and inlined; librsvg, given no base file, draws it.
    const auto scene = load(kHead + "<image href='sub/green.png" + image, doc_);
    EXPECT_EQ(flatPixel(*scene, 20, 15), 0xFF00FF00u);
    const auto escaped = load(kHead + "<image href='sub/gr%65en.png" + image, doc_);
    EXPECT_EQ(flatPixel(*escaped, 20, 15), 0xFF00FF00u);
    // Outside, by "..", by absolute path, by file: URL, through a symlink: refused.
    expectRejected(kHead + "<image href='../outside/secret.png" + image,
                   "outside the document's folder", doc_);
    expectRejected(kHead + "<image href='" + (root_ / "outside" / "secret.png").string() + image,
                   "outside the document's folder", doc_);
    expectRejected(
        kHead + "<image href='file://" + (root_ / "outside" / "secret.png").string() + image,
        "outside the document's folder", doc_);
    expectRejected(kHead + "<image href='link.png" + image, "outside the document's folder", doc_);
    expectRejected(kHead + "<image href='/etc/passwd" + image, "outside the document's folder",
                   doc_);
    expectRejected(kHead + "<image href='http://example.com/a.png" + image, "no http: URLs", doc_);
    // Without a folder, nothing relative is read.
    expectRejected(kHead + "<image href='sub/green.png" + image, "needs the document's folder");
}

// A host may allow further folders (a shared asset library): files there are read, after
// symlinks, like the document's own; a link inside an allowed folder leading out is refused.
TEST_F(SvgSafety, FoldersTheHostAllowsAreReadLikeTheDocumentsOwn) {
    fs::create_directories(root_ / "library");
    writePng(root_ / "library" / "blue.png", 4, 4, 0, 0, 1);
    writePng(root_ / "outside" / "secret.png", 4, 4, 1, 0, 1);
    fs::create_symlink(root_ / "outside" / "secret.png", root_ / "library" / "link.png");
    const std::string image =
        "' x='0' y='0' width='40' height='30' preserveAspectRatio='none'/></svg>";
    const std::string svg = kHead + "<image href='../library/blue.png" + image;
    expectRejected(svg, "outside the document's folder", doc_);
    const Confinement files{doc_, {(root_ / "library").string()}};
    auto loadWith = [&](const std::string &document) {
        return Scene::load({reinterpret_cast<const uint8_t *>(document.data()), document.size()},
                           files, {});
    };
    EXPECT_EQ(flatPixel(*loadWith(svg), 20, 15), 0xFF0000FFu);
    const std::string absolute = (root_ / "library" / "blue.png").string();
    EXPECT_EQ(flatPixel(*loadWith(kHead + "<image href='" + absolute + image), 20, 15),
              0xFF0000FFu);
    for (const std::string &outside :
         {std::string("../library/link.png"), std::string("../outside/secret.png")})
        try {
            loadWith(kHead + "<image href='" + outside + image);
            ADD_FAILURE() << outside << " was read";
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("outside the document's folder"),
                      std::string::npos)
                << e.what();
        }
}

TEST_F(SvgSafety, SvgFilesAnImageNamesAreCheckedToo) {
    writeFile(root_ / "doc" / "inner.svg",
              "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'><filter id='f'>"
              "<feTurbulence numOctaves='64'/></filter><rect width='10' height='10' "
              "filter='url(#f)'/></svg>");
    expectRejected(kHead + "<image href='inner.svg' width='9' height='9'/></svg>", "numOctaves",
                   doc_);
    writeFile(root_ / "doc" / "self.svg",
              "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'><image "
              "href='self.svg' width='9' height='9'/></svg>");
    expectRejected(kHead + "<image href='self.svg' width='9' height='9'/></svg>", "includes itself",
                   doc_);
    writeFile(root_ / "doc" / "blue.svg",
              "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'><rect width='10' "
              "height='10' fill='#0000ff'/></svg>");
    const auto scene = load(
        kHead + "<image href='blue.svg' width='40' height='30' preserveAspectRatio='none'/></svg>",
        doc_);
    EXPECT_EQ(flatPixel(*scene, 20, 15), 0xFF0000FFu);
}

TEST_F(SvgSafety, OtherWaysOutOfTheDocumentAreRefused) {
    writeFile(root_ / "doc" / "other.svg",
              "<svg xmlns='http://www.w3.org/2000/svg'><rect id='a' width='1' height='1'/></svg>");
    expectRejected(kHead + "<use href='other.svg#a'/></svg>", "refers to another file", doc_);
    expectRejected(kHead + "<rect width='9' height='9' fill='url(other.svg#g)'/></svg>",
                   "refers outside", doc_);
    expectRejected(
        kHead + "<rect width='9' height='9' style='fill: URL( \"other.svg#g\" )'/></svg>",
        "refers outside", doc_);
    expectRejected(kHead + "<style>@import url(other.css);</style></svg>", "@import", doc_);
    expectRejected(kHead + "<style>rect { fill: url(other.svg#g) }</style></svg>", "refers outside",
                   doc_);
}

TEST_F(SvgSafety, AttributeTextAndElementFloodsAreCapped) {
    std::string attributes = kHead + "<rect";
    for (int i = 0; i < 2000; ++i) attributes += " data-a" + std::to_string(i) + "='1'";
    expectRejected(attributes + "/></svg>", "attributes; the limit is 1024");
    expectRejected(kHead + "<text>" + std::string(70000, 'x') + "</text></svg>",
                   "more than 65536 characters of text");
    expectRejected(kHead + "<desc>" + std::string(9u << 20, 'x') + "</desc></svg>", "MiB of text");
}

// Raised objects are capped, and all occluder masks share one memory budget (64 raised
// full-canvas rectangles once took 3.5 GB and ran out of memory).
TEST_F(SvgSafety, RaisedObjectsAreCappedAndMasksShareOneBudget) {
    std::string many = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4000 3000'>";
    for (int i = 0; i < 64; ++i)
        many += "<rect width='4000' height='3000' data-height='5' opacity='0.1'/>";
    const auto scene = load(many + "</svg>");
    ASSERT_EQ(scene->objects().size(), 64u);
    const double scale = maskScaleFor(*scene, 4);
    const OccluderSet set(*scene, scale, false);
    int64_t cells = 0;
    for (const Occluder &o : set.occluders()) cells += int64_t(o.mask->width()) * o.mask->height();
    EXPECT_LT(scale, 4);
    EXPECT_LE(cells, kMaxMaskCells + kMaxMaskCells / 50);  // (plus each mask's margin)
    EXPECT_GT(cells, kMaxMaskCells / 2);                   // and not needlessly coarse
    // The budget follows the output's pixels: an output of 16 x 12 pixels at a huge zoom masks
    // with at most kMinMaskBudget cells, not 8000 a side per object. (Renders pass the canvas at
    // their scale as the output, so that bands and tiles mask alike.)
    const double tiny = maskScaleFor(*scene, 1e248, 16 * 12);
    const OccluderSet small(*scene, tiny, false);
    int64_t smallCells = 0;
    for (const Occluder &o : small.occluders())
        smallCells += int64_t(o.mask->width()) * o.mask->height();
    EXPECT_LE(smallCells, kMinMaskBudget + kMinMaskBudget / 20);
    std::string flood = kHead;
    for (size_t i = 0; i <= kMaxRaisedObjects; ++i) flood += "<rect width='1' height='1' data-height='1'/>";
    expectRejected(flood + "</svg>", "raises more than 100000 objects");
    std::string regions = kHead;
    for (size_t i = 0; i <= kMaxReceiveRegions; ++i)
        regions += "<rect width='1' height='1' data-receives='key'/>";
    expectRejected(regions + "</svg>", "has more than 4096 data-receives regions");
}

}  // namespace
}  // namespace dlls
