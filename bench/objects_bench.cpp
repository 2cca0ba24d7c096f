#include "objects_bench.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "bench_scene.h"
#include "format.h"
#include "process_bench.h"
#include "timing.h"

namespace bench {
namespace {

std::string fixed(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return text;
}


// A city map: blocks on a grid, each a building footprint (a rectangle, now and then an L),
// heights of 2 to 11 twentieths of a block.
void city(std::ostringstream &svg, int n, int width, int height, std::mt19937_64 &random) {
    std::uniform_real_distribution<double> unit(0, 1);
    const int cols = std::max(1, int(std::round(std::sqrt(double(n) * width / height))));
    const int rows = std::max(1, (n + cols - 1) / cols);
    const double cw = double(width) / cols, ch = double(height) / rows;
    for (int k = 0; k < n; ++k) {
        const int i = k % cols, j = k / cols;
        const double w = cw * (0.45 + 0.35 * unit(random)), h = ch * (0.45 + 0.35 * unit(random));
        const double x = i * cw + (cw - w) / 2, y = j * ch + (ch - h) / 2;
        const double z = (2 + 9 * unit(random)) * std::min(cw, ch) / 20;
        const char *roof = k % 3 == 0 ? "#a9a49a" : k % 3 == 1 ? "#b8a58c" : "#9aa3a8";
        svg << "<path id='b" << k << "' fill='" << roof << "' data-height='" << fixed(z) << "' d='M"
            << fixed(x) << ' ' << fixed(y) << "h" << fixed(w) << "v" << fixed(h);
        if (k % 4 == 0)  // an L: a notch out of one corner
            svg << "h" << fixed(-w / 2) << "v" << fixed(-h / 2) << "h" << fixed(-w / 2) << "z'/>\n";
        else
            svg << "h" << fixed(-w) << "z'/>\n";
    }
}

// Random circles and turned rectangles, sized so that their area stays about a third of the
// canvas whatever their number.
void shapes(std::ostringstream &svg, int n, int width, int height, std::mt19937_64 &random) {
    std::uniform_real_distribution<double> unit(0, 1);
    const double size = std::sqrt(0.33 * width * height / std::max(1, n) / 2.5);
    for (int k = 0; k < n; ++k) {
        const double x = unit(random) * width, y = unit(random) * height;
        const double r = size * (0.5 + unit(random)), z = 2 + 9 * unit(random);
        char colour[8];
        std::snprintf(colour, sizeof colour, "#%02x%02x%02x", int(80 + 150 * unit(random)),
                      int(80 + 150 * unit(random)), int(80 + 150 * unit(random)));
        if (k % 2)
            svg << "<circle id='o" << k << "' cx='" << fixed(x) << "' cy='" << fixed(y) << "' r='"
                << fixed(r) << "' fill='" << colour << "' data-height='" << fixed(z) << "'/>\n";
        else
            svg << "<rect id='o" << k << "' x='" << fixed(x - r) << "' y='" << fixed(y - r / 2)
                << "' width='" << fixed(2 * r) << "' height='" << fixed(r) << "' transform='rotate("
                << fixed(180 * unit(random)) << ' ' << fixed(x) << ' ' << fixed(y) << ")' fill='"
                << colour << "' data-height='" << fixed(z) << "'/>\n";
    }
}

struct Light {
    std::string name;
    double alphaE;
};

dlls_light_params lightFor(const dlls::Instance &instance, double alphaE, int width, int height) {
    dlls_light_params p = dlls::LightApi(instance).defaults();
    p.texture_rect = {0, 0, double(width), double(height)};
    p.shadow_dir[0] = 1;
    p.shadow_dir[1] = 0.7;
    p.alpha_s = 0.7;
    p.blur_a = 3;
    p.blur_b = 2;
    p.blur_angle_deg = 20;
    p.alpha_e = alphaE;
    return p;
}

// Log-log: milliseconds against objects, one line per kind, light and level.
void writePlot(const std::map<std::string, std::vector<std::pair<double, double>>> &curves,
               const std::string &path, int views) {
    const int w = 720, h = 420, left = 70, right = 200, top = 30, bottom = 50;
    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t *cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    double yMin = 1e300, yMax = 0, xMax = 1;
    for (const auto &[name, points] : curves)
        for (const auto &[x, y] : points) {
            yMin = std::min(yMin, y);
            yMax = std::max(yMax, y);
            xMax = std::max(xMax, x);
        }
    const double ly0 = std::floor(std::log10(std::max(yMin, 1e-3))),
                 ly1 = std::ceil(std::log10(std::max(yMax, 1e-2)));
    const double lx1 = std::ceil(std::log10(xMax));
    auto px = [&](double x) { return left + (w - left - right) * std::log10(x) / lx1; };
    auto py = [&](double y) {
        return h - bottom - (h - top - bottom) * (std::log10(y) - ly0) / std::max(1.0, ly1 - ly0);
    };
    cairo_set_line_width(cr, 1);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 11);
    for (int e = 0; e <= int(lx1); ++e) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, px(std::pow(10, e)), top);
        cairo_line_to(cr, px(std::pow(10, e)), h - bottom);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        cairo_move_to(cr, px(std::pow(10, e)) - 10, h - bottom + 16);
        cairo_show_text(cr, ("1e" + std::to_string(e)).c_str());
    }
    for (int e = int(ly0); e <= int(ly1); ++e) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, left, py(std::pow(10, e)));
        cairo_line_to(cr, w - right, py(std::pow(10, e)));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        cairo_move_to(cr, 8, py(std::pow(10, e)) + 4);
        cairo_show_text(cr, (number(std::pow(10, e)) + " ms").c_str());
    }
    cairo_move_to(cr, left + 120, h - 12);
    cairo_show_text(cr, ("raised objects (view " + std::to_string(views) + " px wide)").c_str());
    const double palette[6][3] = {{0.80, 0.25, 0.20}, {0.20, 0.45, 0.80}, {0.25, 0.60, 0.30},
                                  {0.60, 0.35, 0.70}, {0.85, 0.55, 0.10}, {0.35, 0.35, 0.35}};
    int index = 0;
    for (const auto &[name, points] : curves) {
        const double *c = palette[index % 6];
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        cairo_set_line_width(cr, 2);
        if (name.find("shapes") != std::string::npos) {
            const double dash[] = {5, 3};
            cairo_set_dash(cr, dash, 2, 0);
        }
        for (size_t k = 0; k < points.size(); ++k)
            (k ? cairo_line_to : cairo_move_to)(cr, px(points[k].first), py(points[k].second));
        cairo_stroke(cr);
        cairo_move_to(cr, w - right + 10, top + 14 + 16 * index);
        cairo_line_to(cr, w - right + 34, top + 14 + 16 * index);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_move_to(cr, w - right + 40, top + 18 + 16 * index);
        cairo_show_text(cr, name.c_str());
        ++index;
    }
    cairo_destroy(cr);
    const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string generatedDocument(const std::string &kind, int objects, int width, int height) {
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
        << "' viewBox='0 0 " << width << ' ' << height << "'>\n<rect width='" << width
        << "' height='" << height << "' fill='" << (kind == "city" ? "#e9e5dc" : "#f5f1e8")
        << "'/>\n";
    std::mt19937_64 random(uint64_t(objects) * 31 + kind.size());
    if (kind == "city")
        city(svg, objects, width, height, random);
    else
        shapes(svg, objects, width, height, random);
    svg << "</svg>\n";
    return svg.str();
}

