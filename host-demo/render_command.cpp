#include "render_command.h"

#include <dlls/cpp/dlls.hpp>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "cli_numbers.h"
#include "plugin_path.h"

namespace demo {
namespace {

std::vector<char> readFile(const std::string &path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw std::runtime_error("cannot read " + path + ": no such file");
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw std::runtime_error("cannot read " + path);
    return bytes;
}

std::string extensionOf(const std::string &path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char &c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

uint32_t qualityFromName(const std::string &name) {
    if (name == "draft") return DLLS_QUALITY_DRAFT;
    if (name == "preview") return DLLS_QUALITY_PREVIEW;
    if (name == "final") return DLLS_QUALITY_FINAL;
    if (name == "reference") return DLLS_QUALITY_REFERENCE;
    throw std::invalid_argument("--quality must be draft, preview, final or reference, got '" +
                                name + "'");
}

uint64_t parseCount(const std::string &text, const std::string &option, double max) {
    const double v = parseNumber(text, option);
    if (!(v >= 0 && v <= max && std::floor(v) == v))
        throw std::invalid_argument(option + " must be a whole number in [0, " +
                                    std::to_string(uint64_t(max)) + "], got '" + text + "'");
    return uint64_t(v);
}

// A progress bar on stderr, only when stderr is a terminal.
struct ProgressBar {
    bool enabled = ::isatty(2) != 0;
    int lastPercent = -1;
    static uint32_t DLLS_ABI callback(void *self, double fraction) {
        auto *bar = static_cast<ProgressBar *>(self);
        const int percent = int(fraction * 100);
        if (bar->enabled && percent != bar->lastPercent) {
            bar->lastPercent = percent;
            const int filled = percent * 40 / 100;
            std::fprintf(stderr, "\r[%.*s%*s] %3d%%", filled, "########################################",
                         40 - filled, "", percent);
            std::fflush(stderr);
        }
        return 0;
    }
    void finish() const {
        if (enabled && lastPercent >= 0) std::fprintf(stderr, "\r%*s\r", 48, "");
    }
};

}  // namespace

void RenderOptions::addTo(CLI::App &command) {
    command.add_option("scene", scene, "the SVG scene")->required();
    command.add_option("-o,--output", output, "the lit design (PNG)")->required();
    command.add_option("--irradiance", irradiance, "also write E(p) as linear float EXR");
    command.add_option("--quality", quality, "draft|preview|final|reference (default final)")
        ->group("Quality");
    command.add_option("--samples", samples, "samples per pixel (default: per quality)")
        ->group("Quality");
    command.add_option("--seed", seed, "sampling seed (default 0)")->group("Quality");
    command.add_option("--scale", scale, "pixels per canvas unit (default 1)");
    command.add_option("--threads", threads, "worker threads (default: one per core)");
    command.add_flag("--light-art", lightArt, "light raised objects at their own height");
    light.addTo(command);
}

int RenderOptions::run(const std::string &pluginPath) const {
    // Everything that can be checked before the render is checked first.
    if (extensionOf(output) != ".png")
        throw std::invalid_argument("-o must name a .png file, got '" + output + "'");
    if (!irradiance.empty() && extensionOf(irradiance) != ".exr")
        throw std::invalid_argument("--irradiance must name a .exr file, got '" + irradiance + "'");
    const double s = parseNumber(scale, "--scale");
    if (!(std::isfinite(s) && s > 0))
        throw std::invalid_argument("--scale must be a finite number > 0, got '" + scale + "'");
    dlls_render_request request{};
    request.struct_size = sizeof request;
    request.quality = qualityFromName(quality);
    if (!samples.empty()) request.samples = uint32_t(parseCount(samples, "--samples", 1 << 20));
    if (!seed.empty()) request.seed = parseCount(seed, "--seed", 9.007199254740992e15);
    if (!threads.empty()) request.threads = uint32_t(parseCount(threads, "--threads", 256));
    request.composite_mode = lightArt ? DLLS_COMPOSITE_LIGHT_ART : DLLS_COMPOSITE_UNDER_ART;

    const std::vector<char> svg = readFile(scene);
    const dlls::Plugin plugin(findPlugin(pluginPath));
    const dlls::Instance instance(plugin);
    const dlls::LightApi lightApi(instance);
    const dlls::RenderApi api(instance);
    const std::string baseDir = std::filesystem::absolute(scene).parent_path().string();
    const dlls::Scene sceneHandle = api.loadScene(svg.data(), svg.size(), baseDir.c_str());
    const dlls_scene_info info = api.info(sceneHandle);

    dlls_light_params params = lightApi.defaults();
    params.texture_rect = info.canvas;  // default: the whole canvas
    light.apply(params);
    lightApi.validate(params);
    dlls::Gel gel;
    if (!light.gel.empty()) gel = api.loadGel(light.gel);

    const double widthPx = std::ceil(info.canvas.width * s - 1e-9);
    const double heightPx = std::ceil(info.canvas.height * s - 1e-9);
    if (!(widthPx <= DLLS_MAX_RENDER_SIDE && heightPx <= DLLS_MAX_RENDER_SIDE &&
          widthPx * heightPx <= double(DLLS_MAX_RENDER_PIXELS)))
        throw std::invalid_argument("a " + std::to_string(int64_t(widthPx)) + " x " +
                                    std::to_string(int64_t(heightPx)) +
                                    " render exceeds the pixel budget (16384 per side, 67 Mpx)");
    const int w = std::max(1, int(widthPx)), h = std::max(1, int(heightPx));
    request.origin[0] = info.canvas.x;
    request.origin[1] = info.canvas.y;
    request.scale = s;
    request.window = {0, 0, w, h};

    std::vector<uint8_t> composite(size_t(w) * h * 4);
    dlls_image_view compositeView{composite.data(), int64_t(w) * 4, w, h, DLLS_PIXEL_RGBA8_SRGB, 0};
    request.composite = &compositeView;
    std::vector<float> irradianceBuffer;
    dlls_image_view irradianceView{};
    if (!irradiance.empty()) {
        irradianceBuffer.resize(size_t(w) * h * 3);
        irradianceView = {irradianceBuffer.data(), int64_t(w) * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
        request.irradiance = &irradianceView;
    }
    ProgressBar bar;
    request.progress = &ProgressBar::callback;
    request.progress_user = &bar;
    try {
        api.render(sceneHandle, params, light.gel.empty() ? nullptr : &gel, request);
    } catch (...) {
        bar.finish();
        throw;
    }
    bar.finish();
    if (!irradiance.empty()) api.writeImage(irradiance, irradianceView);
    api.writeImage(output, compositeView);
    return 0;
}

}  // namespace demo
