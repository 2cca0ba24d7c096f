#include "render_command.h"

#include "scene_light.h"

#include <sys/resource.h>
#include <unistd.h>
#include <dlls/cpp/dlls.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "cli_numbers.h"
#include "file_io.h"
#include "plugin_path.h"

namespace demo {
namespace {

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

// A progress bar on stderr, only when stderr is a terminal; after two seconds it shows the
// time left at the rate so far.
struct ProgressBar {
    bool enabled = ::isatty(2) != 0;
    int lastPercent = -1;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    static uint32_t DLLS_ABI callback(void *self, double fraction) {
        auto *bar = static_cast<ProgressBar *>(self);
        const int percent = int(fraction * 100);
        if (bar->enabled && percent != bar->lastPercent) {
            bar->lastPercent = percent;
            const int filled = percent * 40 / 100;
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - bar->start)
                    .count();
            char eta[32] = "";
            if (elapsed > 2 && fraction > 0.01 && fraction < 1)
                std::snprintf(eta, sizeof eta, "  %.0f s left",
                              elapsed * (1 - fraction) / fraction);
            std::fprintf(stderr, "\r[%.*s%*s] %3d%%%-14s", filled,
                         "########################################", 40 - filled, "", percent, eta);
            std::fflush(stderr);
        }
        return 0;
    }
    void finish() const {
        if (enabled && lastPercent >= 0) std::fprintf(stderr, "\r%*s\r", 62, "");
    }
};

}  // namespace

void RenderOptions::addTo(CLI::App &command) {
    command_ = &command;
    command.add_option("scene", scene, "the SVG scene (- reads it from standard input)")
        ->required();
    command
        .add_option("-o,--output", output,
                    "the lit design (PNG or EXR; tiled: EXR or TIFF; - writes PNG to stdout)")
        ->required();
    command.add_option("--light-map", lightMap,
                       "also write the light alone, to multiply over the design: EXR the linear "
                       "light, ambient + (1 - ambient) E on the canvas and at each raised "
                       "object's top, clamped to 1; PNG the factor an sRGB multiply needs");
    command.add_option("--depth", depth, "PNG bits per channel: 8 or 16 (default 8)");
    command.add_option("--irradiance", irradiance,
                       "also write E(p) as linear float EXR (tiled: or TIFF)");
    command.add_option("--tile", tile,
                       "render tile by tile (N x N, a multiple of 16) into tiled EXR/TIFF; "
                       "automatic beyond 16384 per side or 67 Mpx");
    command.add_option("--region", region, "canvas region X,Y,W,H to render (default: the canvas)");
    command.add_flag("--report", report, "print size, time and peak memory to stderr");
    command.add_option("--quality", quality, "draft|preview|final|reference (default final)")
        ->group("Quality");
    command.add_option("--samples", samples, "samples per pixel (default: per quality)")
        ->group("Quality");
    command.add_option("--seed", seed, "sampling seed (default 0)")->group("Quality");
    command.add_option("--scale", scale,
                       "pixels per canvas unit, i.e. per SVG user unit (default 1)");
    command.add_option("--dpi", dpi,
                       "dots per inch for documents with a physical width/height (mm, cm, in, pt, "
                       "pc, px at 96 per inch; without them a user unit is one CSS pixel); "
                       "instead of --scale");
    command.add_option("--width", width,
                       "output width in pixels, instead of --scale (with --height too: the "
                       "largest size within both, the aspect kept)");
    command.add_option("--height", height,
                       "output height in pixels, instead of --scale (alone: the width follows)");
    command.add_option("--threads", threads, "worker threads (default: one per core)");
    command.add_flag("--light-art", lightArt, "light raised objects at their own height");
    command.add_option("--profile", profiles,
                       "ID=SHAPE: the top of raised element ID, instead of its data-profile: "
                       "flat, 'bevel W', 'round W', dome or 'plane SLOPE ANGLE' (repeatable)");
    folders.addTo(command);
    light.addTo(command);
    light.addSourceTo(command);
}

