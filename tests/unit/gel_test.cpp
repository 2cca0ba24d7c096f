// Gels: OpenImageIO files (sRGB 8-bit decoded, EXR linear, alpha multiplies), SVG gels, and the
// lookup convention.
#include "image/gel.h"

#include <OpenImageIO/imageio.h>
#include <glib.h>
#include <gtest/gtest.h>

#include <png.h>
#include <memory>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/error.h"
#include "image/color.h"

namespace dlls {
namespace {

std::string tempPath(const std::string &name) {
    return (std::filesystem::temp_directory_path() /
            ("dlls-gel-" + std::to_string(::getpid()) + name))
        .string();
}

template <class T>
void writeImage(const std::string &path, int w, int h, int channels, OIIO::TypeDesc type,
                const std::vector<T> &pixels) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, channels, type);
    if (channels == 4) spec.alpha_channel = 3;
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(type, pixels.data()));
    out->close();
}

// Texels are finite, non-negative and at most kMaxGelValue: a corrupt file's garbage (a
// fuzzed EXR gave FLT_MAX-sized values, nondeterministically) cannot overflow the light.
TEST(Gel, TexelsAreClampedToATransmissionsRange) {
    const Gel gel(2, 1, {1e30f, -1.0f, std::nanf(""), 0.5f, 70000.0f, INFINITY});
    EXPECT_EQ(gel.texels(), (std::vector<float>{kMaxGelValue, 0, 0, 0.5f, kMaxGelValue, 0}));
    EXPECT_EQ(gel.peak(), kMaxGelValue);
}

// A gel the document embeds ("#id": an element's data: URL), with a gel file's checks and no
// file read: an href to a file, a missing id and a refused format are errors.
TEST(Gel, EmbeddedGelsComeFromTheDocumentsDataUrls) {
    auto doc = [](const std::string &image) {
        const std::string svg =
            "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink'>"
            "<defs>" +
            image + "</defs></svg>";
        return std::vector<uint8_t>(svg.begin(), svg.end());
    };
    const std::string red =
        "%3Csvg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1 1'%3E"
        "%3Crect width='1' height='1' fill='%23ff0000'/%3E%3C/svg%3E";
    for (const std::string attr : {"href", "xlink:href"}) {
        const auto gel = Gel::loadEmbedded(
            doc("<image id='g' " + attr + "=\"data:image/svg+xml," + red + "\"/>"), "g", 8);
        EXPECT_NEAR(gel->texels()[0], 1.0f, 1e-3f);
        EXPECT_NEAR(gel->texels()[1], 0.0f, 1e-3f);
    }
    auto code = [&](const std::string &image, const std::string &id) {
        try {
            Gel::loadEmbedded(doc(image), id, 8);
        } catch (const Error &e) {
            return e.code();
        }
        return ErrorCode::Internal;
    };
    EXPECT_EQ(code("<image id='g' href='gel.png'/>", "g"), ErrorCode::Unsupported);
    EXPECT_EQ(code("<image id='g' href='data:image/svg+xml," + red + "'/>", "h"), ErrorCode::Parse);
    EXPECT_EQ(code("<image id='g' href='data:image/bmp;base64,Qk0='/>", "g"),
              ErrorCode::Unsupported);
}

TEST(Gel, PngIsSrgbDecodedAndAlphaMultipliesTransmission) {
    const std::string path = tempPath("a.png");
    // 2 x 1: opaque sRGB 128 grey; half-transparent white.
    writeImage<uint8_t>(path, 2, 1, 4, OIIO::TypeDesc::UINT8,
                        {128, 128, 128, 255, 255, 255, 255, 128});
    const auto gel = Gel::load(path);
    std::filesystem::remove(path);
    ASSERT_EQ(gel->width(), 2);
    EXPECT_NEAR(gel->texels()[0], srgbToLinear(128 / 255.0f), 1e-4);  // 0.2158
    EXPECT_NEAR(gel->texels()[3], 128 / 255.0f, 2e-3);                // white x alpha
}

