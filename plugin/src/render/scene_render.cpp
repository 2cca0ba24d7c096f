#include "render/scene_render.h"

#include <algorithm>

#include "composite/composite.h"
#include "core/error.h"
#include "render/sampling/irradiance.h"

namespace dlls {
namespace {

void applyLightMasks(RenderLights &set, const SceneCaches &caches, const RenderInputs &in) {
    const std::vector<SceneObject> &objects = caches.scene().objects();
    const std::vector<SvgRegion> &regions = caches.scene().regions();
    if (objects.empty() && regions.empty()) return;
    for (size_t k = 0; k < set.lights.size(); ++k) {
        SetLight &light = set.lights[k];
        std::vector<bool> casts(objects.size()), unlit(objects.size());
        bool allCast = true, anyUnlit = false;
        for (size_t o = 0; o < objects.size(); ++o) {
            const bool hostShadow = k < set.noShadow.size() && set.noShadow[k][o];
            const bool hostLight = k < set.noLight.size() && set.noLight[k][o];
            casts[o] = objects[o].casts.includes(light.name) && !hostShadow;
            unlit[o] = !objects[o].receives.includes(light.name) || hostLight;
            allCast = allCast && casts[o];
            anyUnlit = anyUnlit || unlit[o];
        }
        if (!allCast && in.occluders) {
            light.occluders = caches.subsetOccluders(in.occluders, casts);
            if (in.coarseOccluders)
                light.coarseOccluders = caches.subsetOccluders(in.coarseOccluders, casts);
        }
        std::vector<bool> unlitRegions(regions.size());
        for (size_t r = 0; r < regions.size(); ++r) {
            unlitRegions[r] = !regions[r].receives.includes(light.name);
            anyUnlit = anyUnlit || unlitRegions[r];
        }
        if (anyUnlit) light.unlit = caches.coverage(in.grid, in.window, unlit, unlitRegions);
        if (std::find(unlit.begin(), unlit.end(), true) != unlit.end())
            light.unlitObjects = std::make_shared<const std::vector<bool>>(unlit);
    }
}

// Each light whose objects are tinted gets their sets per channel, for its hard-shadow passes.
// (A light that no tinted object shadows, its data-casts leaving them out, needs none.)
void attachChannelSets(RenderLights &set, const SceneCaches &caches, const RenderInputs &in) {
    for (SetLight &l : set.lights) {
        const auto &objects = l.occluders ? l.occluders : in.occluders;
        if (!objects->tinted()) continue;
        const auto &coarse = l.occluders ? l.coarseOccluders : in.coarseOccluders;
        for (int c = 0; c < 3; ++c) {
            l.channelOccluders[size_t(c)] = caches.channelOccluders(objects, c);
            if (coarse) l.channelCoarseOccluders[size_t(c)] = caches.channelOccluders(coarse, c);
        }
    }
}

}  // namespace

Light deriveForScene(const LightParams &params, const Scene &scene) {
    const double top = scene.tallestTop();
    const Light light = Light::derive(params, top > 0 ? 1.5 * top : kDefaultGelHeight);
    for (const SceneObject &o : scene.objects())
        if (o.top() >= light.gelHeight)
            throwInvalid("object \"" + o.id + "\" (top " + formatNumber(o.top()) +
                         ") reaches the gel at height " + formatNumber(light.gelHeight) +
                         "; raise gel_height above the tallest object");
    return light;
}

void attachOccluders(RenderInputs &in, const SceneCaches &caches, Quality level, bool progressive,
                     bool litArt, WorkCounters &work) {
    const Scene &scene = caches.scene();
    if (scene.objects().empty()) return;
    // Outlines only where exact segment tests run; draft and preview read the sweeps' binary
    // view.
    const bool exact = level >= Quality::Final || progressive || litArt;
    // The masks' budget follows the whole canvas at this scale, not the window, so that a
    // render split into bands or tiles masks exactly as one call does (a band's smaller budget
    // had coarsened the masks of a print page: off by up to 3/255 at 600 dpi). A window wider
    // than the canvas counts its own pixels.
    const double scale = in.grid.scale;
    const Rect &canvas = scene.canvas();
    const double canvasPixels = std::min(canvas.width * scale * canvas.height * scale, 0x1p60);
    const int64_t pixels =
        std::max(int64_t(in.window.x1 - in.window.x0) * int64_t(in.window.y1 - in.window.y0),
                 int64_t(std::max(canvasPixels, 0.0)));
    in.occluders = caches.occluders(maskScaleFor(scene, scale, pixels), exact, work);
    // Draft and preview work on a coarser grid; reference and final never ask for these.
    if (level <= Quality::Preview || progressive)
        in.coarseOccluders =
            caches.occluders(maskScaleFor(scene, scale / kCoarseFactor, pixels), false, work);
}

void prepareLights(RenderLights &lights, const SceneCaches &caches, const RenderInputs &in) {
    applyLightMasks(lights, caches, in);
    if (in.occluders) attachChannelSets(lights, caches, in);
}

std::vector<float> compositeLitArt(const SceneCaches &caches, const RenderLights &lights,
                                   const RenderInputs &in, Quality level, const float *e,
                                   WorkCounters &work, bool lightMap) {
    const Scene &scene = caches.scene();
    CompositeOptions options;
    options.ambient = lights.ambient;
    options.lightArt = true;
    options.lightMap = lightMap;
    // The art's tops are few pixels: per-pixel samples (at least 4 with blur) are cheap.
    std::vector<IrradianceEstimator> estimators;
    estimators.reserve(lights.lights.size());
    for (const SetLight &l : lights.lights) {
        const bool blur = l.light.hasBlur();
        const int samples =
            std::max(blur ? 4 : 1, defaultSamples(std::min(level, Quality::Final), blur));
        // The light's own objects (its data-casts subset), transmitting per channel.
        const OccluderSet *objects = l.occluders ? l.occluders.get() : in.occluders.get();
        estimators.emplace_back(l.light, l.gel.get(), objects, samples, in.seed);
    }
    // Each light's share of an object's top: its colour, none when the object receives none of
    // it.
    const TopIrradiance tops = [&](const PixelGrid &grid, int64_t i, int64_t j, double height,
                                   size_t object) {
        Rgb sum{0, 0, 0};
        // (The full set holds every object, in scene order.)
        const Relief *relief =
            in.occluders ? in.occluders->occluders()[object].relief.get() : nullptr;
        for (size_t k = 0; k < estimators.size(); ++k) {
            const SetLight &l = lights.lights[k];
            if (l.unlitObjects && (*l.unlitObjects)[object]) continue;
            const Rgb irradiance = relief ? estimators[k].pixelOnRelief(grid, i, j, *relief)
                                          : estimators[k].pixel(grid, i, j, height);
            const RgbFactor &c = l.color;
            if (estimators.size() == 1 && c == RgbFactor{1, 1, 1}) return irradiance;
            for (int q = 0; q < 3; ++q)
                sum[size_t(q)] += float(c[size_t(q)]) * irradiance[size_t(q)];
        }
        return sum;
    };
    const TileWindow &w = in.window;
    std::vector<float> rgba(size_t(w.x1 - w.x0) * (w.y1 - w.y0) * 4);
    compositeWindow(scene, in.grid, w.x0, w.y0, w.x1, w.y1, e, tops, options, rgba.data(),
                    in.threads);
    work.rasterizations += 1 + scene.objects().size();
    return rgba;
}

std::vector<float> compositeDesign(const SceneCaches &caches, const RenderInputs &in,
                                   const float *e, WorkCounters &work) {
    CompositeOptions options;
    options.ambient = {1, 1, 1};  // every light factor 1: the design as drawn
    const TileWindow &w = in.window;
    std::vector<float> rgba(size_t(w.x1 - w.x0) * (w.y1 - w.y0) * 4);
    compositeWindow(caches.scene(), in.grid, w.x0, w.y0, w.x1, w.y1, e, nullptr, options,
                    rgba.data(), in.threads);
    work.rasterizations += 1 + caches.scene().objects().size();
    return rgba;
}

}  // namespace dlls
