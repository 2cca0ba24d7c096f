// scene_api.cpp: "dlls.scene/1" and "dlls.gel/1".
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "abi/profile_convert.h"
#include "core/printable.h"
#include "image/color.h"
#include "light/light_params.h"
#include "svg/svg_safety.h"

namespace dlls::abi {

static_assert(DLLS_MAX_SCENE_BYTES == kMaxSvgBytes);

dlls_scene_t &requireScene(dlls_scene handle) {
    dlls_scene_t *scene = liveObject(handle, HandleKind::Scene);
    if (!scene)
        throw Error(ErrorCode::InvalidHandle,
                    handle ? "the scene handle is not valid (destroyed or foreign)"
                           : "the scene handle is NULL");
    return *scene;
}

dlls_gel_t *optionalGel(dlls_gel handle) {
    if (!handle) return nullptr;
    dlls_gel_t *gel = liveObject(handle, HandleKind::Gel);
    if (!gel)
        throw Error(ErrorCode::InvalidHandle, "the gel handle is not valid (destroyed or foreign)");
    return gel;
}

int bytesPerPixel(uint32_t format) {
    switch (format) {
        case DLLS_PIXEL_RGB_F32:
            return 12;
        case DLLS_PIXEL_RGBA_F32:
            return 16;
        case DLLS_PIXEL_RGBA8_SRGB:
            return 4;
        default:
            return 0;
    }
}

void checkView(const dlls_image_view *view, const char *name, int width, int height,
               std::initializer_list<uint32_t> formats) {
    requirePointer(view, name);
    requirePointer(view->pixels, (std::string(name) + "->pixels").c_str());
    requireReserved(view->reserved, (std::string(name) + "->reserved").c_str());
    if (std::find(formats.begin(), formats.end(), view->format) == formats.end())
        throw Error(ErrorCode::Unsupported, std::string(name) + ": pixel format " +
                                                std::to_string(view->format) +
                                                " is not accepted here");
    if (view->width != width || view->height != height)
        throw Error(ErrorCode::InvalidArgument,
                    std::string(name) + " is " + std::to_string(view->width) + " x " +
                        std::to_string(view->height) + ", expected " + std::to_string(width) +
                        " x " + std::to_string(height));
    const int64_t rowBytes = view->row_bytes < 0 ? -view->row_bytes : view->row_bytes;
    if (rowBytes < int64_t(width) * bytesPerPixel(view->format))
        throw Error(ErrorCode::InvalidArgument, std::string(name) + ": row_bytes " +
                                                    std::to_string(view->row_bytes) +
                                                    " is smaller than a row");
}

PixelFormat pixelFormatOf(uint32_t format) {
    return format == DLLS_PIXEL_RGB_F32    ? PixelFormat::RgbF32
           : format == DLLS_PIXEL_RGBA_F32 ? PixelFormat::RgbaF32
                                           : PixelFormat::Rgba8Srgb;
}

PixelView pixelViewOf(const dlls_image_view &view) {
    return {view.pixels, view.row_bytes, view.width, view.height, pixelFormatOf(view.format)};
}

namespace {

dlls_result DLLS_ABI sceneCreate(dlls_instance inst, const dlls_scene_desc *desc, dlls_scene *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(out, "out");
        const dlls_scene_desc d =
            readVersionedInput(desc, "desc", offsetof(dlls_scene_desc, allowed_dirs));
        requirePointer(d.svg_data, "desc->svg_data");
        requireReserved(d.reserved, "desc->reserved");
        Confinement files{d.base_dir ? d.base_dir : "", {}};
        if (d.allowed_count > 0) requirePointer(d.allowed_dirs, "desc->allowed_dirs");
        for (uint32_t k = 0; k < d.allowed_count; ++k) {
            requirePointer(d.allowed_dirs[k], "desc->allowed_dirs[k]");
            files.extraRoots.emplace_back(d.allowed_dirs[k]);
        }
        if (d.override_count > 0) requirePointer(d.overrides, "desc->overrides");
        std::vector<HeightOverride> overrides;
        for (uint32_t i = 0; i < d.override_count; ++i) {
            requirePointer(d.overrides[i].id, "desc->overrides[i].id");
            overrides.push_back(
                {d.overrides[i].id, d.overrides[i].height, d.overrides[i].elevation});
        }
        requireReserved(d.reserved2, "desc->reserved2");
        const std::vector<ProfileOverride> profiles =
            profilesFromC(d.profiles, d.profile_count, "desc->profiles");
        auto scene = std::make_unique<dlls_scene_t>(
            Scene::load({d.svg_data, size_t(d.svg_size)}, files, overrides, profiles));
        registerHandle(scene.get(), HandleKind::Scene);
        *out = scene.release();
    });
}

void DLLS_ABI sceneDestroy(dlls_scene handle) {
    destroyHandle(handle, HandleKind::Scene);
}

dlls_result DLLS_ABI sceneGetInfo(dlls_instance inst, dlls_scene handle, dlls_scene_info *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        const Scene &scene = *requireScene(handle).scene;
        checkVersionedOutput(out, "out", offsetof(dlls_scene_info, px_per_unit));
        dlls_scene_info info{};
        info.struct_size = sizeof info;
        info.object_count = uint32_t(scene.objects().size());
        info.canvas = {scene.canvas().x, scene.canvas().y, scene.canvas().width,
                       scene.canvas().height};
        info.tallest_top = scene.tallestTop();
        info.auto_gel_height = info.tallest_top > 0 ? 1.5 * info.tallest_top : kDefaultGelHeight;
        info.px_per_unit = scene.pxPerUnit();
        writeVersionedOutput(out, info);
    });
}