// PNG gels are decoded by libpng (not OpenImageIO): every layout a PNG can hold reads as the
// file's values, written here by an independent writer (OpenImageIO) and by libpng interlaced.
TEST(Gel, PngLayoutsReadAsTheirValues) {
    const std::string path = tempPath("layouts.png");
    writeImage<uint16_t>(path, 2, 1, 3, OIIO::TypeDesc::UINT16,
                         {32768, 0, 65535, 1000, 2000, 3000});
    auto gel = Gel::load(path);
    EXPECT_FLOAT_EQ(gel->texels()[0], srgbToLinear(32768 / 65535.0f));
    EXPECT_EQ(gel->texels()[1], 0.0f);
    EXPECT_FLOAT_EQ(gel->texels()[2], 1.0f);
    EXPECT_FLOAT_EQ(gel->texels()[5], srgbToLinear(3000 / 65535.0f));
    writeImage<uint8_t>(path, 2, 1, 1, OIIO::TypeDesc::UINT8, {64, 200});  // grey
    gel = Gel::load(path);
    for (int c = 0; c < 3; ++c) {
        EXPECT_FLOAT_EQ(gel->texels()[c], srgbToLinear(64 / 255.0f));
        EXPECT_FLOAT_EQ(gel->texels()[3 + c], srgbToLinear(200 / 255.0f));
    }
    // (OpenImageIO's writer takes associated alpha: it stores 8192 / 16384 of full scale.)
    writeImage<uint16_t>(path, 1, 1, 4, OIIO::TypeDesc::UINT16, {65535, 8192, 0, 16384});
    gel = Gel::load(path);
    EXPECT_NEAR(gel->texels()[0], 16384 / 65535.0f, 1e-6);  // white x alpha
    EXPECT_NEAR(gel->texels()[1], srgbToLinear(0.5f) * (16384 / 65535.0f), 1e-5);

    // Adam7-interlaced 8-bit RGB, 5 x 3: the same texels as the rows it stores.
    std::vector<uint8_t> rgb(5 * 3 * 3);
    for (size_t k = 0; k < rgb.size(); ++k) rgb[k] = uint8_t(k * 5);
    {
        FILE *file = std::fopen(path.c_str(), "wb");
        ASSERT_TRUE(file);
        png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
        png_infop info = png_create_info_struct(png);
        png_init_io(png, file);
        png_set_IHDR(png, info, 5, 3, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_ADAM7,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        std::vector<png_bytep> rows;
        for (int y = 0; y < 3; ++y) rows.push_back(&rgb[size_t(y) * 15]);
        png_write_image(png, rows.data());
        png_write_end(png, nullptr);
        png_destroy_write_struct(&png, &info);
        std::fclose(file);
    }
    gel = Gel::load(path);
    std::filesystem::remove(path);
    ASSERT_EQ(gel->width(), 5);
    ASSERT_EQ(gel->height(), 3);
    for (size_t k = 0; k < rgb.size(); ++k)
        ASSERT_FLOAT_EQ(gel->texels()[k], srgbToLinear(rgb[k] / 255.0f)) << k;
}

// A PNG whose data is cut short or corrupt is refused with libpng's reason, after the header
// passed.
TEST(Gel, TruncatedPngDataIsRefused) {
    const std::string path = tempPath("cut.png");
    std::vector<uint8_t> noise(64 * 64 * 3);
    for (size_t k = 0; k < noise.size(); ++k) noise[k] = uint8_t((k * 2654435761u) >> 13);
    writeImage<uint8_t>(path, 64, 64, 3, OIIO::TypeDesc::UINT8, noise);
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    in.close();
    std::ofstream(path, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    try {
        Gel::load(path);
        ADD_FAILURE() << "a truncated PNG loaded";
    } catch (const Error &e) {
        EXPECT_EQ(e.code(), ErrorCode::Parse);
        EXPECT_NE(std::string(e.what()).find("cannot read gel"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

TEST(Gel, ExrIsLinearAndTheLookupFollowsTheConvention) {
    const std::string path = tempPath("b.exr");
    // 2 x 2 RGB: distinct texels; row 0 is the top of the rectangle.
    writeImage<float>(path, 2, 2, 3, OIIO::TypeDesc::FLOAT,
                      {0.1f, 0, 0, 0.2f, 0, 0, 0.3f, 0, 0, 0.4f, 0, 0});
    const auto gel = Gel::load(path);
    std::filesystem::remove(path);
    EXPECT_FLOAT_EQ(gel->sample({0.25, 0.25})[0], 0.1f);  // texel centres
    EXPECT_FLOAT_EQ(gel->sample({0.75, 0.25})[0], 0.2f);
    EXPECT_FLOAT_EQ(gel->sample({0.25, 0.75})[0], 0.3f);
    EXPECT_FLOAT_EQ(gel->sample({0.5, 0.5})[0], 0.25f);  // bilinear between centres
    EXPECT_FLOAT_EQ(gel->sample({0.0, 0.0})[0], 0.1f);   // clamped to the edge texels inside
    EXPECT_FLOAT_EQ(gel->sample({1.0, 1.0})[0], 0.4f);
    EXPECT_EQ(gel->sample({-1e-9, 0.5})[0], 0.0f);  // exactly 0 beside the gel
    EXPECT_EQ(gel->sample({0.5, 1.0 + 1e-9})[0], 0.0f);
}

TEST(Gel, SvgGelsAndBadFiles) {
    const std::string svg = tempPath("c.svg"), bad = tempPath("d.png");
    std::ofstream(svg) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                          "<rect width='10' height='10' fill='#ff0000'/></svg>";
    std::ofstream(bad) << "not an image";
    const auto gel = Gel::load(svg, 64);
    EXPECT_EQ(gel->width(), 64);
    EXPECT_EQ(gel->height(), 32);
    EXPECT_NEAR(gel->sample({0.2, 0.5})[0], 1.0, 1e-3);  // red, left half
    EXPECT_NEAR(gel->sample({0.2, 0.5})[1], 0.0, 1e-3);
    EXPECT_NEAR(gel->sample({0.8, 0.5})[0], 0.0, 1e-3);  // transparent: no light
    EXPECT_THROW(Gel::load(bad), Error);
    EXPECT_THROW(Gel::load(tempPath("missing.png")), Error);
    std::filesystem::remove(svg);
    std::filesystem::remove(bad);
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

void expectGelRefused(const std::string &name, const std::string &bytes,
                      const std::string &needle) {
    const std::string path = tempPath(name);
    std::ofstream(path, std::ios::binary) << bytes;
    try {
        Gel::load(path);
        ADD_FAILURE() << name << " was accepted";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

// A DDS volume texture (16 x 16 x 8, uncompressed RGBA): OpenImageIO would write every slice
// into a buffer sized for one. Gels are sniffed, never trusted by name: DDS, TIFF and BMP are
// refused, whatever the file is called.
TEST(Gel, OnlyPngJpegExrAndSvgAreDecodedWhateverTheName) {
    std::vector<uint32_t> header(32, 0);  // "DDS " + the 124-byte header
    header[0] = 0x20534444;               // "DDS "
    header[1] = 124;
    header[2] = 0x1 | 0x2 | 0x4 | 0x1000 | 0x800000;  // caps, height, width, pixel format, depth
    header[3] = 16;                                   // height
    header[4] = 16;                                   // width
    header[5] = 64;                                   // pitch
    header[6] = 8;                                    // depth
    header[19] = 32;                                  // pixel format size
    header[20] = 0x40 | 0x1;                          // RGB with alpha
    header[22] = 32;                                  // bits per pixel
    header[23] = 0x00ff0000;
    header[24] = 0x0000ff00;
    header[25] = 0x000000ff;
    header[26] = 0xff000000;
    header[27] = 0x1000 | 0x8;  // texture, complex
    header[28] = 0x200000;      // volume
    std::string dds(reinterpret_cast<const char *>(header.data()), 128);
    dds += std::string(16 * 16 * 8 * 4, char(0x7f));
    const std::string tiff("II*\0\x08\0\0\0\0\0", 10), bmp("BM\0\0\0\0", 6);
    for (const auto &[name, bytes] : {std::pair{"volume.png", dds}, std::pair{"volume.dds", dds},
                                      std::pair{"a.tif", tiff}, std::pair{"b.png", bmp}}) {
        const std::string path = tempPath(name);
        std::ofstream(path, std::ios::binary) << bytes;
        try {
            Gel::load(path);
            ADD_FAILURE() << name << " was accepted as a gel";
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("gels are PNG, JPEG, EXR or SVG"),
                      std::string::npos)
                << e.what();
        }
        std::filesystem::remove(path);
    }
}

// Headers that claim more than the caps are refused from their first bytes, before OpenEXR or
// libpng allocate for them (a 969-byte EXR claiming 2^30 lines cost 2 GB inside OpenEXR).
// An SVG gel's own SVG images count their declared size too (librsvg draws them at it).
TEST(Gel, AnSvgGelsImagesCountTheirDeclaredSize) {
    const std::string inner =
        "%3Csvg xmlns='http://www.w3.org/2000/svg' width='16000' "
        "height='16000'%3E%3C/svg%3E";
    const std::string gel =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4 4'>"
        "<image href=\"data:image/svg+xml," +
        inner + "\" width='4' height='4'/></svg>";
    const std::unique_ptr<gchar, decltype(&g_free)> encoded(
        g_base64_encode(reinterpret_cast<const guchar *>(gel.data()), gel.size()), &g_free);
    const std::string document =
        "<svg xmlns='http://www.w3.org/2000/svg'><defs><image id='g' "
        "href=\"data:image/svg+xml;base64," +
        std::string(encoded.get()) + "\"/></defs></svg>";
    try {
        Gel::loadEmbedded({reinterpret_cast<const uint8_t *>(document.data()), document.size()},
                          "g", 8);
        ADD_FAILURE() << "a gel drawing a 16000 x 16000 SVG image was accepted";
    } catch (const Error &e) {
        EXPECT_EQ(e.code(), ErrorCode::Limit);
        EXPECT_NE(std::string(e.what()).find("more than 64 Mpx"), std::string::npos) << e.what();
    }
}

TEST(Gel, OversizedHeadersAreRefusedBeforeDecoding) {
    auto attribute = [](const std::string &name, const std::string &type,
                        const std::string &value) {
        std::string a = name + '\0' + type + '\0';
        const uint32_t n = uint32_t(value.size());
        a += std::string(reinterpret_cast<const char *>(&n), 4) + value;
        return a;
    };
    auto box = [](int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
        const int32_t v[4] = {x0, y0, x1, y1};
        return std::string(reinterpret_cast<const char *>(v), 16);
    };
    std::string exr("v/1\x01\x02\0\0\0", 8);
    exr += attribute("channels", "chlist",
                     std::string("R\0\x02\0\0\0\0\0\0\0\x01\0\0\0\x01\0\0\0\0", 19));
    exr += attribute("compression", "compression", std::string(1, '\0'));
    exr += attribute("dataWindow", "box2i", box(0, 0, 0, (1 << 30) - 1));
    exr += attribute("displayWindow", "box2i", box(0, 0, 0, (1 << 30) - 1));
    exr += std::string(1, '\0') + std::string(800, '\0');
    expectGelRefused("huge.exr", exr, "1 x 1073741824 pixels; the limit is 16 Mpx");
    std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
    png += std::string("\0\0\x9c\x40\0\0\x9c\x40\x08\x06\0\0\0", 13) + std::string(4 + 229, '\0');
    expectGelRefused("huge.png", png, "40000 x 40000 pixels");
    // Truncated and lying headers are malformed, not read.
    expectGelRefused("short.png", png.substr(0, 20), "malformed PNG header");
    expectGelRefused("short.exr", exr.substr(0, 40), "malformed EXR header");
    // An SVG gel passes the scene's safety pass.
    expectGelRefused("turbulent.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='9' height='9'><filter id='f'>"
                     "<feTurbulence numOctaves='99'/></filter><rect width='9' height='9' "
                     "filter='url(#f)'/></svg>",
                     "numOctaves");
    expectGelRefused("outside.svg",
                     "<svg xmlns='http://www.w3.org/2000/svg' width='9' height='9'><image "
                     "href='/etc/passwd' width='9' height='9'/></svg>",
                     "outside the document's folder");
    expectGelRefused(
        "big.svg",
        "<svg xmlns='http://www.w3.org/2000/svg'>" + std::string(65u << 20, ' ') + "</svg>",
        "larger than 64 MiB");
}

// A stored light names its gel: only files inside the document's folder (after symlinks) load.
TEST(Gel, StoredGelsLoadOnlyInsideTheDocumentsFolder) {
    namespace fs = std::filesystem;
    const fs::path root = tempPath("-stored");
    fs::create_directories(root / "doc" / "gels");
    fs::create_directories(root / "outside");
    writeImage<uint8_t>((root / "doc" / "gels" / "g.png").string(), 1, 1, 3, OIIO::TypeDesc::UINT8,
                        {255, 0, 0});
    writeImage<uint8_t>((root / "outside" / "s.png").string(), 1, 1, 3, OIIO::TypeDesc::UINT8,
                        {0, 0, 255});
    fs::create_symlink(root / "outside" / "s.png", root / "doc" / "link.png");
    const Confinement doc{(root / "doc").string(), {}};
    EXPECT_NEAR(Gel::loadStored("gels/g.png", doc)->texels()[0], 1.0f, 1e-6);
    EXPECT_NEAR(Gel::loadStored((root / "doc" / "gels" / "g.png").string(), doc)->texels()[0], 1.0f,
                1e-6);
    for (const std::string &ref : std::vector<std::string>{
             "../outside/s.png", "link.png", "/etc/passwd", "gels/../../outside/s.png",
             (root / "outside" / "s.png").string()}) {
        try {
            Gel::loadStored(ref, doc);
            ADD_FAILURE() << ref << " was read";
        } catch (const Error &e) {
            EXPECT_NE(std::string(e.what()).find("outside the document's folder"),
                      std::string::npos)
                << e.what();
        }
    }
    // A folder the host allows is a root too.
    EXPECT_NEAR(Gel::loadStored((root / "outside" / "s.png").string(),
                                Confinement{doc.baseDir, {(root / "outside").string()}})
                    ->texels()[2],
                1.0f, 1e-6);
    fs::remove_all(root);
}

}  // namespace
}  // namespace dlls
