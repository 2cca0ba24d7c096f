#include "light_options.h"

#include <cmath>
#include <stdexcept>

#include <dlls/dlls.h>

#include "cli_numbers.h"

namespace demo {

void LightOptions::addTo(CLI::App &app) {
    app.add_option("--gel", gel, "gel image (PNG, JPEG, EXR or SVG); default: white")
        ->group("Light");
    app.add_option("--rect", rect, "texture rectangle X,Y,W,H (default: the whole canvas)")
        ->group("Light");
    app.add_option("--shadow-dir", shadowDir, "direction shadows fall DX,DY")->group("Light");
    app.add_option("--alpha-s", alphaS, "shadow length: cos of the light angle")->group("Light");
    app.add_option("--blur", blur, "blur ellipse on the canvas KA,KB[,DEG] (DEG: 0 when left out)")
        ->group("Light");
    app.add_option("--alpha-e", alphaE, "emitter ratio z_g/z_e")->group("Light");
    app.add_option("--gel-height", gelHeight,
                   "gel height z_g (default 0: 1.5 x the tallest object)")
        ->group("Light");
    app.add_option("--intensity", intensity, "irradiance at the texture centre")->group("Light");
    app.add_option("--ambient", ambient,
                   "light in full shadow, A or R,G,B (linear; one for the whole set of lights)")
        ->group("Light");
    app.add_option("--normalize", normalize, "how the centre stays at --intensity")->group("Light");
}

void addPerSetOptions(CLI::App &app, LightOptions &o) {
    app.add_option("--color", o.color,
                   "the light's colour R,G,B, linear, each >= 0 (default 1,1,1)")
        ->group("Light");
    app.add_option("--name", o.name, "the light's name (unique among the scene's lights)")
        ->group("Light");
    app.add_option("--gel-rotation", o.gelRotation,
                   "turn the gel about the rectangle's centre, from +x toward +y")
        ->group("Light");
}

void LightOptions::addSourceTo(CLI::App &app) {
    app.add_option("--light", lightFiles,
                   "the lights to start from: stored-light JSON files, one light or a set each "
                   "(store --print writes one; - reads stdin), instead of the SVG's stored "
                   "lights; repeat for several. The other light options change only the fields "
                   "they name, of the --select'ed light.")
        ->group("Light");
    app.add_flag("--ignore-stored-light", ignoreStored,
                 "start from the defaults, not from the lights the SVG stores")
        ->group("Light");
    app.add_option("--select", select,
                   "the light the light options change: its 1-based index or its name "
                   "(default: the first)")
        ->group("Light");
    addPerSetOptions(app, *this);
}

namespace {

constexpr const char *kPerLightOptions[] = {
    "--gel",        "--rect",      "--shadow-dir", "--alpha-s", "--blur", "--alpha-e",
    "--gel-height", "--intensity", "--normalize",  "--color",   "--name"};

bool given(const CLI::App &app, const char *name) {
    try {
        return app.count(name) > 0;
    } catch (const CLI::OptionNotFound &) {
        return false;  // a command without that option
    }
}

}  // namespace

bool LightOptions::anyPerLightGiven(const CLI::App &app) const {
    for (const char *option : kPerLightOptions)
        if (given(app, option)) return true;
    return false;
}

bool LightOptions::anyGiven(const CLI::App &app) const {
    if (anyPerLightGiven(app)) return true;
    for (const char *option : {"--ambient", "--light", "--ignore-stored-light", "--select"})
        if (given(app, option)) return true;
    return false;
}

void LightOptions::applyColor(std::array<double, 3> &c) const {
    if (color.empty()) return;
    const auto v = parseList(color, "--color", 3, 3);
    for (size_t k = 0; k < 3; ++k) {
        if (!(v[k] >= 0 && v[k] <= DLLS_MAX_LIGHT_COLOR))
            throw std::invalid_argument("--color components must be in [0, 1e30], got '" + color +
                                        "'");
        c[k] = v[k];
    }
}

void LightOptions::applyRotation(double &degrees) const {
    if (gelRotation.empty()) return;
    const double v = parseNumber(gelRotation, "--gel-rotation");
    if (!(std::abs(v) <= DLLS_MAX_GEL_ROTATION_DEG))
        throw std::invalid_argument(
            "--gel-rotation must be a finite angle of at most 1e6 "
            "degrees, got '" +
            gelRotation + "'");
    degrees = v;
}

void LightOptions::applyAmbient(std::array<double, 3> &a) const {
    if (ambient.empty()) return;
    const auto v = parseList(ambient, "--ambient", 1, 3);
    if (v.size() == 2)
        throw std::invalid_argument("--ambient takes A or R,G,B, got '" + ambient + "'");
    for (size_t k = 0; k < 3; ++k) {
        const double x = v[v.size() == 1 ? 0 : k];
        if (!(x >= 0 && x <= 1))
            throw std::invalid_argument("--ambient must be in [0, 1], got '" + ambient + "'");
        a[k] = x;
    }
}

void LightOptions::apply(dlls_light_params &params) const {
    if (!rect.empty()) {
        const auto v = parseList(rect, "--rect", 4, 4);
        params.texture_rect = {v[0], v[1], v[2], v[3]};
    }
    if (!shadowDir.empty()) {
        const auto v = parseList(shadowDir, "--shadow-dir", 2, 2);
        params.shadow_dir[0] = v[0];
        params.shadow_dir[1] = v[1];
    }
    if (!alphaS.empty()) params.alpha_s = parseNumber(alphaS, "--alpha-s");
    if (!blur.empty()) {
        const auto v = parseList(blur, "--blur", 2, 3);
        params.blur_a = v[0];
        params.blur_b = v[1];
        params.blur_angle_deg = v.size() > 2 ? v[2] : 0.0;
    }
    if (!alphaE.empty()) params.alpha_e = parseNumber(alphaE, "--alpha-e");
    if (!gelHeight.empty()) {
        params.gel_height = parseNumber(gelHeight, "--gel-height");
        // 0 is "automatic", as in the ABI and the stored light's JSON.
        if (!(params.gel_height >= 0))
            throw std::invalid_argument("--gel-height must be >= 0 (0: automatic), got '" +
                                        gelHeight + "'");
    }
    if (!intensity.empty()) params.intensity = parseNumber(intensity, "--intensity");
    if (normalize.empty())
        ;  // unchanged
    else if (normalize == "exact")
        params.normalization = DLLS_NORMALIZE_EXACT;
    else if (normalize == "paper")
        params.normalization = DLLS_NORMALIZE_PAPER;
    else
        throw std::invalid_argument("--normalize must be 'exact' or 'paper', got '" + normalize +
                                    "'");
}

}  // namespace demo
