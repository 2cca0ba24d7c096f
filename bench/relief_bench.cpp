#include "relief_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_scene.h"
#include "format.h"
#include "timing.h"

namespace bench {
namespace {

// count rounded blocks on a grid over a width x height canvas, each `profile` (empty: flat).
std::string blocks(int width, int height, int count, const std::string &profile) {
    std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " +
                      std::to_string(width) + " " + std::to_string(height) +
                      "'><rect width='100%' height='100%' fill='#eee'/>";
    int columns = 1;
    while (columns * columns * 9 < count * 16) ++columns;  // cells about 16:9
    const int rows = (count + columns - 1) / columns;
    const double cw = double(width) / columns, ch = double(height) / rows;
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
    // (Quick: a smoke run's size.)
    const int count = quick ? 64 : 1024, width = quick ? 320 : 1280, height = quick ? 180 : 720;
    const std::string flatSvg = blocks(width, height, count, "");
    const dlls::Scene flat = api.loadScene(flatSvg.data(), flatSvg.size());
    dlls_light_params p = dlls::LightApi(instance).defaults();
    p.texture_rect = {0, 0, double(width), double(height)};
    p.shadow_dir[0] = 1;
    p.shadow_dir[1] = 0.6;
    p.alpha_s = 0.6;
    p.blur_a = 2;
    p.blur_b = 1.2;
    dlls::LightSet set;
    set.add(p);
    View view;
    view.width = width;
    view.height = height;
    std::vector<float> e(size_t(width) * height * 3), lit(size_t(width) * height * 4);
    dlls_image_view ev{e.data(), int64_t(width) * 12, width, height, DLLS_PIXEL_RGB_F32, 0};
    dlls_image_view lv{lit.data(), int64_t(width) * 16, width, height, DLLS_PIXEL_RGBA_F32, 0};
    for (const char *profile : {"round 4", "dome", "plane 0.2 30"}) {
        const std::string svg = blocks(width, height, count, profile);
        const dlls::Scene shaped = api.loadScene(svg.data(), svg.size());
        struct Case {
            uint32_t quality;
            bool lightArt;
            const char *name, *composite;
        };
        for (const Case c : {Case{DLLS_QUALITY_PREVIEW, false, "preview", "canvas"},
                             Case{DLLS_QUALITY_FINAL, false, "final", "canvas"},
                             Case{DLLS_QUALITY_FINAL, true, "final", "light-art"}}) {
            dlls_render_request r = viewRequest(view, c.quality, {0, 0, width, height}, threads);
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
                << ',' << c.composite << ',' << width << ',' << height << ',' << number(a) << ','
                << number(b) << ',' << number(a / b) << '\n';
        }
    }
}

}  // namespace bench

namespace bench {
namespace {

constexpr uint32_t kLevels[] = {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL,
                                DLLS_QUALITY_REFERENCE};
const char *const kLevelNames[] = {"draft", "preview", "final", "reference"};

// A sun's slope toward the light, -s tan(theta).
void sunSlope(double sx, double sy, double alphaS, double sigma[2]) {
    const double n = std::hypot(sx, sy), tau = std::sqrt((1 - alphaS) * (1 + alphaS)) / alphaS;
    sigma[0] = -sx / n * tau;
    sigma[1] = -sy / n * tau;
}

// E / I on a surface of gradient g under a sun: cos(n, omega) / cos(z, omega).
double sunOnSurface(double gx, double gy, const double s[2]) {
    const double facing = 1 - gx * s[0] - gy * s[1];
    return std::max(0.0, facing) / std::sqrt(1 + gx * gx + gy * gy);
}

struct Lit {
    std::vector<float> art;  // the art lit at its tops, RGBA (white art, no ambient: E)
    double ms = 0;
};

Lit litTops(const dlls::RenderApi &api, const std::string &svg, const dlls_light_params &p,
            uint32_t quality, int w, int h, double scale, int y0, uint32_t threads) {
    const dlls::Scene scene = api.loadScene(svg.data(), svg.size());
    dlls::LightSet set;
    set.ambient = {0, 0, 0};
    set.add(p);
    Lit out;
    out.art.resize(size_t(w) * h * 4);
    dlls_image_view view{out.art.data(), int64_t(w) * 16, w, h, DLLS_PIXEL_RGBA_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = quality;
    r.scale = scale;
    r.window = {0, y0, w, y0 + h};
    r.threads = threads;
    r.composite = &view;
    r.composite_mode = DLLS_COMPOSITE_LIGHT_ART;
    out.ms = medianMilliseconds(1, [&] { api.render(scene, set, r); });
    return out;
}

}  // namespace

void runReliefErrors(const dlls::Instance &instance, bool quick, uint32_t threads,
                     std::ostream &csv) {
    const size_t levels = quick ? 2 : 4;  // (quick: draft and preview)
    csv << "case,measure,quality,error,ms\n";
    const dlls::RenderApi api(instance);
    const dlls::LightApi lights(instance);
    dlls_light_params base = lights.defaults();
    base.ambient = 0;
    base.texture_rect = {-400, -400, 1000, 1000};
    const std::string open = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 ";
    auto row = [&](const char *name, const char *measure, size_t q, double error, double ms) {
        std::fprintf(stderr, "relief error %s, %s: %.3g (%.0f ms)\n", name, kLevelNames[q], error,
                     ms);
        csv << name << ',' << measure << ',' << kLevelNames[q] << ',' << number(error) << ','
            << number(ms) << '\n';
    };
    for (size_t q = 0; q < levels; ++q) {
        // A plane rising 0.5 per unit along +x, 30 degrees off the shadow direction.
        dlls_light_params p = base;
        p.shadow_dir[0] = std::cos(M_PI / 6);
        p.shadow_dir[1] = std::sin(M_PI / 6);
        p.alpha_s = 0.6;
        double s[2];
        sunSlope(p.shadow_dir[0], p.shadow_dir[1], p.alpha_s, s);
        const Lit plane =
            litTops(api,
                    open +
                        "80 70'><rect x='20' y='20' width='40' height='30' "
                        "fill='#fff' data-height='12' data-profile='plane 0.5 0'/></svg>",
                    p, kLevels[q], 160, 140, 2, 0, threads);
        const double expected = sunOnSurface(0.5, 0, s);
        double worst = 0;
        for (int j = 44; j < 96; ++j)
            for (int i = 44; i < 116; ++i)
                worst = std::max(worst, std::abs(plane.art[(size_t(j) * 160 + i) * 4] - expected));
        row("tilted plane under a sun", "largest relative error of E on its top", q,
            worst / expected, plane.ms);
    }
    for (const bool lamp : {false, true})
        for (size_t q = 0; q < levels; ++q) {
            // A hemisphere of radius 20 at (40, 40).
            dlls_light_params p = base;
            p.shadow_dir[0] = 1;
            p.shadow_dir[1] = lamp ? 0 : 0.25;
            p.alpha_s = lamp ? 0.8 : 0.7;
            double lampAt[3] = {0, 0, 0}, dc = 1;
            if (lamp) {
                p.alpha_e = 0.5;
                p.blur_a = p.blur_b = 0.2;
                p.gel_height = 100;
                p.texture_rect = {-20, -40, 160, 160};
                const dlls_light_derived d = lights.derive(p);
                for (int k = 0; k < 3; ++k) lampAt[k] = d.emitter_center[k];
                const double ex = lampAt[0] - 60, ey = lampAt[1] - 40;
                dc = std::sqrt(ex * ex + ey * ey + lampAt[2] * lampAt[2]);
            }
            double s[2];
            sunSlope(p.shadow_dir[0], p.shadow_dir[1], p.alpha_s, s);
            const double scale = 4;
            const Lit cap = litTops(api,
                                    open +
                                        "120 80'><circle cx='40' cy='40' r='20' fill='#fff' "
                                        "data-height='20' data-profile='dome'/></svg>",
                                    p, kLevels[q], 480, 320, scale, 0, threads);
            double worst = 0;
            for (int j = 0; j < 320; j += 2)
                for (int i = 0; i < 480; i += 2) {
                    const double x = (i + 0.5) / scale, y = (j + 0.5) / scale;
                    const double rr = std::hypot(x - 40, y - 40);
                    if (rr > 14) continue;  // 0.7 R
                    const double z = std::sqrt(400 - rr * rr);
                    double expected;
                    if (!lamp) {
                        expected = sunOnSurface(-(x - 40) / z, -(y - 40) / z, s);
                    } else {  // (n . w) cos(emitter) / d^2, relative to the texture centre's
                        const double v[3] = {lampAt[0] - x, lampAt[1] - y, lampAt[2] - z};
                        const double dist = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                        const double cosine =
                            ((x - 40) * v[0] + (y - 40) * v[1] + z * v[2]) / (20 * dist);
                        expected = std::max(0.0, cosine) * (v[2] / dist) / (dist * dist) /
                                   ((lampAt[2] / dc) * (lampAt[2] / dc) / (dc * dc));
                    }
                    const double e = cap.art[(size_t(j) * 480 + i) * 4];
                    worst = std::max(
                        worst, std::abs(e - expected) / (lamp ? std::max(expected, 0.25) : 1.0));
                }
            row(lamp ? "hemisphere under a small lamp" : "hemisphere under a sun",
                lamp ? "largest relative error of E on its cap (r < 0.7 R)"
                     : "largest error of E / I on its cap (r < 0.7 R)",
                q, worst, cap.ms);
        }
    for (size_t q = 0; q < levels; ++q) {
        // A frame bevelled 10 wide, 20 high; a sun from -x with tan(theta) = 4: the left ridge
        // shadows the right bar's inner face up to x = 590 / 9.
        dlls_light_params p = base;
        p.shadow_dir[0] = 1;
        p.shadow_dir[1] = 0;
        p.alpha_s = 1 / std::sqrt(17.0);
        double s[2];
        sunSlope(1, 0, p.alpha_s, s);
        const Lit frame = litTops(
            api,
            open +
                "100 100'><path fill='#fff' fill-rule='evenodd' data-height='20' "
                "data-profile='bevel 10' d='M20,0 H80 V100 H20 Z M40,20 V80 H60 V20 Z'/></svg>",
            p, kLevels[q], 800, 1, 8, 400, threads);
        const double lit = sunOnSurface(2, 0, s);
        double line = 60;
        for (int i = 480; i < 560; ++i)
            if (frame.art[size_t(i) * 4] > 0.5 * lit) {
                line = i / 8.0;
                break;
            }
        row("bevel's self-shadow line at a grazing sun", "distance from the exact line (units)", q,
            std::abs(line - 590.0 / 9), frame.ms);
    }
}

}  // namespace bench
