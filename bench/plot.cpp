#include "plot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

namespace bench {
namespace {

struct Colour {
    double r, g, b;
};

Colour colourFor(const std::string &method) {
    static const std::map<std::string, Colour> known = {
        {"dlls-levels", {0.80, 0.33, 0.10}},         {"dlls-progressive", {0.12, 0.47, 0.71}},
        {"dlls-final-spp", {0.17, 0.63, 0.17}},      {"dlls-reference-spp", {0.50, 0.50, 0.50}},
        {"librsvg-art", {0.58, 0.40, 0.74}},         {"librsvg-fespotlight", {0.84, 0.15, 0.16}},
        {"dlls-drag", {0.90, 0.62, 0.00}},           {"process-dlls-demo", {0.35, 0.20, 0.05}},
        {"process-rsvg-convert", {0.30, 0.75, 0.80}}};
    const auto it = known.find(method);
    return it != known.end() ? it->second : Colour{0, 0, 0};
}

void text(cairo_t *cr, double x, double y, const std::string &s, double size, bool right = false) {
    cairo_set_font_size(cr, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    cairo_move_to(cr, right ? x - e.x_advance : x, y);
    cairo_show_text(cr, s.c_str());
}

std::string decade(int e) {
    char buf[32];
    if (e >= 0)
        std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
    else
        std::snprintf(buf, sizeof buf, "1e%d", e);
    return buf;
}

void drawPanel(cairo_t *cr, const Panel &panel, double x0, double y0, double w, double h) {
    const double left = x0 + 62, right = x0 + w - 16, top = y0 + 30, bottom = y0 + h - 44;
    // Axis ranges in decades, from the data.
    double tMin = 1e300, tMax = -1e300, eMin = 1e300, eMax = -1e300;
    for (const Curve &c : panel.curves)
        for (auto [t, e] : c.points) {
            if (!(t > 0 && e > 0)) continue;
            tMin = std::min(tMin, t);
            tMax = std::max(tMax, t);
            eMin = std::min(eMin, e);
            eMax = std::max(eMax, e);
        }
    for (const Marker &m : panel.markers) {
        tMin = std::min(tMin, m.ms);
        tMax = std::max(tMax, m.ms);
    }
    if (tMin > tMax) return;
    const int tLo = int(std::floor(std::log10(tMin))), tHi = int(std::ceil(std::log10(tMax)));
    const int eLo = int(std::floor(std::log10(eMin))),
              eHi = std::max(eLo + 1, int(std::ceil(std::log10(eMax))));
    auto px = [&](double t) { return left + (std::log10(t) - tLo) / (tHi - tLo) * (right - left); };
    auto py = [&](double e) {
        return bottom - (std::log10(e) - eLo) / (eHi - eLo) * (bottom - top);
    };

    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    text(cr, left, y0 + 20, panel.title, 15);
    cairo_set_line_width(cr, 1);
    for (int d = tLo; d <= tHi; ++d) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, px(std::pow(10, d)), top);
        cairo_line_to(cr, px(std::pow(10, d)), bottom);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text(cr, px(std::pow(10, d)) - 8, bottom + 16, decade(d), 11);
    }
    for (int d = eLo; d <= eHi; ++d) {
        cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
        cairo_move_to(cr, left, py(std::pow(10, d)));
        cairo_line_to(cr, right, py(std::pow(10, d)));
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text(cr, left - 6, py(std::pow(10, d)) + 4, decade(d), 11, true);
    }
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_rectangle(cr, left, top, right - left, bottom - top);
    cairo_stroke(cr);
    text(cr, 0.5 * (left + right) - 60, bottom + 34, "render time (ms, log)", 12);
    cairo_save(cr);
    cairo_move_to(cr, x0 + 16, 0.5 * (top + bottom) + 60);
    cairo_rotate(cr, -M_PI / 2);
    cairo_set_font_size(cr, 12);
    cairo_show_text(cr, "relative RMSE (log)");
    cairo_restore(cr);

    for (const Marker &m : panel.markers) {
        const Colour c = colourFor(m.method);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        const double dash[] = {5, 4};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_move_to(cr, px(m.ms), top);
        cairo_line_to(cr, px(m.ms), bottom);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
    }
    for (const Curve &curve : panel.curves) {
        const Colour c = colourFor(curve.method);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_set_line_width(cr, 2);
        bool first = true;
        for (auto [t, e] : curve.points) {
            if (!(t > 0 && e > 0)) continue;
            if (first)
                cairo_move_to(cr, px(t), py(e));
            else
                cairo_line_to(cr, px(t), py(e));
            first = false;
        }
        cairo_stroke(cr);
        for (auto [t, e] : curve.points) {
            if (!(t > 0 && e > 0)) continue;
            cairo_arc(cr, px(t), py(e), 3.2, 0, 2 * M_PI);
            cairo_fill(cr);
        }
    }
}

}  // namespace

void writeErrorTimePlot(const std::vector<Panel> &panels, const std::string &path) {
    const int columns = panels.size() > 1 ? 2 : 1;
    const int rows = int((panels.size() + columns - 1) / columns);
    const double pw = 520, ph = 340, legend = 56;
    const int width = int(pw * columns), height = int(ph * rows + legend);
    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    cairo_t *cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    for (size_t i = 0; i < panels.size(); ++i)
        drawPanel(cr, panels[i], pw * double(i % columns), ph * double(i / columns), pw, ph);
    // Legend, in two rows.
    double x = 20, y = height - 34;
    for (const char *m :
         {"dlls-levels", "dlls-progressive", "dlls-final-spp", "dlls-reference-spp", "dlls-drag",
          "librsvg-art", "librsvg-fespotlight", "process-dlls-demo", "process-rsvg-convert"}) {
        if (std::string(m) == "librsvg-art") {
            x = 20;
            y = height - 12;
        }
        const Colour c = colourFor(m);
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        cairo_rectangle(cr, x, y - 9, 14, 10);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        text(cr, x + 18, y, m, 12);
        cairo_text_extents_t e;
        cairo_text_extents(cr, m, &e);
        x += 18 + e.x_advance + 22;
    }
    cairo_destroy(cr);
    const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + path);
}

}  // namespace bench
