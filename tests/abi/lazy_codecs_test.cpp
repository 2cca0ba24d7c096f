// What a buffer render loads: the plugin, Cairo and librsvg; never OpenImageIO, which the image
// codecs module brings in only for a JPEG/EXR gel or an EXR/TIFF file. Its own executable (one
// process per test through ctest, and nothing else in it that could load the codecs first).
#include <gtest/gtest.h>
#include <link.h>
#include <unistd.h>
#include <dlls/cpp/dlls.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

// Whether a shared object whose path contains `name` is mapped into this process.
bool loaded(const std::string &name) {
    struct Search {
        const std::string &name;
        bool found = false;
    } search{name};
    dl_iterate_phdr(
        [](dl_phdr_info *info, size_t, void *data) {
            auto &s = *static_cast<Search *>(data);
            if (info->dlpi_name && std::string(info->dlpi_name).find(s.name) != std::string::npos)
                s.found = true;
            return 0;
        },
        &search);
    return search.found;
}

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 64 48'>"
    "<rect width='64' height='48' fill='#d0c8b0'/>"
    "<rect id='card' x='20' y='12' width='16' height='20' fill='#405070' data-height='8'/>"
    "</svg>";

std::filesystem::path scratch(const std::string &name) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("dlls_lazy_codecs_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir / name;
}

TEST(LazyCodecs, ABufferRenderDoesNotLoadOpenImageIo) {
    ASSERT_FALSE(loaded("OpenImageIO")) << "the test executable itself links OpenImageIO";
    dlls::Plugin plugin(DLLS_PLUGIN_PATH);
    dlls::Instance instance(plugin);
    dlls::LightApi light(instance);
    dlls::RenderApi api(instance);
    const dlls::Scene scene = api.loadScene(kScene.data(), kScene.size());
    dlls_light_params params = light.defaults();
    params.blur_a = 3;
    params.blur_b = 2;
    std::vector<float> irradiance(64 * 48 * 3);
    std::vector<uint8_t> composite(64 * 48 * 4);
    dlls_image_view e{irradiance.data(), 64 * 12, 64, 48, DLLS_PIXEL_RGB_F32, 0};
    dlls_image_view c{composite.data(), 64 * 4, 64, 48, DLLS_PIXEL_RGBA8_SRGB, 0};
    for (uint32_t quality = DLLS_QUALITY_DRAFT; quality <= DLLS_QUALITY_REFERENCE; ++quality) {
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.scale = 1;
        r.window = {0, 0, 64, 48};
        r.quality = quality;
        r.samples = 4;
        r.irradiance = &e;
        r.composite = &c;
        api.render(scene, params, nullptr, r);
    }
    EXPECT_GT(irradiance[(24 * 64 + 8) * 3], 0.5f);  // it rendered light
    // PNG in and out go through libpng, which Cairo has already loaded.
    for (uint32_t bits : {8u, 16u}) {
        const auto png = scratch("lit" + std::to_string(bits) + ".png");
        api.writeImage(png.string(), c, bits, 96);
        const dlls::Gel pngGel = api.loadGel(png.string());
        EXPECT_TRUE(pngGel.get());
    }
    EXPECT_FALSE(loaded("OpenImageIO"));
    EXPECT_FALSE(loaded("libdlls-codecs"));

    // The first EXR loads the codecs (so the check above can see them).
    const std::vector<float> pixels = {1, 0.5f, 0.25f, 0.2f, 0.4f, 0.6f, 0, 0, 0, 1, 1, 1};
    dlls_image_view small{const_cast<float *>(pixels.data()), 2 * 12, 2, 2, DLLS_PIXEL_RGB_F32, 0};
    const auto exr = scratch("gel.exr");
    api.writeImage(exr.string(), small);
    EXPECT_TRUE(loaded("libdlls-codecs"));
    EXPECT_TRUE(loaded("OpenImageIO"));
    const dlls::Gel exrGel = api.loadGel(exr.string());
    std::filesystem::remove_all(scratch("").parent_path());
}

