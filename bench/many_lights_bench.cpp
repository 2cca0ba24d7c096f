#include "many_lights_bench.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "bench_scene.h"
#include "format.h"
#include "timing.h"

namespace bench {
namespace {

constexpr int kWidth = 256, kHeight = 192, kLights = 16;

// Tinted glass, glass of one grey (#808080), opaque squares; regions receiving one lamp each,
// the same squares flat.
enum class Kind { Tinted, GreyGlass, Grey, Regions, Flat };

std::string document(Kind kind, int count) {
    std::mt19937 random(3);
    std::uniform_real_distribution<double> x(0, kWidth - 4), y(0, kHeight - 4), h(1, 6);
    std::uniform_int_distribution<int> byte(0, 255);
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " +
                      std::to_string(kWidth) + " " + std::to_string(kHeight) +
                      "'><rect width='100%' height='100%' fill='#eee'/>";
    char element[256];
    for (int k = 0; k < count; ++k) {
        const double px = x(random), py = y(random), height = h(random);
        const int r = byte(random), g = byte(random), b = byte(random);
        char extra[64] = "";
        if (kind == Kind::Tinted)
            std::snprintf(extra, sizeof extra, " data-transmittance='#%02x%02x%02x'", r, g, b);
        if (kind == Kind::GreyGlass) std::snprintf(extra, sizeof extra, " data-transmittance='#808080'");
        if (kind == Kind::Regions)
            std::snprintf(extra, sizeof extra, " data-receives='l%d'", k % kLights);
        if (kind == Kind::Tinted || kind == Kind::GreyGlass || kind == Kind::Grey)
            std::snprintf(element, sizeof element,
                          "<rect x='%.2f' y='%.2f' width='3' height='3' data-height='%.2f'%s/>", px,
                          py, height, extra);
        else
            std::snprintf(element, sizeof element,
                          "<rect x='%.2f' y='%.2f' width='3' height='3' fill='#8a8'%s/>", px, py,
                          extra);
        svg += element;
    }
    return svg + "</svg>";
}

dlls::LightSet lights(const dlls::Instance &instance) {
    dlls::LightSet set;
    const dlls_light_params defaults = dlls::LightApi(instance).defaults();
    for (int k = 0; k < kLights; ++k) {
        dlls_light_params p = defaults;
        p.texture_rect = {0, 0, double(kWidth), double(kHeight)};
        p.shadow_dir[0] = 1 + 0.1 * k;
        p.shadow_dir[1] = 0.5;
        p.alpha_s = 0.7;
        p.blur_a = 2;
        p.blur_b = 1;
        p.alpha_e = 0.2;
        std::string name(1, 'l');  // (GCC 12 warns, wrongly, on "l" + std::to_string(k))
        name += std::to_string(k);
        set.add(p, nullptr, {1, 0.9, 0.8}, name);
    }
    return set;
}

}  // namespace

void runManyLights(const dlls::Instance &instance, bool quick, int runs, uint32_t threads,
                   std::ostream &csv) {
    const dlls::RenderApi api(instance);
    const int count = quick ? 256 : 4096;
    const dlls::LightSet set = lights(instance);
    View view;
    view.width = kWidth;
    view.height = kHeight;
    std::vector<float> out(size_t(kWidth) * kHeight * 3);
    dlls_image_view v{out.data(), int64_t(kWidth) * 12, kWidth, kHeight, DLLS_PIXEL_RGB_F32, 0};
    for (const auto &[name, with, without] :
         {std::tuple{"tinted", Kind::Tinted, Kind::Grey},
          std::tuple{"grey-glass", Kind::GreyGlass, Kind::Grey},
          std::tuple{"tinted-vs-grey-glass", Kind::Tinted, Kind::GreyGlass},
          std::tuple{"regions", Kind::Regions, Kind::Flat}}) {
        const std::string a = document(with, count), b = document(without, count);
        const dlls::Scene withScene = api.loadScene(a.data(), a.size());
        const dlls::Scene withoutScene = api.loadScene(b.data(), b.size());
        for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
            dlls_render_request r = viewRequest(view, q, {0, 0, kWidth, kHeight}, threads);
            r.irradiance = &v;
            std::vector<double> withMs, withoutMs;
            for (int run = 0; run < runs; ++run) {
                withMs.push_back(medianMilliseconds(1, [&] { api.render(withScene, set, r); }));
                withoutMs.push_back(
                    medianMilliseconds(1, [&] { api.render(withoutScene, set, r); }));
            }
            const double ms = median(withMs), base = median(withoutMs);
            const char *quality = q == DLLS_QUALITY_PREVIEW ? "preview" : "final";
            std::fprintf(stderr, "many lights, %d %s objects, %s: %.1f ms against %.1f ms (x%.2f)\n",
                         count, name, quality, ms, base, ms / base);
            csv << "many-lights-" << name << '-' << count << ',' << quality << ',' << kWidth << ','
                << kHeight << ',' << number(ms) << ',' << number(base) << ',' << number(ms / base)
                << '\n';
        }
    }
}

}  // namespace bench
