#include "pipeline/scene_pipeline.h"

#include <algorithm>
#include <cstring>

#include "composite/composite.h"
#include "core/error.h"
#include "core/uninitialized.h"
#include "image/color.h"

namespace dlls {
namespace {

// Everything a render needs, with the scene's caches looked up.
struct Prepared {
    RenderLights lights;
    RenderInputs inputs;  // every light's (the light and gel are each SetLight's)
    int width = 0, height = 0;
    WorkCounters work;
    // Where E is rendered: straight into the host's RGB float buffer when it has one (no copy),
    // else into `scratch` (every pixel is written: not zero-filled first).
    UninitializedVector<float> scratch;
    float *target = nullptr;
    int64_t targetRowFloats = 0;
    bool direct = false;
};

Prepared prepare(const SceneCaches &caches, RenderLights lights, const SceneRenderRequest &r,
                 bool progressive) {
    Prepared p;
    p.lights = std::move(lights);
    p.width = r.window.x1 - r.window.x0;
    p.height = r.window.y1 - r.window.y0;
    RenderInputs &in = p.inputs;
    in.grid = r.grid;
    in.window = r.window;
    attachOccluders(in, caches, r.quality, progressive, r.compositeMode != CompositeMode::UnderArt,
                    p.work);
    prepareLights(p.lights, caches, in);
    in.threads = r.threads;
    in.seed = r.seed;
    in.sampleCap = r.sampleCap;
    const std::optional<PixelView> &v = r.irradiance;
    p.direct = v && v->format == PixelFormat::RgbF32 && v->rowBytes > 0 && v->rowBytes % 4 == 0 &&
               r.compositeMode == CompositeMode::UnderArt;
    if (p.direct) {
        p.target = static_cast<float *>(v->pixels);
        p.targetRowFloats = v->rowBytes / 4;
    } else {
        p.scratch.resize(size_t(p.width) * p.height * 3);
        p.target = p.scratch.data();
        p.targetRowFloats = int64_t(p.width) * 3;
    }
    return p;
}

// Writes E and the composite into the host's buffers.
SceneRenderResult deliver(Prepared &p, const SceneCaches &caches, const SceneRenderRequest &r,
                          const PassReport &report, int samples) {
    const int w = p.width, h = p.height, x0 = r.window.x0, y0 = r.window.y0;
    WorkCounters work = p.work;
    if (r.irradiance && !p.direct) {
        const PixelView &v = *r.irradiance;
        for (int j = 0; j < h; ++j) {
            auto *row = reinterpret_cast<float *>(v.row(j));
            const float *src = p.target + int64_t(j) * p.targetRowFloats;
            if (v.format == PixelFormat::RgbF32) {
                std::memcpy(row, src, size_t(w) * 12);
            } else {
                for (int i = 0; i < w; ++i) {
                    std::memcpy(row + i * 4, src + i * 3, 12);
                    row[i * 4 + 3] = 1;
                }
            }
        }
    }
    // The composite's share of the progress (0.8 to 1) in steps: the art, then compositing.
    auto reportProgress = [&](double fraction) {
        if (r.progress && r.progress(fraction))
            throw Error(ErrorCode::Cancelled, "the render was cancelled");
    };
    if (r.composite) {
        const PixelView &view = *r.composite;
        const bool srgb8 = view.format == PixelFormat::Rgba8Srgb;
        // One row of linear RGBA into the host's view, in its format.
        auto storeRow = [&](int j, const float *px) {
            uint8_t *row = view.row(j);
            if (!srgb8) {
                std::memcpy(row, px, size_t(w) * 16);
                return;
            }
            for (int i = 0; i < w; ++i) {
                for (int c = 0; c < 3; ++c) row[i * 4 + c] = linearToSrgb8(px[i * 4 + c]);
                row[i * 4 + 3] = 255;
            }
        };
        const bool lightMap = r.compositeMode == CompositeMode::LightMap ||
                              r.compositeMode == CompositeMode::Brighten;
        if (lightMap && srgb8) {
            // For a multiply in sRGB (SVG's): per channel sRGB(lit design) / sRGB(design), the
            // factor that turns the design as drawn into the lit one (a linear light map,
            // sRGB-encoded, would be up to 4/255 light in mid shadows). Under black art any
            // factor does: 1. Above 1 it is the brightening map's, for a color-dodge:
            // d / (1 - b) = l for b = 1 - d / l.
            const bool brighten = r.compositeMode == CompositeMode::Brighten;
            const std::vector<float> lit =
                compositeLitArt(caches, p.lights, p.inputs, r.quality, p.target, work);
            const std::vector<float> design = compositeDesign(caches, p.inputs, p.target, work);
            reportProgress(0.97);
            for (int j = 0; j < h; ++j) {
                uint8_t *row = view.row(j);
                for (int i = 0; i < w; ++i) {
                    const size_t k = (size_t(j) * w + i) * 4;
                    for (int c = 0; c < 3; ++c) {
                        const float drawn = linearToSrgb(design[k + c]);
                        const float wanted = linearToSrgb(lit[k + c]);
                        const float factor = brighten
                                                 ? (wanted > drawn ? 1 - drawn / wanted : 0.0f)
                                                 : (drawn > 0.5f / 255 ? wanted / drawn : 1.0f);
                        row[i * 4 + c] = uint8_t(std::clamp(factor, 0.0f, 1.0f) * 255 + 0.5f);
                    }
                    row[i * 4 + 3] = 255;
                }
            }
        } else if (r.compositeMode != CompositeMode::UnderArt) {
            const std::vector<float> rgba =
                compositeLitArt(caches, p.lights, p.inputs, r.quality, p.target, work, lightMap);
            reportProgress(0.97);
            for (int j = 0; j < h; ++j) storeRow(j, &rgba[size_t(j) * w * 4]);
        } else {
            // Composited a row at a time straight into the host's view (no full-size float
            // image in between).
            const auto layers = caches.artLayers(p.inputs.grid, x0, y0, x0 + w, y0 + h, work);
            reportProgress(0.9);
            compositeUnderArt(*layers, p.target, p.targetRowFloats, p.lights.ambient, storeRow,
                              p.inputs.threads);
            reportProgress(0.97);
        }
    }
    // A non-zero answer to the last report cancels too (the buffers are then unspecified).
    reportProgress(1.0);
    SceneRenderResult result;
    result.report = report;
    result.work = work;
    result.samples = samples;
    result.gelHeight = p.lights.lights.empty() ? 0 : p.lights.lights[0].light.gelHeight;
    return result;
}

}  // namespace

SceneRenderResult renderScene(const SceneCaches &caches, RenderLights lights,
                              const SceneRenderRequest &r) {
    Prepared p = prepare(caches, std::move(lights), r, false);
    const double share = r.composite ? 0.8 : 1.0;
    p.inputs.oneShot = true;  // nothing is kept for a later call
    p.inputs.progress = [&](double f) { return r.progress && r.progress(f * share); };
    PassReport report =
        renderLightSet(p.inputs, p.lights.lights, r.quality, p.target, p.targetRowFloats, p.work);
    report.converged = true;
    const int samples =
        r.quality == Quality::Reference ? report.pixelSamples : report.penumbraSamples;
    return deliver(p, caches, r, report, samples);
}

SceneRenderResult renderScenePass(LightSetAccumulator &accumulator, const SceneCaches &caches,
                                  RenderLights lights, const SceneRenderRequest &r) {
    Prepared p = prepare(caches, std::move(lights), r, true);
    const PassReport report = accumulator.renderPass(p.inputs, p.lights.lights, r.quality, p.target,
                                                     p.targetRowFloats, p.work);
    return deliver(p, caches, r, report, report.penumbraSamples);
}

}  // namespace dlls