// A plugin installed without its codecs module still renders and writes PNG; an EXR is then a
// clear error naming the module it looked for, not a crash, and nothing is written.
TEST(LazyCodecs, AMissingCodecsModuleIsAClearError) {
    const auto dir = scratch("alone");
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(DLLS_PLUGIN_PATH, dir / "libdlls.so");
    {
        dlls::Plugin plugin((dir / "libdlls.so").string());
        dlls::Instance instance(plugin);
        dlls::RenderApi api(instance);
        const dlls::Scene scene = api.loadScene(kScene.data(), kScene.size());
        std::vector<uint8_t> composite(64 * 48 * 4);
        dlls_image_view c{composite.data(), 64 * 4, 64, 48, DLLS_PIXEL_RGBA8_SRGB, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.scale = 1;
        r.window = {0, 0, 64, 48};
        r.quality = DLLS_QUALITY_PREVIEW;
        r.composite = &c;
        dlls::LightApi light(instance);
        api.render(scene, light.defaults(), nullptr, r);
        api.writeImage((dir / "lit.png").string(), c);
        EXPECT_TRUE(std::filesystem::exists(dir / "lit.png"));
        std::vector<float> rgb(64 * 48 * 3, 0.5f);
        dlls_image_view e{rgb.data(), 64 * 12, 64, 48, DLLS_PIXEL_RGB_F32, 0};
        try {
            api.writeImage((dir / "e.exr").string(), e);
            ADD_FAILURE() << "an EXR was written without the codecs module";
        } catch (const dlls::Failure &f) {
            EXPECT_EQ(f.code(), DLLS_ERR_UNSUPPORTED);
            const std::string what = f.what();
            EXPECT_NE(
                what.find("cannot load the image codecs " + (dir / "libdlls-codecs.so").string()),
                std::string::npos)
                << what;
        }
        EXPECT_FALSE(std::filesystem::exists(dir / "e.exr"));
        EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                                std::filesystem::directory_iterator()),
                  2);  // the plugin and the PNG: no temporary left behind
    }
    std::filesystem::remove_all(dir.parent_path());
}

// The codecs module comes only from the plugin's own folder, resolved when the plugin was
// loaded: a host that loads "./libdlls.so" and then changes into a document's folder, which
// holds a libdlls-codecs.so of its own, still gets the plugin's (it had looked in the current
// folder, running the document's module).
TEST(LazyCodecs, TheCodecsComeFromThePluginsFolderWhateverTheCurrentOne) {
    const auto home = scratch("installed"), document = scratch("document");
    std::filesystem::create_directories(home);
    std::filesystem::create_directories(document);
    std::filesystem::copy_file(DLLS_PLUGIN_PATH, home / "libdlls.so");
    std::filesystem::copy_file(DLLS_CODECS_PATH, home / "libdlls-codecs.so");
    std::filesystem::copy_file(DLLS_CODECS_PATH, document / "libdlls-codecs.so");
    const auto before = std::filesystem::current_path();
    std::filesystem::current_path(home);
    {
        dlls::Plugin plugin("./libdlls.so");
        dlls::Instance instance(plugin);
        dlls::RenderApi api(instance);
        std::filesystem::current_path(document);
        std::vector<float> rgb(8 * 4 * 3, 0.5f);
        dlls_image_view e{rgb.data(), 8 * 12, 8, 4, DLLS_PIXEL_RGB_F32, 0};
        api.writeImage((document / "e.exr").string(), e);
        EXPECT_TRUE(loaded((home / "libdlls-codecs.so").string()));
        EXPECT_FALSE(loaded((document / "libdlls-codecs.so").string()));
    }
    std::filesystem::current_path(before);
    std::filesystem::remove_all(home.parent_path());
}

}  // namespace
