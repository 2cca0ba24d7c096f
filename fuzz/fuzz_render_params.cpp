// fuzz_render_params: light parameters and a render request from raw bytes (NaN, infinities,
// subnormals, huge and tiny values as they come): validate and derive must agree, and every
// accepted light renders finite at every level.
#include <cmath>
#include <cstring>
#include <vector>

#include "harness.h"

using dlls::fuzz::Reader;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    auto &m = dlls::fuzz::module();
    const auto &light = m.plugin.require<dlls_light_v1>(DLLS_LIGHT_ID);
    const auto &render = m.plugin.require<dlls_render_v1>(DLLS_RENDER_ID);
    static const char svg[] =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
        "<rect x='12' y='9' width='8' height='8' data-height='5'/>"
        "<circle cx='28' cy='18' r='4' data-height='2' data-elevation='3' "
        "opacity='0.5'/></svg>";
    static const dlls_scene scene = dlls::fuzz::ownScene(svg);
    Reader in{data, size};
    dlls_light_params p{};
    p.struct_size = sizeof p;
    light.params_default(m.instance.get(), &p);
    p.texture_rect = {in.next<double>(), in.next<double>(), in.next<double>(), in.next<double>()};
    p.shadow_dir[0] = in.next<double>();
    p.shadow_dir[1] = in.next<double>();
    p.alpha_s = in.next<double>();
    p.blur_a = in.next<double>();
    p.blur_b = in.next<double>();
    p.blur_angle_deg = in.next<double>();
    p.alpha_e = in.next<double>();
    p.gel_height = in.next<double>();
    p.intensity = in.next<double>();
    p.ambient = in.next<double>();
    const double scale = in.next<double>(), ox = in.next<double>(), oy = in.next<double>();
    const uint32_t quality = in.next<uint32_t>() % 4;
    const dlls_result valid = light.validate(m.instance.get(), &p);
    dlls::fuzz::expectDocumented(valid);
    dlls_light_derived d{};
    d.struct_size = sizeof d;
    const dlls_result derived = light.derive(m.instance.get(), &p, &d);
    dlls::fuzz::expectDocumented(derived);
    // One domain: what validate accepts derives, and the other way round.
    if ((valid == DLLS_OK) != (derived == DLLS_OK))
        dlls::fuzz::finding("validate and derive disagree");
    if (valid != DLLS_OK) return 0;
    std::vector<float> e(16 * 12 * 3);
    dlls_image_view view{e.data(), 16 * 12, 16, 12, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = quality;
    r.origin[0] = ox;
    r.origin[1] = oy;
    r.scale = scale;
    r.window = {0, 0, 16, 12};
    r.samples = 2;
    r.threads = 1;
    r.irradiance = &view;
    const dlls_result rendered = render.render(m.instance.get(), scene, &p, nullptr, &r, nullptr);
    dlls::fuzz::expectDocumented(rendered);
    if (rendered == DLLS_OK)
        for (float v : e)
            if (!std::isfinite(v) || v < 0)
                dlls::fuzz::finding("a non-finite or negative irradiance");
    return 0;
}
