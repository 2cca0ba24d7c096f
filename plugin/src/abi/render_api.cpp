// render_api.cpp: "dlls.render/1".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_set_convert.h"
#include "abi/objects.h"
#include "composite/composite.h"
#include "core/parallel.h"
#include "core/uninitialized.h"
#include "image/color.h"
#include "render/quality.h"
#include "render/scene_render.h"

namespace dlls::abi {
namespace {

void validateRequest(const dlls_render_request &r) {
    if (r.quality > DLLS_QUALITY_REFERENCE)
        throwInvalid("quality must be 0..3, got " + std::to_string(r.quality));
    if (!(std::isfinite(r.scale) && r.scale > 0))
        throwInvalid("scale must be a finite number > 0, got " + formatNumber(r.scale));
    if (!std::isfinite(r.origin[0]) || !std::isfinite(r.origin[1]))
        throwInvalid("origin must be finite");
    const int64_t w = int64_t(r.window.x1) - r.window.x0, h = int64_t(r.window.y1) - r.window.y0;
    if (w <= 0 || h <= 0)
        throwInvalid("the render window is empty (" + std::to_string(w) + " x " +
                     std::to_string(h) + ")");
    if (w > DLLS_MAX_RENDER_SIDE || h > DLLS_MAX_RENDER_SIDE ||
        w * h > int64_t(DLLS_MAX_RENDER_PIXELS))
        throw Error(ErrorCode::Limit,
                    "a " + std::to_string(w) + " x " + std::to_string(h) +
                        " window exceeds the pixel budget (16384 per side, 67 Mpx per call)");
    if (r.composite_mode > DLLS_COMPOSITE_LIGHT_BRIGHTEN)
        throwInvalid("composite_mode must be 0, 1, 2 or 3, got " +
                     std::to_string(r.composite_mode));
    if (r.composite_mode >= DLLS_COMPOSITE_LIGHT_MAP && !r.composite)
        throwInvalid("composite_mode " + std::to_string(r.composite_mode) +
                     " (a light map) writes the composite buffer: give one");
    if (r.composite_mode == DLLS_COMPOSITE_LIGHT_BRIGHTEN &&
        r.composite->format != DLLS_PIXEL_RGBA8_SRGB)
        throwInvalid("composite_mode 3 (the brightening map) is written as RGBA8_SRGB only");
    if (r.reserved != 0) throwInvalid("reserved must be 0");
    if (!r.irradiance && !r.composite)
        throwInvalid("the request has no output buffer (irradiance or composite)");
}

// Everything a render needs, validated, with the scene's caches looked up.
struct Prepared {
    const Scene *scene = nullptr;
    dlls_render_request request{};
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

// lightsFor converts the call's lights once the scene is known.
template <class LightsFor>
Prepared prepare(dlls_scene sceneHandle, LightsFor &&lightsFor, const dlls_render_request *request,
                 dlls_render_stats *stats, bool progressive) {
    Prepared p;
    const dlls_scene_t &sceneObject = requireScene(sceneHandle);
    p.scene = sceneObject.scene.get();
    p.lights = lightsFor(*p.scene);
    const dlls_render_request r = readVersionedInput(request, "request");
    validateRequest(r);
    if (stats) checkVersionedOutput(stats, "stats", offsetof(dlls_render_stats, pass));
    p.request = r;
    p.width = r.window.x1 - r.window.x0;
    p.height = r.window.y1 - r.window.y0;
    if (r.irradiance)
        checkView(r.irradiance, "request->irradiance", p.width, p.height,
                  {DLLS_PIXEL_RGB_F32, DLLS_PIXEL_RGBA_F32});
    if (r.composite)
        checkView(r.composite, "request->composite", p.width, p.height,
                  {DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});

    RenderInputs &in = p.inputs;
    in.grid = PixelGrid{{r.origin[0], r.origin[1]}, r.scale};
    in.window = {r.window.x0, r.window.y0, r.window.x1, r.window.y1};
    attachOccluders(in, sceneObject.caches, Quality(r.quality), progressive,
                    r.composite_mode != DLLS_COMPOSITE_UNDER_ART, p.work);
    prepareLights(p.lights, sceneObject.caches, in);
    in.threads = r.threads > 0 ? int(std::min<uint32_t>(r.threads, 256)) : defaultThreadCount();
    in.seed = r.seed;
    in.sampleCap = int(std::min<uint32_t>(r.samples, 1u << 20));
    const dlls_image_view *v = r.irradiance;
    p.direct = v && v->format == DLLS_PIXEL_RGB_F32 && v->row_bytes > 0 && v->row_bytes % 4 == 0 &&
               r.composite_mode == DLLS_COMPOSITE_UNDER_ART;
    if (p.direct) {
        p.target = static_cast<float *>(v->pixels);
        p.targetRowFloats = v->row_bytes / 4;
    } else {
        p.scratch.resize(size_t(p.width) * p.height * 3);
        p.target = p.scratch.data();
        p.targetRowFloats = int64_t(p.width) * 3;
    }
    return p;
}

// Writes E and the composite into the host's buffers and fills stats.
void deliver(const Prepared &p, const dlls_scene_t &sceneObject, const PassReport &report,
             int samples, dlls_render_stats *stats) {
    const dlls_render_request &r = p.request;
    const int w = p.width, h = p.height, x0 = r.window.x0, y0 = r.window.y0;
    WorkCounters work = p.work;
    if (r.irradiance && !p.direct) {
        const dlls_image_view &v = *r.irradiance;
        for (int j = 0; j < h; ++j) {
            auto *row = reinterpret_cast<float *>(static_cast<uint8_t *>(v.pixels) +
                                                  int64_t(j) * v.row_bytes);
            const float *src = p.target + int64_t(j) * p.targetRowFloats;
            if (v.format == DLLS_PIXEL_RGB_F32) {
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
        if (r.progress && r.progress(r.progress_user, fraction) != 0)
            throw Error(ErrorCode::Cancelled, "the render was cancelled");
    };
    if (r.composite) {
        const dlls_image_view &view = *r.composite;
        const bool srgb8 = view.format == DLLS_PIXEL_RGBA8_SRGB;
        // One row of linear RGBA into the host's view, in its format.
        auto storeRow = [&](int j, const float *px) {
            uint8_t *row = static_cast<uint8_t *>(view.pixels) + int64_t(j) * view.row_bytes;
            if (!srgb8) {
                std::memcpy(row, px, size_t(w) * 16);
                return;
            }
            for (int i = 0; i < w; ++i) {
                for (int c = 0; c < 3; ++c) row[i * 4 + c] = linearToSrgb8(px[i * 4 + c]);
                row[i * 4 + 3] = 255;
            }
        };
        if (r.composite_mode >= DLLS_COMPOSITE_LIGHT_MAP && srgb8) {
            // For a multiply in sRGB (SVG's): per channel sRGB(lit design) / sRGB(design), the
            // factor that turns the design as drawn into the lit one (a linear light map,
            // sRGB-encoded, would be up to 4/255 light in mid shadows). Under black art any
            // factor does: 1. Above 1 it is the brightening map's, for a color-dodge:
            // d / (1 - b) = l for b = 1 - d / l.
            const bool brighten = r.composite_mode == DLLS_COMPOSITE_LIGHT_BRIGHTEN;
            const std::vector<float> lit = compositeLitArt(
                sceneObject.caches, p.lights, p.inputs, Quality(r.quality), p.target, work);
            const std::vector<float> design =
                compositeDesign(sceneObject.caches, p.inputs, p.target, work);
            reportProgress(0.97);
            for (int j = 0; j < h; ++j) {
                uint8_t *row = static_cast<uint8_t *>(view.pixels) + int64_t(j) * view.row_bytes;
                for (int i = 0; i < w; ++i) {
                    const size_t k = (size_t(j) * w + i) * 4;
                    for (int c = 0; c < 3; ++c) {
                        const float drawn = linearToSrgb(design[k + c]);
                        const float wanted = linearToSrgb(lit[k + c]);
                        const float factor =
                            brighten ? (wanted > drawn ? 1 - drawn / wanted : 0.0f)
                                     : (drawn > 0.5f / 255 ? wanted / drawn : 1.0f);
                        row[i * 4 + c] = uint8_t(std::clamp(factor, 0.0f, 1.0f) * 255 + 0.5f);
                    }
                    row[i * 4 + 3] = 255;
                }
            }
        } else if (r.composite_mode != DLLS_COMPOSITE_UNDER_ART) {
            const std::vector<float> rgba =
                compositeLitArt(sceneObject.caches, p.lights, p.inputs, Quality(r.quality),
                                p.target, work, r.composite_mode == DLLS_COMPOSITE_LIGHT_MAP);
            reportProgress(0.97);
            for (int j = 0; j < h; ++j) storeRow(j, &rgba[size_t(j) * w * 4]);
        } else {
            // Composited a row at a time straight into the host's view (no full-size float
            // image in between).
            const auto layers =
                sceneObject.caches.artLayers(p.inputs.grid, x0, y0, x0 + w, y0 + h, work);
            reportProgress(0.9);
            compositeUnderArt(*layers, p.target, p.targetRowFloats, p.lights.ambient, storeRow,
                              p.inputs.threads);
            reportProgress(0.97);
        }
    }
    // A non-zero answer to the last report cancels too (the buffers are then unspecified).
    reportProgress(1.0);
    if (stats) {
        dlls_render_stats s{};
        s.struct_size = sizeof s;
        s.samples = uint32_t(samples);
        s.pixels = uint64_t(w) * h;
        s.gel_height = p.lights.lights.empty() ? 0 : p.lights.lights[0].light.gelHeight;
        s.pass = uint32_t(report.pass);
        s.hard_passes = uint32_t(report.hardPasses);
        s.penumbra_samples = uint32_t(report.penumbraSamples);
        s.converged = report.converged ? DLLS_TRUE : DLLS_FALSE;
        s.estimated_error = report.estimatedError;
        s.work = {work.tilesShaded,    work.tilesSkipped,    work.shadowTiles,
                  work.hardPasses,     work.shadowSweeps,    work.shadowRays,
                  work.penumbraPixels, work.penumbraSamples, work.rasterizations,
                  work.gelFilterings,  work.blurFilterings};
        writeVersionedOutput(stats, s);
    }
}

// One call: every light at the request's level.
template <class LightsFor>
void renderOnce(dlls_scene sceneHandle, LightsFor &&lightsFor, const dlls_render_request *request,
                dlls_render_stats *stats) {
    Prepared p = prepare(sceneHandle, lightsFor, request, stats, false);
    const dlls_render_request &r = p.request;
    const double share = r.composite ? 0.8 : 1.0;
    p.inputs.oneShot = true;  // nothing is kept for a later call
    p.inputs.progress = [&](double f) {
        return r.progress && r.progress(r.progress_user, f * share) != 0;
    };
    PassReport report = renderLightSet(p.inputs, p.lights.lights, Quality(r.quality), p.target,
                                       p.targetRowFloats, p.work);
    report.converged = true;
    const int samples =
        r.quality == DLLS_QUALITY_REFERENCE ? report.pixelSamples : report.penumbraSamples;
    deliver(p, requireScene(sceneHandle), report, samples, stats);
}

dlls_result DLLS_ABI render(dlls_instance inst, dlls_scene sceneHandle,
                            const dlls_light_params *lightParams, dlls_gel gelHandle,
                            const dlls_render_request *request, dlls_render_stats *stats) {
    return guarded(inst, [&](dlls_instance_t &) {
        renderOnce(
            sceneHandle,
            [&](const Scene &scene) { return renderLightsFromV1(lightParams, gelHandle, scene); },
            request, stats);
    });
}

dlls_result DLLS_ABI renderSet(dlls_instance inst, dlls_scene sceneHandle,
                               const dlls_light_set *lights, const dlls_render_request *request,
                               dlls_render_stats *stats) {
    return guarded(inst, [&](dlls_instance_t &) {
        renderOnce(
            sceneHandle, [&](const Scene &scene) { return renderLightsFromSet(lights, scene); },
            request, stats);
    });
}

dlls_accumulator_t &requireAccumulator(dlls_accumulator handle) {
    dlls_accumulator_t *a = liveObject(handle, HandleKind::Accumulator);
    if (!a)
        throw Error(ErrorCode::InvalidHandle,
                    handle ? "the accumulator handle is not valid (destroyed or foreign)"
                           : "the accumulator handle is NULL");
    return *a;
}

dlls_result DLLS_ABI accumulatorCreate(dlls_instance inst, dlls_accumulator *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(out, "out");
        auto a = std::make_unique<dlls_accumulator_t>();
        registerHandle(a.get(), HandleKind::Accumulator);
        *out = a.release();
    });
}

void DLLS_ABI accumulatorDestroy(dlls_accumulator handle) {
    destroyHandle(handle, HandleKind::Accumulator);
}

template <class LightsFor>
void renderAccumulated(dlls_accumulator accumulator, dlls_scene sceneHandle, LightsFor &&lightsFor,
                       const dlls_render_request *request, dlls_render_stats *stats) {
    dlls_accumulator_t &acc = requireAccumulator(accumulator);
    Prepared p = prepare(sceneHandle, lightsFor, request, stats, true);
    const uint32_t q = p.request.quality;
    std::lock_guard lock(acc.mutex);
    const PassReport report = acc.lights.renderPass(p.inputs, p.lights.lights, Quality(q), p.target,
                                                    p.targetRowFloats, p.work);
    deliver(p, requireScene(sceneHandle), report, report.penumbraSamples, stats);
}

dlls_result DLLS_ABI renderPass(dlls_instance inst, dlls_accumulator accumulator,
                                dlls_scene sceneHandle, const dlls_light_params *lightParams,
                                dlls_gel gelHandle, const dlls_render_request *request,
                                dlls_render_stats *stats) {
    return guarded(inst, [&](dlls_instance_t &) {
        renderAccumulated(
            accumulator, sceneHandle,
            [&](const Scene &scene) { return renderLightsFromV1(lightParams, gelHandle, scene); },
            request, stats);
    });
}

dlls_result DLLS_ABI renderPassSet(dlls_instance inst, dlls_accumulator accumulator,
                                   dlls_scene sceneHandle, const dlls_light_set *lights,
                                   const dlls_render_request *request, dlls_render_stats *stats) {
    return guarded(inst, [&](dlls_instance_t &) {
        renderAccumulated(
            accumulator, sceneHandle,
            [&](const Scene &scene) { return renderLightsFromSet(lights, scene); }, request, stats);
    });
}

}  // namespace

const dlls_render_v1 &renderInterfaceV1() {
    static const dlls_render_v1 table = {render};
    return table;
}

const dlls_progressive_v1 &progressiveInterfaceV1() {
    static const dlls_progressive_v1 table = {accumulatorCreate, accumulatorDestroy, renderPass};
    return table;
}

const dlls_render_v2 &renderInterfaceV2() {
    static const dlls_render_v2 table = {renderSet};
    return table;
}

const dlls_progressive_v2 &progressiveInterfaceV2() {
    static const dlls_progressive_v2 table = {accumulatorCreate, accumulatorDestroy, renderPassSet};
    return table;
}

}  // namespace dlls::abi
