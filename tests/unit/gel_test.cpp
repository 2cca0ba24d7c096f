// Gels: OpenImageIO files (sRGB 8-bit decoded, EXR linear, alpha multiplies), SVG gels, and the
// lookup convention.
#include "image/gel.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "image/color.h"

namespace dlls {
namespace {

std::string tempPath(const std::string &name) {
    return (std::filesystem::temp_directory_path() / ("dlls-gel-" + std::to_string(::getpid()) + name)).string();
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

TEST(Gel, PngIsSrgbDecodedAndAlphaMultipliesTransmission) {
    const std::string path = tempPath("a.png");
    // 2 x 1: opaque sRGB 128 grey; half-transparent white.
    writeImage<uint8_t>(path, 2, 1, 4, OIIO::TypeDesc::UINT8, {128, 128, 128, 255, 255, 255, 255, 128});
    const auto gel = Gel::load(path);
    std::filesystem::remove(path);
    ASSERT_EQ(gel->width(), 2);
    EXPECT_NEAR(gel->texels()[0], srgbToLinear(128 / 255.0f), 1e-4);  // 0.2158
    EXPECT_NEAR(gel->texels()[3], 128 / 255.0f, 2e-3);                // white x alpha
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
    EXPECT_FLOAT_EQ(gel->sample({0.5, 0.5})[0], 0.25f);   // bilinear between centres
    EXPECT_FLOAT_EQ(gel->sample({0.0, 0.0})[0], 0.1f);    // clamped to the edge texels inside
    EXPECT_FLOAT_EQ(gel->sample({1.0, 1.0})[0], 0.4f);
    EXPECT_EQ(gel->sample({-1e-9, 0.5})[0], 0.0f);        // exactly 0 beside the gel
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

// A DDS volume texture (16 x 16 x 8, uncompressed RGBA): refused from its header, never read
// into a buffer sized for one slice (OpenImageIO writes every slice).
TEST(Gel, VolumesAreRefusedBeforeAnyPixelIsRead) {
    std::vector<uint32_t> header(32, 0);  // "DDS " + the 124-byte header
    header[0] = 0x20534444;               // "DDS "
    header[1] = 124;
    header[2] = 0x1 | 0x2 | 0x4 | 0x1000 | 0x800000;  // caps, height, width, pixel format, depth
    header[3] = 16;                                    // height
    header[4] = 16;                                    // width
    header[5] = 64;                                    // pitch
    header[6] = 8;                                     // depth
    header[19] = 32;                                   // pixel format size
    header[20] = 0x40 | 0x1;                           // RGB with alpha
    header[22] = 32;                                   // bits per pixel
    header[23] = 0x00ff0000;
    header[24] = 0x0000ff00;
    header[25] = 0x000000ff;
    header[26] = 0xff000000;
    header[27] = 0x1000 | 0x8;  // texture, complex
    header[28] = 0x200000;      // volume
    const std::string path = tempPath("volume.dds");
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char *>(header.data()), 128);
        const std::vector<char> texels(16 * 16 * 8 * 4, char(0x7f));
        out.write(texels.data(), std::streamsize(texels.size()));
    }
    try {
        Gel::load(path);
        ADD_FAILURE() << "a volume was accepted as a gel";
    } catch (const Error &e) {
        EXPECT_NE(std::string(e.what()).find("volume"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace dlls