dlls_result DLLS_ABI sceneGetObject(dlls_instance inst, dlls_scene handle, uint32_t index,
                                    dlls_object_info *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        const Scene &scene = *requireScene(handle).scene;
        checkVersionedOutput(out, "out", offsetof(dlls_object_info, top));
        if (index >= scene.objects().size())
            throwInvalid("object index " + std::to_string(index) + " is out of range (" +
                         std::to_string(scene.objects().size()) + " objects)");
        const SceneObject &o = scene.objects()[index];
        dlls_object_info info{};
        info.struct_size = sizeof info;
        // (Cut at a character's boundary: a host decoding it as UTF-8 gets whole characters.)
        std::memcpy(info.id, o.id.data(), utf8Prefix(o.id, DLLS_ID_CAPACITY - 1));
        info.height = o.height;
        info.elevation = o.elevation;
        info.opacity = o.opacity;
        info.bounds = {o.bounds.x, o.bounds.y, o.bounds.width, o.bounds.height};
        info.top = o.top();
        const std::string profile = formatProfile(o.profile);
        std::memcpy(info.profile, profile.data(),
                    std::min(profile.size(), size_t(DLLS_PROFILE_CAPACITY - 1)));
        writeVersionedOutput(out, info);
    });
}

dlls_result registerGel(std::shared_ptr<const Gel> gel, dlls_gel *out) {
    auto handle = std::make_unique<dlls_gel_t>();
    handle->gel = std::move(gel);
    registerHandle(handle.get(), HandleKind::Gel);
    *out = handle.release();
    return DLLS_OK;
}

dlls_result DLLS_ABI gelLoadFile(dlls_instance inst, const char *path, dlls_gel *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(path, "path");
        requirePointer(out, "out");
        registerGel(Gel::load(path), out);
    });
}

dlls_result DLLS_ABI gelCreate(dlls_instance inst, const dlls_image_view *view, dlls_gel *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(out, "out");
        requirePointer(view, "pixels");
        if (view->width <= 0 || view->height <= 0 ||
            int64_t(view->width) * view->height > kMaxGelPixels)
            throw Error(ErrorCode::Limit, "gel size " + std::to_string(view->width) + " x " +
                                              std::to_string(view->height) + " is out of range");
        checkView(view, "pixels", view->width, view->height,
                  {DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});
        std::vector<float> rgb(size_t(view->width) * view->height * 3);
        for (int j = 0; j < view->height; ++j) {
            const auto *row =
                static_cast<const uint8_t *>(view->pixels) + int64_t(j) * view->row_bytes;
            for (int i = 0; i < view->width; ++i) {
                float *dst = &rgb[(size_t(j) * view->width + i) * 3];
                if (view->format == DLLS_PIXEL_RGBA_F32) {
                    float px[4];
                    std::memcpy(px, row + i * 16, 16);
                    const float a = std::clamp(px[3], 0.0f, 1.0f);
                    for (int c = 0; c < 3; ++c) dst[c] = px[c] * a;
                } else {
                    const uint8_t *px = row + i * 4;
                    const float a = px[3] / 255.0f;
                    for (int c = 0; c < 3; ++c) dst[c] = srgbToLinear(px[c] / 255.0f) * a;
                }
            }
        }
        registerGel(std::make_shared<Gel>(view->width, view->height, std::move(rgb)), out);
    });
}

dlls_result DLLS_ABI gelLoadStored(dlls_instance inst, const char *documentDir,
                                   const char *reference, const char *const *allowedDirs,
                                   uint32_t allowedCount, dlls_gel *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(documentDir, "document_dir");
        requirePointer(reference, "reference");
        requirePointer(out, "out");
        if (allowedCount > 0) requirePointer(allowedDirs, "allowed_dirs");
        Confinement confinement{documentDir, {}};
        for (uint32_t k = 0; k < allowedCount; ++k) {
            requirePointer(allowedDirs[k], "allowed_dirs[k]");
            confinement.extraRoots.emplace_back(allowedDirs[k]);
        }
        registerGel(Gel::loadStored(reference, confinement), out);
    });
}

dlls_result DLLS_ABI gelLoadEmbedded(dlls_instance inst, const uint8_t *svg, uint64_t svgSize,
                                     const char *id, dlls_gel *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(svg, "svg");
        requirePointer(id, "id");
        requirePointer(out, "out");
        if (svgSize > DLLS_MAX_SCENE_BYTES)
            throw Error(ErrorCode::Limit,
                        "the SVG is over " + std::to_string(DLLS_MAX_SCENE_BYTES >> 20) + " MiB");
        registerGel(Gel::loadEmbedded({svg, size_t(svgSize)}, id), out);
    });
}

void DLLS_ABI gelDestroy(dlls_gel handle) {
    destroyHandle(handle, HandleKind::Gel);
}

}  // namespace

const dlls_scene_v1 &sceneInterfaceV1() {
    static const dlls_scene_v1 table = {sceneCreate, sceneDestroy, sceneGetInfo, sceneGetObject};
    return table;
}

const dlls_gel_v2 &gelInterfaceV2() {
    static const dlls_gel_v2 table = {gelLoadFile, gelCreate, gelDestroy, gelLoadStored};
    return table;
}

const dlls_gel_v3 &gelInterfaceV3() {
    static const dlls_gel_v3 table = {gelLoadFile, gelCreate, gelDestroy, gelLoadStored,
                                      gelLoadEmbedded};
    return table;
}

const dlls_gel_v1 &gelInterfaceV1() {
    static const dlls_gel_v1 table = {gelLoadFile, gelCreate, gelDestroy};
    return table;
}

}  // namespace dlls::abi
