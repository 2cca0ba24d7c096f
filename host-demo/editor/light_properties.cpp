#include "editor/light_properties.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace demo {
namespace {

double linearFromSrgb(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double srgbFromLinear(double c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

struct Widgets {
    GtkWidget *name, *hex, *button, *strength, *message;
    bool syncing = false;
};

// The hex entry and the colour button show one colour: each follows the other.
void hexChanged(GtkEditable *, gpointer data) {
    auto *w = static_cast<Widgets *>(data);
    if (w->syncing) return;
    const auto linear = linearFromHex(gtk_entry_get_text(GTK_ENTRY(w->hex)));
    if (!linear) return;
    const GdkRGBA rgba{srgbFromLinear((*linear)[0]), srgbFromLinear((*linear)[1]),
                       srgbFromLinear((*linear)[2]), 1};
    w->syncing = true;
    gtk_color_chooser_set_rgba(GTK_COLOR_CHOOSER(w->button), &rgba);
    w->syncing = false;
}

void buttonChanged(GtkColorButton *, gpointer data) {
    auto *w = static_cast<Widgets *>(data);
    if (w->syncing) return;
    GdkRGBA rgba;
    gtk_color_chooser_get_rgba(GTK_COLOR_CHOOSER(w->button), &rgba);
    w->syncing = true;
    gtk_entry_set_text(GTK_ENTRY(w->hex),
                       hexFromLinear({linearFromSrgb(rgba.red), linearFromSrgb(rgba.green),
                                      linearFromSrgb(rgba.blue)})
                           .c_str());
    w->syncing = false;
}

GtkWidget *label(const char *text) {
    GtkWidget *l = gtk_label_new(text);
    gtk_label_set_xalign(GTK_LABEL(l), 0);
    return l;
}

}  // namespace

std::string hexFromLinear(const std::array<double, 3> &linear) {
    int v[3];
    for (int k = 0; k < 3; ++k)
        v[k] = int(std::lround(255 * srgbFromLinear(std::clamp(linear[size_t(k)], 0.0, 1.0))));
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", v[0], v[1], v[2]);
    return text;
}

std::optional<std::array<double, 3>> linearFromHex(const std::string &hex) {
    if (hex.size() != 4 && hex.size() != 7) return std::nullopt;
    if (hex[0] != '#') return std::nullopt;
    const bool shortForm = hex.size() == 4;
    std::array<double, 3> out{};
    for (size_t k = 0; k < 3; ++k) {
        const int hi = hexDigit(hex[shortForm ? 1 + k : 1 + 2 * k]);
        const int lo = hexDigit(hex[shortForm ? 1 + k : 2 + 2 * k]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out[k] = linearFromSrgb((hi * 16 + lo) / 255.0);
    }
    return out;
}

std::optional<LightProperties> runLightProperties(
    GtkWindow *parent, const LightProperties &start,
    const std::function<std::string(const LightProperties &)> &check,
    const std::function<void()> &shown) {
    GtkWidget *dialog = gtk_dialog_new_with_buttons(
        "Light properties", parent,
        GtkDialogFlags(GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT), "_Cancel",
        GTK_RESPONSE_CANCEL, "_OK", GTK_RESPONSE_OK, nullptr);
    gtk_dialog_set_default_response(GTK_DIALOG(dialog), GTK_RESPONSE_OK);
    // A colour brighter than white is its hue (max component 1) times a strength.
    const double strength =
        std::max(1.0, *std::max_element(start.color.begin(), start.color.end()));
    std::array<double, 3> hue = start.color;
    for (double &c : hue) c /= strength;

    Widgets w{};
    w.name = gtk_entry_new();
    gtk_entry_set_text(GTK_ENTRY(w.name), start.name.c_str());
    gtk_entry_set_placeholder_text(GTK_ENTRY(w.name), "unnamed");
    w.hex = gtk_entry_new();
    const std::string startHex = hexFromLinear(hue);
    gtk_entry_set_text(GTK_ENTRY(w.hex), startHex.c_str());
    w.button = gtk_color_button_new();
    gtk_color_chooser_set_use_alpha(GTK_COLOR_CHOOSER(w.button), FALSE);
    w.strength = gtk_spin_button_new_with_range(0, 1e6, 0.1);
    gtk_spin_button_set_digits(GTK_SPIN_BUTTON(w.strength), 2);
    gtk_spin_button_set_value(GTK_SPIN_BUTTON(w.strength), strength);
    w.message = label("");
    for (GtkWidget *entry : {w.name, w.hex, w.strength})
        gtk_entry_set_activates_default(GTK_ENTRY(entry), TRUE);
    hexChanged(nullptr, &w);
    g_signal_connect(w.hex, "changed", G_CALLBACK(hexChanged), &w);
    g_signal_connect(w.button, "color-set", G_CALLBACK(buttonChanged), &w);

    GtkWidget *grid = gtk_grid_new();
    gtk_grid_set_row_spacing(GTK_GRID(grid), 6);
    gtk_grid_set_column_spacing(GTK_GRID(grid), 8);
    gtk_container_set_border_width(GTK_CONTAINER(grid), 10);
    gtk_grid_attach(GTK_GRID(grid), label("Name"), 0, 0, 1, 1);
    gtk_grid_attach(GTK_GRID(grid), w.name, 1, 0, 2, 1);
    gtk_grid_attach(GTK_GRID(grid), label("Colour (sRGB)"), 0, 1, 1, 1);
    gtk_grid_attach(GTK_GRID(grid), w.hex, 1, 1, 1, 1);
    gtk_grid_attach(GTK_GRID(grid), w.button, 2, 1, 1, 1);
    gtk_grid_attach(GTK_GRID(grid), label("Strength ×"), 0, 2, 1, 1);
    gtk_grid_attach(GTK_GRID(grid), w.strength, 1, 2, 2, 1);
    gtk_grid_attach(GTK_GRID(grid), w.message, 0, 3, 3, 1);
    gtk_container_add(GTK_CONTAINER(gtk_dialog_get_content_area(GTK_DIALOG(dialog))), grid);
    gtk_widget_show_all(dialog);
    shown();

    std::optional<LightProperties> result;
    while (gtk_dialog_run(GTK_DIALOG(dialog)) == GTK_RESPONSE_OK) {
        gtk_spin_button_update(GTK_SPIN_BUTTON(w.strength));
        const auto picked = linearFromHex(gtk_entry_get_text(GTK_ENTRY(w.hex)));
        if (!picked) {
            gtk_label_set_text(GTK_LABEL(w.message), "the colour is #rrggbb or #rgb");
            continue;
        }
        LightProperties p;
        p.name = gtk_entry_get_text(GTK_ENTRY(w.name));
        const double s = gtk_spin_button_get_value(GTK_SPIN_BUTTON(w.strength));
        // An untouched colour stays as it was (the hex field holds 8 bits of it).
        const bool sameColour =
            gtk_entry_get_text(GTK_ENTRY(w.hex)) == startHex && std::abs(s - strength) < 5e-3;
        for (size_t k = 0; k < 3; ++k) p.color[k] = sameColour ? start.color[k] : (*picked)[k] * s;
        if (const std::string why = check(p); !why.empty()) {
            gtk_label_set_text(GTK_LABEL(w.message), why.c_str());
            continue;
        }
        result = p;
        break;
    }
    gtk_widget_destroy(dialog);
    return result;
}

}  // namespace demo
