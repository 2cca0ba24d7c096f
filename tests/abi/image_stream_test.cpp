// "dlls.image-stream/1": tiles in any order, an atomic commit, nothing at the path otherwise.
#include <gtest/gtest.h>
#include <unistd.h>
#include <dlls/cpp/dlls.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

class ImageStream : public ::testing::Test {
  protected:
    ImageStream()
        : plugin_(DLLS_PLUGIN_PATH),
          instance_(plugin_),
          table_(plugin_.require<dlls_image_stream_v1>(DLLS_IMAGE_STREAM_ID)) {
        std::filesystem::create_directories(dir_);
    }
    ~ImageStream() override { std::filesystem::remove_all(dir_); }

    dlls_image_stream open(const std::string &name, int w, int h, int tile, uint32_t format) {
        dlls_image_stream s = nullptr;
        EXPECT_EQ(table_.open(instance_.get(), (dir_ / name).c_str(), w, h, tile, format, &s),
                  DLLS_OK)
            << instance_.lastError();
        return s;
    }
    dlls_result write(dlls_image_stream s, int x, int y, int w, int h) {
        pixels_.assign(size_t(w) * h * 3, 0.5f);
        const dlls_image_view v{pixels_.data(), int64_t(w) * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
        return table_.write_tile(instance_.get(), s, x, y, &v);
    }
    size_t files() const {
        size_t n = 0;
        for (const auto &e : std::filesystem::directory_iterator(dir_)) n += e.is_regular_file();
        return n;
    }

    std::filesystem::path dir_ =
        std::filesystem::temp_directory_path() / ("dlls-stream-" + std::to_string(::getpid()));
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    const dlls_image_stream_v1 &table_;
    std::vector<float> pixels_;
};

TEST_F(ImageStream, TilesInAnyOrderThenCommit) {
    dlls_image_stream s = open("a.exr", 40, 20, 16, DLLS_PIXEL_RGB_F32);
    // 3 x 2 tiles, edge tiles clipped, written backwards.
    for (int t = 5; t >= 0; --t) {
        const int x = (t % 3) * 16, y = (t / 3) * 16;
        ASSERT_EQ(write(s, x, y, std::min(16, 40 - x), std::min(16, 20 - y)), DLLS_OK)
            << instance_.lastError();
    }
    EXPECT_FALSE(std::filesystem::exists(dir_ / "a.exr"));  // not before the commit
    ASSERT_EQ(table_.close(instance_.get(), s, DLLS_TRUE), DLLS_OK) << instance_.lastError();
    EXPECT_TRUE(std::filesystem::exists(dir_ / "a.exr"));
    EXPECT_EQ(files(), 1u);  // no temporary left
}

TEST_F(ImageStream, MissingRepeatedOrMisplacedTilesSaveNothing) {
    dlls_image_stream s = open("b.tif", 32, 32, 16, DLLS_PIXEL_RGB_F32);
    ASSERT_EQ(write(s, 0, 0, 16, 16), DLLS_OK);
    EXPECT_EQ(write(s, 0, 0, 16, 16), DLLS_ERR_INVALID_ARGUMENT);   // twice
    EXPECT_EQ(write(s, 8, 0, 16, 16), DLLS_ERR_INVALID_ARGUMENT);   // not on the tile grid
    EXPECT_EQ(write(s, 16, 0, 10, 16), DLLS_ERR_INVALID_ARGUMENT);  // wrong size
    EXPECT_EQ(table_.close(instance_.get(), s, DLLS_TRUE), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("never written"), std::string::npos);
    EXPECT_EQ(files(), 0u);
    // The stream is gone after close, whatever its result.
    EXPECT_EQ(write(s, 16, 0, 16, 16), DLLS_ERR_INVALID_HANDLE);

    dlls_image_stream d = open("c.exr", 16, 16, 16, DLLS_PIXEL_RGB_F32);
    ASSERT_EQ(write(d, 0, 0, 16, 16), DLLS_OK);
    EXPECT_EQ(table_.close(instance_.get(), d, DLLS_FALSE), DLLS_OK);  // discard
    EXPECT_EQ(files(), 0u);
}

TEST_F(ImageStream, BadParametersAreRefused) {
    dlls_image_stream s = nullptr;
    const std::string path = (dir_ / "x.exr").string();
    EXPECT_EQ(table_.open(instance_.get(), path.c_str(), 0, 10, 16, DLLS_PIXEL_RGB_F32, &s),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(table_.open(instance_.get(), path.c_str(), 10, 10, 24, DLLS_PIXEL_RGB_F32, &s),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(table_.open(instance_.get(), path.c_str(), 10, 10, 16, DLLS_PIXEL_RGBA8_SRGB, &s),
              DLLS_ERR_UNSUPPORTED);
    EXPECT_EQ(
        table_.open(instance_.get(), (dir_ / "x.png").c_str(), 10, 10, 16, DLLS_PIXEL_RGB_F32, &s),
        DLLS_ERR_UNSUPPORTED);
    EXPECT_EQ(
        table_.open(instance_.get(), "/nonexistent-dir/x.exr", 10, 10, 16, DLLS_PIXEL_RGB_F32, &s),
        DLLS_ERR_IO);
    EXPECT_EQ(table_.open(instance_.get(), nullptr, 10, 10, 16, DLLS_PIXEL_RGB_F32, &s),
              DLLS_ERR_NULL_POINTER);
    EXPECT_EQ(s, nullptr);
    EXPECT_EQ(table_.close(instance_.get(), nullptr, DLLS_TRUE), DLLS_ERR_INVALID_HANDLE);
    EXPECT_EQ(files(), 0u);
}

}  // namespace
