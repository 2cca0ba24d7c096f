// render_api.cpp: "dlls.render/1".
#include <cmath>
#include <cstring>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_convert.h"
#include "abi/objects.h"
#include "composite/composite.h"
#include "core/parallel.h"
#include "image/color.h"
#include "render/irradiance.h"
#include "render/quality.h"

namespace dlls::abi {
namespace {

Light deriveForScene(const dlls_light_params *params, const Scene &scene) {
    const double top = scene.tallestTop();
    const Light light = Light::derive(lightParamsFromC(readVersionedInput(params, "light")),
                                      top > 0 ? 1.5 * top : kDefaultGelHeight);
    for (const SceneObject &o : scene.objects())
        if (o.top() >= light.gelHeight)
            throwInvalid("object \"" + o.id + "\" (top " + formatNumber(o.top()) +
                         ") reaches the gel at height " + formatNumber(light.gelHeight) +
                         "; raise gel_height above the tallest object");
    return light;
}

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
    if (r.composite_mode > DLLS_COMPOSITE_LIGHT_ART)
        throwInvalid("composite_mode must be 0 or 1, got " + std::to_string(r.composite_mode));
    if (r.reserved != 0) throwInvalid("reserved must be 0");
    if (!r.irradiance && !r.composite)
        throwInvalid("the request has no output buffer (irradiance or composite)");
}

template <class Write>
void writeView(const dlls_image_view &view, Write &&writePixel) {
    for (int j = 0; j < view.height; ++j) {
        auto *row = static_cast<uint8_t *>(view.pixels) + int64_t(j) * view.row_bytes;
        for (int i = 0; i < view.width; ++i) writePixel(row, i, j);
    }
}

dlls_result DLLS_ABI render(dlls_instance inst, dlls_scene sceneHandle,
                            const dlls_light_params *lightParams, dlls_gel gelHandle,
                            const dlls_render_request *request, dlls_render_stats *stats) {
    return guarded(inst, [&](dlls_instance_t &) {
        const dlls_scene_t &sceneObject = requireScene(sceneHandle);
        const Scene &scene = *sceneObject.scene;
        const dlls_gel_t *gel = optionalGel(gelHandle);
        const dlls_render_request r = readVersionedInput(request, "request");
        validateRequest(r);
        if (stats) checkVersionedOutput(stats, "stats");
        const int x0 = r.window.x0, y0 = r.window.y0, x1 = r.window.x1, y1 = r.window.y1;
        const int w = x1 - x0, h = y1 - y0;
        if (r.irradiance) checkView(r.irradiance, "request->irradiance", w, h, {DLLS_PIXEL_RGB_F32, DLLS_PIXEL_RGBA_F32});
        if (r.composite) checkView(r.composite, "request->composite", w, h, {DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});

        const Light light = deriveForScene(lightParams, scene);
        const PixelGrid grid{{r.origin[0], r.origin[1]}, r.scale};
        std::shared_ptr<const OccluderSet> occluders;
        if (!scene.objects().empty()) occluders = sceneObject.occluders(maskScaleFor(scene, r.scale));
        const int samples = r.samples > 0 ? int(std::min<uint32_t>(r.samples, 1u << 20))
                                          : defaultSamples(Quality(r.quality), light.hasBlur());
        const IrradianceEstimator estimator(light, gel ? gel->gel.get() : nullptr,
                                            occluders.get(), samples, r.seed);
        const int threads = r.threads > 0 ? int(std::min<uint32_t>(r.threads, 256)) : defaultThreadCount();

        const double irradianceShare = r.composite ? 0.8 : 1.0;
        auto progress = [&](double f) {
            return r.progress && r.progress(r.progress_user, f * irradianceShare) != 0;
        };
        std::vector<float> irradiance(size_t(w) * h * 3);
        if (!renderIrradiance(estimator, grid, x0, y0, x1, y1, irradiance.data(), int64_t(w) * 3, 3,
                              threads, progress))
            throw Error(ErrorCode::Cancelled, "the render was cancelled");

        if (r.irradiance) {
            const int channels = r.irradiance->format == DLLS_PIXEL_RGBA_F32 ? 4 : 3;
            writeView(*r.irradiance, [&](uint8_t *row, int i, int j) {
                float px[4] = {0, 0, 0, 1};
                std::memcpy(px, &irradiance[(size_t(j) * w + i) * 3], 12);
                std::memcpy(row + i * channels * 4, px, size_t(channels) * 4);
            });
        }
        if (r.composite) {
            CompositeOptions options;
            options.ambient = light.params.ambient;
            options.lightArt = r.composite_mode == DLLS_COMPOSITE_LIGHT_ART;
            std::vector<float> rgba(size_t(w) * h * 4);
            compositeWindow(scene, grid, x0, y0, x1, y1, irradiance.data(), estimator, options,
                            rgba.data(), threads);
            const bool srgb8 = r.composite->format == DLLS_PIXEL_RGBA8_SRGB;
            writeView(*r.composite, [&](uint8_t *row, int i, int j) {
                const float *px = &rgba[(size_t(j) * w + i) * 4];
                if (srgb8) {
                    uint8_t *dst = row + i * 4;
                    for (int c = 0; c < 3; ++c) dst[c] = linearToSrgb8(px[c]);
                    dst[3] = 255;
                } else {
                    std::memcpy(row + i * 16, px, 16);
                }
            });
            if (r.progress) r.progress(r.progress_user, 1.0);
        }
        if (stats) {
            dlls_render_stats s{};
            s.struct_size = sizeof s;
            s.samples = uint32_t(samples);
            s.pixels = uint64_t(w) * h;
            s.gel_height = light.gelHeight;
            writeVersionedOutput(stats, s);
        }
    });
}

}  // namespace

const dlls_render_v1 &renderInterfaceV1() {
    static const dlls_render_v1 table = {render};
    return table;
}

}  // namespace dlls::abi
