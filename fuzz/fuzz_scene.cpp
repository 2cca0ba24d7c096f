// fuzz_scene: an SVG document as a scene (the safety pass, librsvg, object bounds, masks),
// then a small draft and final render with its composite, through the public C ABI.
#include <cmath>
#include <vector>

#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &scenes = m.plugin.require<dlls_scene_v1>(DLLS_SCENE_ID);
    const auto &light = m.plugin.require<dlls_light_v1>(DLLS_LIGHT_ID);
    const auto &render = m.plugin.require<dlls_render_v1>(DLLS_RENDER_ID);
    dlls_scene_desc desc{};
    desc.struct_size = sizeof desc;
    desc.svg_data = data;
    desc.svg_size = size;
    dlls_scene scene = nullptr;
    const dlls_result created = scenes.create(m.instance.get(), &desc, &scene);
    dlls::fuzz::expectDocumented(created);
    if (created != DLLS_OK) return 0;
    dlls_scene_info info{};
    info.struct_size = sizeof info;
    dlls::fuzz::expectDocumented(scenes.get_info(m.instance.get(), scene, &info));
    dlls_light_params params{};
    params.struct_size = sizeof params;
    light.params_default(m.instance.get(), &params);
    params.texture_rect = info.canvas;
    params.blur_a = info.canvas.width / 40;
    params.blur_b = info.canvas.height / 60;
    params.alpha_e = 0.2;
    const int w = 32, h = 24;
    std::vector<float> e(size_t(w) * h * 3), rgba(size_t(w) * h * 4);
    dlls_image_view irradiance{e.data(), w * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
    dlls_image_view composite{rgba.data(), w * 16, w, h, DLLS_PIXEL_RGBA_F32, 0};
    for (uint32_t quality : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_FINAL}) {
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = quality;
        r.origin[0] = info.canvas.x;
        r.origin[1] = info.canvas.y;
        r.scale = std::min(w / info.canvas.width, h / info.canvas.height);
        r.window = {0, 0, w, h};
        r.samples = 4;
        r.threads = 1;
        r.irradiance = &irradiance;
        r.composite = &composite;
        const dlls_result rendered =
            render.render(m.instance.get(), scene, &params, nullptr, &r, nullptr);
        dlls::fuzz::expectDocumented(rendered);
        if (rendered == DLLS_OK)
            for (float v : e)
                if (!std::isfinite(v)) dlls::fuzz::finding("a non-finite irradiance");
    }
    scenes.destroy(scene);
    return 0;
}
