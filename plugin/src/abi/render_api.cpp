// render_api.cpp: "dlls.render/1" and "/2", "dlls.progressive/1" and "/2": each call validated,
// converted and rendered by the pipeline (pipeline/scene_pipeline.h).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_set_convert.h"
#include "abi/objects.h"
#include "core/parallel.h"
#include "pipeline/scene_pipeline.h"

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

// The call's request in the pipeline's terms (validated: validateRequest), its buffers checked.
SceneRenderRequest requestOf(const dlls_render_request &r) {
    const int w = r.window.x1 - r.window.x0, h = r.window.y1 - r.window.y0;
    SceneRenderRequest out;
    out.quality = Quality(r.quality);
    out.grid = PixelGrid{{r.origin[0], r.origin[1]}, r.scale};
    out.window = {r.window.x0, r.window.y0, r.window.x1, r.window.y1};
    out.threads = r.threads > 0 ? int(std::min<uint32_t>(r.threads, 256)) : defaultThreadCount();
    out.seed = r.seed;
    out.sampleCap = int(std::min<uint32_t>(r.samples, 1u << 20));
    out.compositeMode = CompositeMode(r.composite_mode);
    if (r.irradiance) {
        checkView(r.irradiance, "request->irradiance", w, h,
                  {DLLS_PIXEL_RGB_F32, DLLS_PIXEL_RGBA_F32});
        out.irradiance = pixelViewOf(*r.irradiance);
    }
    if (r.composite) {
        checkView(r.composite, "request->composite", w, h,
                  {DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});
        out.composite = pixelViewOf(*r.composite);
    }
    if (r.progress)
        out.progress = [progress = r.progress, user = r.progress_user](double f) {
            return progress(user, f) != 0;
        };
    return out;
}

void writeStats(const SceneRenderResult &result, const dlls_render_request &r,
                dlls_render_stats *stats) {
    if (!stats) return;
    const PassReport &report = result.report;
    const WorkCounters &work = result.work;
    dlls_render_stats s{};
    s.struct_size = sizeof s;
    s.samples = uint32_t(result.samples);
    s.pixels = uint64_t(r.window.x1 - r.window.x0) * uint64_t(r.window.y1 - r.window.y0);
    s.gel_height = result.gelHeight;
    s.pass = uint32_t(report.pass);
    s.hard_passes = uint32_t(report.hardPasses);
    s.penumbra_samples = uint32_t(report.penumbraSamples);
    s.converged = report.converged ? DLLS_TRUE : DLLS_FALSE;
    s.estimated_error = report.estimatedError;
    s.work = {work.tilesShaded,    work.tilesSkipped,  work.shadowTiles,    work.hardPasses,
              work.shadowSweeps,   work.shadowRays,    work.penumbraPixels, work.penumbraSamples,
              work.rasterizations, work.gelFilterings, work.blurFilterings};
    writeVersionedOutput(stats, s);
}

// Validates and converts a call, then renders it with `render(caches, lights, request)`.
template <class LightsFor, class Render>
void renderCall(dlls_scene sceneHandle, LightsFor &&lightsFor, const dlls_render_request *request,
                dlls_render_stats *stats, Render &&render) {
    const dlls_scene_t &scene = requireScene(sceneHandle);
    RenderLights lights = lightsFor(*scene.scene);
    const dlls_render_request r = readVersionedInput(request, "request");
    validateRequest(r);
    if (stats) checkVersionedOutput(stats, "stats", offsetof(dlls_render_stats, pass));
    const SceneRenderRequest converted = requestOf(r);
    writeStats(render(scene.caches, std::move(lights), converted), r, stats);
}

// One call: every light at the request's level.
template <class LightsFor>
void renderOnce(dlls_scene sceneHandle, LightsFor &&lightsFor, const dlls_render_request *request,
                dlls_render_stats *stats) {
    renderCall(sceneHandle, lightsFor, request, stats,
               [](const SceneCaches &caches, RenderLights lights, const SceneRenderRequest &r) {
                   return renderScene(caches, std::move(lights), r);
               });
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
    renderCall(sceneHandle, lightsFor, request, stats,
               [&](const SceneCaches &caches, RenderLights lights, const SceneRenderRequest &r) {
                   std::lock_guard lock(acc.mutex);
                   return renderScenePass(acc.lights, caches, std::move(lights), r);
               });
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