void runObjects(const dlls::Instance &instance, const ObjectsBenchOptions &o) {
    const dlls::RenderApi api(instance);
    std::ofstream csv(o.csv);
    if (!csv) throw std::runtime_error("cannot write " + o.csv);
    csv << "kind,light,objects,quality,width,height,ms_median,ratio_to_one,process_ms,"
           "process_peak_mib,rsvg_ms,rsvg_peak_mib\n";
    std::vector<float> out(size_t(o.width) * o.height * 3);
    dlls_image_view view{out.data(), int64_t(o.width) * 12, o.width, o.height, DLLS_PIXEL_RGB_F32,
                         0};
    const char *names[] = {"draft", "preview", "final"};
    std::map<std::string, std::vector<std::pair<double, double>>> curves;
    // A sun (parallel rays) and a lamp (alpha_e 0.3: rays fan out from below the emitter).
    for (const Light &light : {Light{"sun", 0.0}, Light{"lamp", 0.3}})
        for (const std::string kind : {"city", "shapes"}) {
            std::map<std::string, double> one;  // ms at N = 1, per quality
            for (const int n : o.counts) {
                const std::string svg = generatedDocument(kind, n, o.width, o.height);
                const std::string file = o.scratchDir + "/objects-" + kind + ".svg";
                std::ofstream(file) << svg;
                const dlls::Scene scene = api.loadScene(svg.data(), svg.size(), o.scratchDir.c_str());
                const dlls_light_params params = lightFor(instance, light.alphaE, o.width, o.height);
                const bool big = n >= 10000;
                const ProcessRun rsvg =
                    runProcess({"rsvg-convert", file, "-o", o.scratchDir + "/objects-rsvg.png"});
                for (uint32_t q = DLLS_QUALITY_DRAFT; q <= DLLS_QUALITY_FINAL; ++q) {
                    dlls_render_request r = viewRequest({{0, 0}, 1, o.width, o.height}, q,
                                                        {0, 0, o.width, o.height}, o.threads);
                    r.irradiance = &view;
                    r.seed = 7;
                    api.render(scene, params, nullptr, r);  // masks built once, as a host's
                    const double ms = medianMilliseconds(big ? std::max(1, o.runs / 2) : o.runs,
                                                         [&] { api.render(scene, params, nullptr, r); });
                    if (n == o.counts.front()) one[names[q]] = ms;
                    // The same level as a whole process, beside rsvg-convert of the same SVG.
                    const ProcessRun p = runProcess(
                        {o.demo, "--plugin", o.plugin, "render", file, "-o",
                         o.scratchDir + "/objects.png", "--quality", names[q], "--shadow-dir",
                         "1,0.7", "--alpha-s", "0.7", "--blur", "3,2,20", "--alpha-e",
                         number(light.alphaE)});
                    std::fprintf(stderr,
                                 "objects %-6s %-4s %6d %-7s %9.1f ms (x%.2f of one)  process %8.1f ms "
                                 "%7.1f MiB  rsvg-convert %7.1f ms %6.1f MiB\n",
                                 kind.c_str(), light.name.c_str(), n, names[q], ms, ms / one[names[q]],
                                 p.ms, p.peakMiB, rsvg.ms, rsvg.peakMiB);
                    csv << kind << ',' << light.name << ',' << n << ',' << names[q] << ',' << o.width
                        << ',' << o.height << ',' << number(ms) << ',' << number(ms / one[names[q]])
                        << ',' << number(p.ms) << ',' << number(p.peakMiB) << ','
                        << number(rsvg.ms) << ',' << number(rsvg.peakMiB) << '\n';
                    curves[kind + " " + light.name + " " + names[q]].push_back({double(n), ms});
                }
                // A shadow drag at preview: one accumulator, the direction turning 2 degrees a frame.
                const dlls::Accumulator acc(instance);
                dlls_render_request r = viewRequest({{0, 0}, 1, o.width, o.height},
                                                    DLLS_QUALITY_PREVIEW, {0, 0, o.width, o.height},
                                                    o.threads);
                r.irradiance = &view;
                dlls_light_params frame = params;
                acc.renderPass(scene, frame, nullptr, r);
                int f = 0;
                const double dragMs = medianMilliseconds(big ? 5 : 11, [&] {
                    const double angle = (f++ % 2 ? 2.0 : -2.0) * M_PI / 180;
                    frame.shadow_dir[0] = std::cos(angle) * params.shadow_dir[0] -
                                          std::sin(angle) * params.shadow_dir[1];
                    frame.shadow_dir[1] = std::sin(angle) * params.shadow_dir[0] +
                                          std::cos(angle) * params.shadow_dir[1];
                    acc.renderPass(scene, frame, nullptr, r);
                });
                if (n == o.counts.front()) one["drag"] = dragMs;
                std::fprintf(stderr, "objects %-6s %-4s %6d drag    %9.1f ms (x%.2f of one)\n",
                             kind.c_str(), light.name.c_str(), n, dragMs, dragMs / one["drag"]);
                csv << kind << ',' << light.name << ',' << n << ",drag-preview," << o.width << ','
                    << o.height << ',' << number(dragMs) << ',' << number(dragMs / one["drag"])
                    << ",,,,\n";
            }
        }
    writePlot(curves, o.plot, o.width);
}

}  // namespace bench