namespace {

bool isTiledFormat(const std::string &path) {
    const std::string ext = extensionOf(path);
    return ext == ".exr" || ext == ".tif" || ext == ".tiff";
}

double peakRssMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

std::string formatRect(const dlls_rect_d &r) {
    char text[128];
    std::snprintf(text, sizeof text, "%g,%g,%g,%g", r.x, r.y, r.width, r.height);
    return text;
}

// A PNG on standard output: written (atomically, by the plugin) into a private folder, then
// copied out.
void writePngToStdout(const dlls::RenderApi &api, const dlls_image_view &view, uint32_t bits,
                      double dotsPerInch) {
    std::string folder = (std::filesystem::temp_directory_path() / "dlls-demo-XXXXXX").string();
    if (!mkdtemp(folder.data())) throw std::runtime_error("cannot create a temporary folder");
    struct Remove {
        std::string path;
        ~Remove() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    } remove{folder};
    const std::string png = folder + "/out.png";
    api.writeImage(png, view, bits, dotsPerInch);
    const std::vector<char> bytes = readFile(png, size_t(1) << 31);
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout))
        throw std::runtime_error("cannot write the PNG to standard output");
}

// Progress over many tiles: the tile's own fraction mapped into the whole.
struct TiledProgress {
    ProgressBar *bar;
    double done, share;
    static uint32_t DLLS_ABI callback(void *self, double fraction) {
        auto *t = static_cast<TiledProgress *>(self);
        return ProgressBar::callback(t->bar, t->done + t->share * fraction);
    }
};

}  // namespace

