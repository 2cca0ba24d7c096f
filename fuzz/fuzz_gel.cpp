// fuzz_gel: a gel file's bytes (any format: the plugin sniffs PNG, JPEG, EXR, SVG and refuses
// the rest), loaded through dlls.gel/1 and rendered on a small scene.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &gels = m.plugin.require<dlls_gel_v1>(DLLS_GEL_ID);
    const auto &light = m.plugin.require<dlls_light_v1>(DLLS_LIGHT_ID);
    const auto &scenes = m.plugin.require<dlls_scene_v1>(DLLS_SCENE_ID);
    const auto &render = m.plugin.require<dlls_render_v1>(DLLS_RENDER_ID);
    // One file per process, rewritten per input, in a folder of its own (SVG gels resolve
    // their images there: nothing else to find).
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("dlls-fuzz-gel-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    const std::string path = (dir / "gel").string();
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(data), std::streamsize(size));
    dlls_gel gel = nullptr;
    const dlls_result loaded = gels.load_file(m.instance.get(), path.c_str(), &gel);
    dlls::fuzz::expectDocumented(loaded);
    if (loaded != DLLS_OK) return 0;
    static const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 32 24'>"
        "<rect x='10' y='8' width='6' height='6' data-height='4'/></svg>";
    static dlls_scene scene = [&] {
        dlls_scene_desc desc{};
        desc.struct_size = sizeof desc;
        desc.svg_data = reinterpret_cast<const uint8_t *>(svg.data());
        desc.svg_size = svg.size();
        dlls_scene s = nullptr;
        if (scenes.create(m.instance.get(), &desc, &s) != DLLS_OK) dlls::fuzz::finding("scene");
        return s;
    }();
    dlls_light_params params{};
    params.struct_size = sizeof params;
    light.params_default(m.instance.get(), &params);
    params.texture_rect = {0, 0, 32, 24};
    params.blur_a = 2;
    params.blur_b = 1;
    std::vector<float> e(32 * 24 * 3);
    dlls_image_view view{e.data(), 32 * 12, 32, 24, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = DLLS_QUALITY_PREVIEW;
    r.scale = 1;
    r.window = {0, 0, 32, 24};
    r.threads = 1;
    r.irradiance = &view;
    const dlls_result rendered = render.render(m.instance.get(), scene, &params, gel, &r, nullptr);
    dlls::fuzz::expectDocumented(rendered);
    for (float v : e)
        if (rendered == DLLS_OK && !std::isfinite(v))
            dlls::fuzz::finding("a non-finite irradiance");
    gels.destroy(gel);
    return 0;
}
