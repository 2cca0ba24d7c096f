#include "editor/profile_editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace demo {
namespace {

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

std::vector<std::string> words(const std::string &text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

}  // namespace

void ProfileEditor::setObjects(std::vector<dlls_object_info> objects) {
    objects_ = std::move(objects);
    profiles_.clear();
    for (const dlls_object_info &o : objects_)
        profiles_.push_back(o.profile[0] ? std::string(o.profile) : std::string("flat"));
}

int ProfileEditor::objectAt(double x, double y) const {
    for (int k = int(objects_.size()) - 1; k >= 0; --k) {
        const dlls_rect_d &b = objects_[size_t(k)].bounds;
        if (x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height) return k;
    }
    return -1;
}

const std::string &ProfileEditor::profileOf(int k) const {
    return profiles_.at(size_t(k));
}

std::string ProfileEditor::cycle(int k) {
    const dlls_object_info &o = objects_.at(size_t(k));
    // A bevel a sixth of the smaller side wide; a plane rising a fifth of the height per
    // tenth of the width.
    const double side = std::min(o.bounds.width, o.bounds.height);
    const std::string w = number(std::max(side / 6, 1e-3));
    const std::string kind = words(profiles_[size_t(k)]).front();
    std::string next = kind == "flat"    ? "bevel " + w
                       : kind == "bevel" ? "round " + w
                       : kind == "round" ? "dome"
                       : kind == "dome"  ? "plane " + number(2 * o.height / o.bounds.width) + " 0"
                                         : "flat";
    profiles_[size_t(k)] = next;
    edits_[o.id] = next;
    return next;
}

std::string ProfileEditor::vary(int k) {
    const dlls_object_info &o = objects_.at(size_t(k));
    const std::vector<std::string> w = words(profiles_[size_t(k)]);
    std::string next = profiles_[size_t(k)];
    const double side = std::min(o.bounds.width, o.bounds.height);
    if ((w[0] == "bevel" || w[0] == "round") && w.size() == 2) {
        const double width = std::stod(w[1]) * 1.5;  // wider, back to narrow past the middle
        next = w[0] + " " + number(width > side / 2 ? side / 12 : width);
    } else if (w[0] == "plane" && w.size() == 3) {
        next = "plane " + w[1] + " " + number(std::fmod(std::stod(w[2]) + 45, 360));
    }
    profiles_[size_t(k)] = next;
    edits_[o.id] = next;
    return next;
}

std::vector<dlls_profile_override> ProfileEditor::overrides() const {
    std::vector<dlls_profile_override> out;
    for (const auto &[id, profile] : edits_) out.push_back({id.c_str(), profile.c_str()});
    return out;
}

void ProfileEditor::drawOverlay(cairo_t *cr, const dlls_affine &v) const {
    cairo_save(cr);
    cairo_matrix_t m;
    cairo_matrix_init(&m, v.xx, v.yx, v.xy, v.yy, v.x0, v.y0);
    for (size_t k = 0; k < objects_.size(); ++k) {
        const std::vector<std::string> w = words(profiles_[k]);
        if (w.empty() || w[0] == "flat") continue;
        const dlls_rect_d &b = objects_[k].bounds;
        cairo_save(cr);
        cairo_transform(cr, &m);
        cairo_rectangle(cr, b.x, b.y, b.width, b.height);
        const double cx = b.x + b.width / 2, cy = b.y + b.height / 2;
        if ((w[0] == "bevel" || w[0] == "round") && w.size() == 2) {
            // Where the top is reached: the bounds inset by the width.
            const double inset = std::min(std::stod(w[1]), std::min(b.width, b.height) / 2);
            cairo_rectangle(cr, b.x + inset, b.y + inset, b.width - 2 * inset,
                            b.height - 2 * inset);
        } else if (w[0] == "dome") {
            cairo_new_sub_path(cr);
            cairo_arc(cr, cx, cy, std::min(b.width, b.height) / 8, 0, 2 * 3.14159265358979);
        } else if (w[0] == "plane" && w.size() == 3) {
            const double a = std::stod(w[2]) * 3.14159265358979 / 180;
            const double r = std::min(b.width, b.height) / 3;
            const double tx = cx + r * std::cos(a), ty = cy + r * std::sin(a);
            cairo_move_to(cr, cx - r * std::cos(a), cy - r * std::sin(a));
            cairo_line_to(cr, tx, ty);
            for (const double side : {2.6, -2.6}) {  // the arrow's head, toward the rise
                cairo_move_to(cr, tx, ty);
                cairo_line_to(cr, tx + r / 4 * std::cos(a + side), ty + r / 4 * std::sin(a + side));
            }
        }
        cairo_restore(cr);  // stroked in screen units
        cairo_set_line_width(cr, 1.5);
        const double dash[] = {4, 3};
        cairo_set_dash(cr, dash, 2, 0);
        cairo_set_source_rgba(cr, 1, 0.85, 0.2, 0.9);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        double sx = b.x, sy = b.y;
        cairo_matrix_transform_point(&m, &sx, &sy);
        cairo_move_to(cr, sx + 3, sy - 4);
        cairo_show_text(cr, profiles_[k].c_str());
    }
    cairo_restore(cr);
}

}  // namespace demo