int RenderOptions::run(const std::string &pluginPath) const {
    // Everything that can be checked before the render is checked first.
    const bool bySize = !width.empty() || !height.empty();
    if (int(!scale.empty()) + int(!dpi.empty()) + int(bySize) > 1)
        throw std::invalid_argument(
            "--scale, --dpi and --width/--height are alternatives: give one");
    // --scale (pixels per user unit), --dpi or --width/--height, resolved against the
    // document below.
    const bool byDpi = !dpi.empty();
    const std::string &sizeText = byDpi ? dpi : scale, sizeOption = byDpi ? "--dpi" : "--scale";
    const double given = sizeText.empty() ? 1 : parseNumber(sizeText, sizeOption);
    if (!(std::isfinite(given) && given > 0))
        throw std::invalid_argument(sizeOption + " must be a finite number > 0, got '" + sizeText +
                                    "'");
    const double widthGiven = width.empty() ? 0 : double(parseCount(width, "--width", 1 << 20));
    const double heightGiven =
        height.empty() ? 0 : double(parseCount(height, "--height", 1 << 20));
    if ((!width.empty() && widthGiven < 1) || (!height.empty() && heightGiven < 1))
        throw std::invalid_argument("--width and --height must be at least 1 pixel");
    if (scene == "-" && std::find(light.lightFiles.begin(), light.lightFiles.end(), "-") !=
                            light.lightFiles.end())
        throw std::invalid_argument(
            "the scene and --light cannot both read standard input (-)");
    int tileSize = 0;
    if (!tile.empty()) {
        tileSize = int(parseCount(tile, "--tile", 4096));
        if (tileSize < 16 || tileSize % 16 != 0)
            throw std::invalid_argument("--tile must be a multiple of 16 in [16, 4096], got '" +
                                        tile + "'");
    }
    dlls_render_request request{};
    request.struct_size = sizeof request;
    request.quality = qualityFromName(quality);
    if (!samples.empty()) {
        request.samples = uint32_t(parseCount(samples, "--samples", 1 << 20));
        if (request.samples == 0)
            throw std::invalid_argument(
                "--samples must be at least 1 (leave it out for the quality's default)");
    }
    if (!seed.empty()) request.seed = parseCount(seed, "--seed", 9.007199254740992e15);
    if (!threads.empty()) request.threads = uint32_t(parseCount(threads, "--threads", 256));
    request.composite_mode = lightArt ? DLLS_COMPOSITE_LIGHT_ART : DLLS_COMPOSITE_UNDER_ART;
    if (depth != "8" && depth != "16")
        throw std::invalid_argument("--depth must be 8 or 16, got '" + depth + "'");
    const uint32_t bits = depth == "16" ? 16 : 8;

    // (A scene on standard input resolves its relative references in --base-dir, else the
    // current folder, as a file there would.)
    const std::vector<char> svg = readFileOrStdin(scene, size_t(64) << 20);
    const dlls::Plugin plugin(findPlugin(pluginPath));
    const dlls::Instance instance(plugin);
    const dlls::LightApi lightApi(instance);
    const dlls::RenderApi api(instance);
    const std::string baseDir = folders.base(scene);
    // (The override's strings live in `profiles` for the call.)
    std::vector<std::pair<std::string, std::string>> shapes;
    for (const std::string &p : profiles) {
        const size_t eq = p.find('=');
        if (eq == std::string::npos || eq == 0)
            throw std::invalid_argument("--profile needs ID=SHAPE, got '" + p + "'");
        shapes.emplace_back(p.substr(0, eq), p.substr(eq + 1));
    }
    std::vector<dlls_profile_override> overrides;
    for (const auto &[id, shape] : shapes) overrides.push_back({id.c_str(), shape.c_str()});
    const dlls::Scene sceneHandle = api.loadScene(svg.data(), svg.size(), baseDir.c_str(), nullptr,
                                                  0, folders.allowed, overrides);
    const dlls_scene_info info = api.info(sceneHandle);
    const double pxPerUnit = info.px_per_unit > 0 ? info.px_per_unit : 1;
    dlls_rect_d area = info.canvas;
    if (!region.empty()) {
        const auto v = parseList(region, "--region", 4, 4);
        if (!(v[2] > 0 && v[3] > 0))
            throw std::invalid_argument("--region needs a width and height > 0, got '" + region +
                                        "'");
        area = {v[0], v[1], v[2], v[3]};
        const dlls_rect_d &c = info.canvas;
        if (!(area.x < c.x + c.width && area.x + area.width > c.x && area.y < c.y + c.height &&
              area.y + area.height > c.y))
            throw std::invalid_argument("--region " + region + " lies outside the canvas " +
                                        formatRect(c));
    }
    // Pixels per canvas unit: given, from the DPI and the document's physical size, or the
    // largest that fits the size asked for.
    double s = byDpi ? given / 96 * pxPerUnit : given;
    if (bySize) {
        const double sw = widthGiven > 0 ? widthGiven / area.width : INFINITY,
                     sh = heightGiven > 0 ? heightGiven / area.height : INFINITY;
        s = std::min(sw, sh);
    }
    if (!(std::isfinite(s) && s > 0))
        throw std::invalid_argument(byDpi ? "--dpi " + dpi + " gives no usable scale"
                                          : std::string("the size asked for gives no usable scale"));
    const double widthPx = std::ceil(area.width * s - 1e-9);
    const double heightPx = std::ceil(area.height * s - 1e-9);
    // Bounded before anything is allocated or written: a tiled render streams to disk, but its
    // time and file still grow with its pixels.
    constexpr double kMaxSide = 1 << 20, kMaxPixels = double(int64_t(1) << 32);
    if (!(widthPx <= kMaxSide && heightPx <= kMaxSide && widthPx * heightPx <= kMaxPixels)) {
        char size[64];
        std::snprintf(size, sizeof size, "%.6g x %.6g", widthPx, heightPx);
        throw std::invalid_argument(std::string("a ") + size +
                                    " render is too large (at most 1048576 pixels per side and "
                                    "4 Gpx in all, tiled)");
    }
    const bool overBudget = !(widthPx <= DLLS_MAX_RENDER_SIDE && heightPx <= DLLS_MAX_RENDER_SIDE &&
                              widthPx * heightPx <= double(DLLS_MAX_RENDER_PIXELS));
    const bool tiled = tileSize > 0 || overBudget;
    if (tiled && tileSize == 0) tileSize = 1024;
    if (tiled) {
        if (!isTiledFormat(output))
            throw std::invalid_argument("a tiled render writes -o as .exr or .tif (" +
                                        std::string(overBudget
                                                        ? "the render exceeds one call's budget"
                                                        : "--tile was given") +
                                        "), got '" + output + "'");
        if (!irradiance.empty() && !isTiledFormat(irradiance))
            throw std::invalid_argument(
                "a tiled render writes --irradiance as .exr or .tif, got '" + irradiance + "'");
        if (!lightMap.empty())
            throw std::invalid_argument("--light-map is not written by a tiled render");
        if (output == "-") throw std::invalid_argument("a tiled render cannot write to stdout");
    } else {
        if (output != "-" && extensionOf(output) != ".png" && extensionOf(output) != ".exr")
            throw std::invalid_argument(
                "-o must name a .png or .exr file (.tif and .tiff: with --tile), got '" + output +
                "'");
        if (!lightMap.empty() && extensionOf(lightMap) != ".png" && extensionOf(lightMap) != ".exr")
            throw std::invalid_argument("--light-map must name a .png or .exr file, got '" +
                                        lightMap + "'");
        if (!irradiance.empty() && extensionOf(irradiance) != ".exr")
            throw std::invalid_argument("--irradiance must name a .exr file, got '" + irradiance +
                                        "'");
    }

    // The --light files, else the lights stored in the SVG, else the defaults; changed by
    // the light options.
    const SceneLights sceneLights = resolveSceneLights(instance, svg, baseDir, info.canvas, light);
    // Each gel once, however many lights name it (16 lights under one 16 Mpx gel had held 16
    // copies: 3.1 GB).
    std::vector<dlls::Gel> gels;
    std::vector<dlls_gel> gelHandles;
    std::map<std::string, dlls_gel> loaded;
    for (const SceneLight &l : sceneLights.lights) {
        const std::string key = l.fromDocument ? "stored:" + l.storedGel : "file:" + l.gelPath;
        auto it = loaded.find(key);
        if (it == loaded.end()) {
            gels.push_back(loadSceneGel(api, l, svg, baseDir, folders.allowed));
            it = loaded.emplace(key, gels.back().get()).first;
        }
        gelHandles.push_back(it->second);
    }
    const dlls::LightSet lights = renderSetOf(sceneLights, gelHandles);
    // One white light under a grey ambient is what dlls.render/1 renders too (same bits): a
    // plugin older than ABI 1.6 still serves it.
    const bool single = sceneLights.lights.size() == 1 && lights[0].gel_rotation_deg == 0 &&
                        lights[0].color[0] == 1 && lights[0].color[1] == 1 &&
                        lights[0].color[2] == 1 && lights.ambient[1] == lights.ambient[0] &&
                        lights.ambient[2] == lights.ambient[0];
    // The most samples any pixel took and the largest error estimate, over the tiles.
    uint32_t mostSamples = 0;
    double largestError = 0;
    auto renderCall = [&](const dlls_render_request &r) {
        dlls_render_stats stats;
        if (api.hasLightSets() || !single) {
            stats = api.render(sceneHandle, lights, r);
        } else {
            dlls_light_params params = sceneLights.lights[0].params;
            params.ambient = lights.ambient[0];
            stats = api.render(sceneHandle, params, gels[0].get() ? &gels[0] : nullptr, r);
        }
        mostSamples = std::max(mostSamples, stats.samples);
        largestError = std::max(largestError, stats.estimated_error);
        return stats;
    };

    const int w = std::max(1, int(widthPx)), h = std::max(1, int(heightPx));
    request.origin[0] = area.x;
    request.origin[1] = area.y;
    request.scale = s;
    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar;
    // Float composites for EXR files and 16-bit PNGs, sRGB bytes otherwise.
    const uint32_t compositeFormat =
        extensionOf(output) == ".exr" || bits == 16 ? DLLS_PIXEL_RGBA_F32 : DLLS_PIXEL_RGBA8_SRGB;
    // The resolution the files record: pixels per inch of the document's physical size.
    const double dotsPerInch = s / pxPerUnit * 96;
    const int compositeBytes = compositeFormat == DLLS_PIXEL_RGBA_F32 ? 16 : 4;
    int tileCount = 1;
    try {
        if (!tiled) {
            request.window = {0, 0, w, h};
            std::vector<uint8_t> composite(size_t(w) * h * compositeBytes);
            dlls_image_view compositeView{
                composite.data(), int64_t(w) * compositeBytes, w, h, compositeFormat, 0};
            request.composite = &compositeView;
            std::vector<float> irradianceBuffer;
            dlls_image_view irradianceView{};
            if (!irradiance.empty()) {
                irradianceBuffer.resize(size_t(w) * h * 3);
                irradianceView = {
                    irradianceBuffer.data(), int64_t(w) * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
                request.irradiance = &irradianceView;
            }
            request.progress = &ProgressBar::callback;
            request.progress_user = &bar;
            renderCall(request);
            if (!irradiance.empty()) api.writeImage(irradiance, irradianceView, 0, dotsPerInch);
            if (!lightMap.empty()) {
                // The plugin's light map (a second call): EXR the linear light, at most 1; PNG
                // the factor a multiply of the design in sRGB needs.
                const bool exr = extensionOf(lightMap) == ".exr";
                const uint32_t format = exr ? DLLS_PIXEL_RGBA_F32 : DLLS_PIXEL_RGBA8_SRGB;
                const int bytes = exr ? 16 : 4;
                std::vector<uint8_t> map(size_t(w) * h * bytes);
                const dlls_image_view mapView{map.data(), int64_t(w) * bytes, w, h, format, 0};
                dlls_render_request mapRequest = request;
                mapRequest.irradiance = nullptr;
                mapRequest.composite = &mapView;
                mapRequest.composite_mode = DLLS_COMPOSITE_LIGHT_MAP;
                renderCall(mapRequest);
                if (exr)
                    for (size_t k = 0; k < size_t(w) * h * 4; ++k) {
                        float &v = reinterpret_cast<float *>(map.data())[k];
                        v = std::min(v, 1.0f);
                    }
                api.writeImage(lightMap, mapView, exr ? 0 : bits, dotsPerInch);
            }
            if (output == "-")
                writePngToStdout(api, compositeView, bits, dotsPerInch);
            else
                api.writeImage(output, compositeView, extensionOf(output) == ".png" ? bits : 0,
                               dotsPerInch);
        } else {
            // Tile by tile into the streams; nothing appears at the paths unless all succeed.
            dlls::ImageStream out(instance, output, w, h, tileSize, compositeFormat);
            std::unique_ptr<dlls::ImageStream> irr;
            if (!irradiance.empty())
                irr = std::make_unique<dlls::ImageStream>(instance, irradiance, w, h, tileSize,
                                                          DLLS_PIXEL_RGB_F32);
            const int tilesX = (w + tileSize - 1) / tileSize,
                      tilesY = (h + tileSize - 1) / tileSize;
            tileCount = tilesX * tilesY;
            std::vector<uint8_t> composite(size_t(tileSize) * tileSize * compositeBytes);
            std::vector<float> irradianceBuffer(irr ? size_t(tileSize) * tileSize * 3 : 0);
            for (int t = 0; t < tileCount; ++t) {
                const int x0 = (t % tilesX) * tileSize, y0 = (t / tilesX) * tileSize;
                const int tw = std::min(tileSize, w - x0), th = std::min(tileSize, h - y0);
                request.window = {x0, y0, x0 + tw, y0 + th};
                dlls_image_view compositeView{
                    composite.data(), int64_t(tw) * compositeBytes, tw, th, compositeFormat, 0};
                dlls_image_view irradianceView{
                    irradianceBuffer.data(), int64_t(tw) * 12, tw, th, DLLS_PIXEL_RGB_F32, 0};
                request.composite = &compositeView;
                request.irradiance = irr ? &irradianceView : nullptr;
                TiledProgress progress{&bar, double(t) / tileCount, 1.0 / tileCount};
                request.progress = &TiledProgress::callback;
                request.progress_user = &progress;
                renderCall(request);
                out.writeTile(x0, y0, compositeView);
                if (irr) irr->writeTile(x0, y0, irradianceView);
            }
            if (irr) irr->commit();
            out.commit();
        }
    } catch (...) {
        bar.finish();
        throw;
    }
    bar.finish();
    if (report)
        std::fprintf(
            stderr, "dlls-demo: rendered %d x %d (%d tile%s) in %.2f s, peak RSS %.0f MiB\n", w, h,
            tileCount, tileCount == 1 ? "" : "s",
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            peakRssMiB());
    if (report && request.quality == DLLS_QUALITY_REFERENCE)
        std::fprintf(stderr,
                     "dlls-demo: reference: up to %u samples per pixel, largest standard error "
                     "estimate %.3g (irradiance units)\n",
                     mostSamples, largestError);
    return 0;
}

}  // namespace demo
