#include "relief_bench.h"

#include <cstdio>
#include <string>
#include <vector>

#include "bench_scene.h"
#include "format.h"
#include "timing.h"

namespace bench {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

// count blocks of 28 x 20 on a grid over the canvas, each `profile` (empty: flat).
std::string blocks(int count, const std::string &profile) {
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " +
                      std::to_string(kWidth) + " " + std::to_string(kHeight) +
                      "'><rect width='100%' height='100%' fill='#eee'/>";
    int columns = 1;
    while (columns * columns * 9 < count * 16) ++columns;  // cells about 16:9
    const int rows = (count + columns - 1) / columns;
    const double cw = double(kWidth) / columns, ch = double(kHeight) / rows;
    char element[256];
    for (int k = 0; k < count; ++k) {
        const double x = (k % columns + 0.5) * cw - 0.35 * cw,
                     y = (k / columns + 0.5) * ch - 0.3 * ch;
        std::snprintf(element, sizeof element,
                      "<rect x='%.2f' y='%.2f' width='%.2f' height='%.2f' rx='%.2f' fill='#a86'"
                      " data-height='%.2f'%s%s%s/>",
                      x, y, 0.7 * cw, 0.6 * ch, 0.1 * ch, 0.25 * ch,
                      profile.empty() ? "" : " data-profile='", profile.c_str(),
                      profile.empty() ? "" : "'");
        svg += element;
    }
    return svg + "</svg>";
}

}  // namespace

void runRelief(const dlls::Instance &instance, bool quick, int runs, uint32_t threads,
               std::ostream &csv) {
    csv << "scene,quality,composite,width,height,ms_profiled,ms_flat,ratio\n";
    const dlls::RenderApi api(instance);
    const int count = quick ? 256 : 1024;
    const std::string flatSvg = blocks(count, "");
    const dlls::Scene flat = api.loadScene(flatSvg.data(), flatSvg.size());
    dlls_light_params p = dlls::LightApi(instance).defaults();
    p.texture_rect = {0, 0, double(kWidth), double(kHeight)};
    p.shadow_dir[0] = 1;
    p.shadow_dir[1] = 0.6;
    p.alpha_s = 0.6;
    p.blur_a = 2;
    p.blur_b = 1.2;
    dlls::LightSet set;
    set.add(p);
    View view;
    view.width = kWidth;
    view.height = kHeight;
    std::vector<float> e(size_t(kWidth) * kHeight * 3), lit(size_t(kWidth) * kHeight * 4);
    dlls_image_view ev{e.data(), int64_t(kWidth) * 12, kWidth, kHeight, DLLS_PIXEL_RGB_F32, 0};
    dlls_image_view lv{lit.data(), int64_t(kWidth) * 16, kWidth, kHeight, DLLS_PIXEL_RGBA_F32, 0};
    for (const char *profile : {"round 4", "dome", "plane 0.2 30"}) {
        const std::string svg = blocks(count, profile);
        const dlls::Scene shaped = api.loadScene(svg.data(), svg.size());
        struct Case {
            uint32_t quality;
            bool lightArt;
            const char *name, *composite;
        };
        for (const Case c : {Case{DLLS_QUALITY_PREVIEW, false, "preview", "canvas"},
                             Case{DLLS_QUALITY_FINAL, false, "final", "canvas"},
                             Case{DLLS_QUALITY_FINAL, true, "final", "light-art"}}) {
            dlls_render_request r = viewRequest(view, c.quality, {0, 0, kWidth, kHeight}, threads);
            r.irradiance = &ev;
            if (c.lightArt) {
                r.composite = &lv;
                r.composite_mode = DLLS_COMPOSITE_LIGHT_ART;
            }
            std::vector<double> shapedMs, flatMs;
            for (int run = 0; run < runs; ++run) {
                shapedMs.push_back(medianMilliseconds(1, [&] { api.render(shaped, set, r); }));
                flatMs.push_back(medianMilliseconds(1, [&] { api.render(flat, set, r); }));
            }
            const double a = median(shapedMs), b = median(flatMs);
            std::fprintf(stderr, "relief %d blocks %s, %s %s: %.1f ms, flat %.1f ms (x%.2f)\n",
                         count, profile, c.name, c.composite, a, b, a / b);
            csv << "blocks-" << count << "-"
                << std::string(profile).substr(0, std::string(profile).find(' ')) << ',' << c.name
                << ',' << c.composite << ',' << kWidth << ',' << kHeight << ',' << number(a) << ','
                << number(b) << ',' << number(a / b) << '\n';
        }
    }
}

}  // namespace bench
