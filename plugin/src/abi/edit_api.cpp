// edit_api.cpp: "dlls.edit/1" and "/2": overlay, hit-testing and drags over the core's edit/.
#include <cmath>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/light_convert.h"
#include "edit/gestures.h"

namespace dlls::abi {
namespace {

EditOptions optionsFromC(const dlls_edit_options &c) {
    requireReserved(c.reserved, "options->reserved");
    EditOptions o;
    o.referenceHeight = c.reference_height;
    o.automaticGelHeight = c.automatic_gel_height;
    o.minGelHeight = c.min_gel_height;
    o.gelHeightStemScale = c.gel_height_stem_scale;
    o.minHandleDistancePx = c.min_handle_distance_px;
    o.sliderOffsetPx = c.slider_offset_px;
    o.minRectSizePx = c.min_rect_size_px;
    o.maxAlphaE = c.max_alpha_e;
    validateEditOptions(o);
    return o;
}

dlls_edit_options optionsToC(const EditOptions &o) {
    dlls_edit_options c{};
    c.struct_size = sizeof c;
    c.reference_height = o.referenceHeight;
    c.automatic_gel_height = o.automaticGelHeight;
    c.min_gel_height = o.minGelHeight;
    c.gel_height_stem_scale = o.gelHeightStemScale;
    c.min_handle_distance_px = o.minHandleDistancePx;
    c.slider_offset_px = o.sliderOffsetPx;
    c.min_rect_size_px = o.minRectSizePx;
    c.max_alpha_e = o.maxAlphaE;
    return c;
}

Affine affineFromC(const dlls_affine *a) {
    requirePointer(a, "screen_from_canvas");
    const Affine m{a->xx, a->yx, a->xy, a->yy, a->x0, a->y0};
    m.inverse();  // throws unless finite and invertible
    return m;
}

Point2 pointFromC(const double *p, const char *name) {
    requirePointer(p, name);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
        throwInvalid(std::string(name) + " must be finite");
    return {p[0], p[1]};
}

LightParams paramsFromC(const dlls_light_params *params) {
    return lightParamsFromC(readVersionedInput(params, "params"));
}

// count: kHandleCountV1 (dlls.edit/1) or kHandleCount.
Handle handleFromC(uint32_t h, int count) {
    if (h < uint32_t(Handle::RectMove) || h >= uint32_t(count))
        throwInvalid(
            "handle " + std::to_string(h) + " is not a handle (DLLS_HANDLE_RECT_MOVE .. " +
            (count == kHandleCount ? "DLLS_HANDLE_GEL_ROTATE)" : "DLLS_HANDLE_GEL_HEIGHT)"));
    return Handle(h);
}

LightParams editLightFromC(const dlls_edit_light *light) {
    const dlls_edit_light l = readVersionedInput(light, "light");
    requireReserved(l.reserved, "light->reserved");
    return lightParamsFromCLight(l, "light->params");
}

dlls_edit_light editLightToC(const LightParams &p) {
    dlls_edit_light c{};
    c.struct_size = sizeof c;
    lightParamsToCLight(p, c);
    return c;
}

EditOptions optionsWithRotation(const dlls_edit_options *options) {
    EditOptions o = optionsFromC(readVersionedInput(options, "options"));
    o.rotationHandle = true;
    return o;
}

void requireKnownModifiers(uint32_t modifiers) {
    if (modifiers & ~uint32_t(DLLS_MODIFIER_SHIFT | DLLS_MODIFIER_ALT))
        throwInvalid("modifiers has unknown flags: " + std::to_string(modifiers));
}

// A drag record of either version (dlls_drag, dlls_drag_v2: `start` in that version's form).
template <class CDrag, class CStart>
CDrag dragRecord(uint32_t handle, const CStart &start, const EditOptions &options,
                 const dlls_affine *view, const double pointer[2]) {
    CDrag d{};
    d.struct_size = sizeof d;
    d.handle = handle;
    d.start = start;
    d.options = optionsToC(options);
    affineFromC(view);  // checks it (NULL, singular, non-finite) before it is copied
    d.screen_from_canvas = *view;
    const Point2 p = pointFromC(pointer, "pointer");
    d.pointer_start[0] = p.x;
    d.pointer_start[1] = p.y;
    return d;
}

// What a drag record says; startOf and optionsOf read its start light and options as that
// version does (in this order, after the handle: the first bad value is the one reported).
template <class CDrag, class StartOf, class OptionsOf>
DragStart dragStartOf(const CDrag &d, int handleCount, StartOf &&startOf, OptionsOf &&optionsOf) {
    DragStart s;
    s.handle = handleFromC(d.handle, handleCount);
    s.start = startOf();
    s.options = optionsOf();
    s.screenFromCanvas = affineFromC(&d.screen_from_canvas);
    s.pointerStart = pointFromC(d.pointer_start, "drag->pointer_start");
    return s;
}

void put(double out[2], Point2 p) {
    out[0] = p.x;
    out[1] = p.y;
}

dlls_result DLLS_ABI optionsDefault(dlls_instance inst, dlls_edit_options *options) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(options, "options");
        writeVersionedOutput(options, optionsToC(EditOptions{}));
    });
}

dlls_overlay overlayToC(const Overlay &o, const Affine &screen) {
    dlls_overlay c{};
    c.struct_size = sizeof c;
    for (int h = 1; h < kHandleCountV1; ++h) {
        dlls_handle_info &info = c.handles[h];
        info.kind = uint32_t(h);
        info.visible = o.handles[size_t(h)].visible;
        put(info.canvas, o.handles[size_t(h)].canvas);
        put(info.screen, screen.apply(o.handles[size_t(h)].canvas));
    }
    for (int k = 0; k < 4; ++k) put(c.rect_screen[k], screen.apply(o.corners[size_t(k)]));
    put(c.center_screen, screen.apply(o.center));
    put(c.shadow_guide_screen[0], screen.apply(o.center));
    put(c.shadow_guide_screen[1], screen.apply(o.handles[size_t(Handle::Shadow)].canvas));
    c.reference_height = o.referenceHeight;
    c.shadow_length = o.shadowLength;
    c.shadow_angle_deg = o.shadowAngleDeg;
    put(c.blur_center, o.center);
    c.blur_semi_axes[0] = o.blurA;
    c.blur_semi_axes[1] = o.blurB;
    c.blur_angle_deg = o.blurAngleDeg;
    put(c.slider_screen[0], screen.apply(o.sliderStart));
    put(c.slider_screen[1], screen.apply(o.sliderEnd));
    put(c.stem_screen[0], screen.apply(o.center));
    put(c.stem_screen[1], screen.apply(o.handles[size_t(Handle::GelHeight)].canvas));
    c.gel_height = o.gelHeight;
    return c;
}

dlls_result DLLS_ABI overlay(dlls_instance inst, const dlls_light_params *params,
                             const dlls_edit_options *options, const dlls_affine *view,
                             dlls_overlay *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        const Affine screen = affineFromC(view);
        const Overlay o = layoutOverlay(
            paramsFromC(params), optionsFromC(readVersionedInput(options, "options")), screen);
        writeVersionedOutput(out, overlayToC(o, screen));
    });
}

dlls_result DLLS_ABI overlayV2(dlls_instance inst, const dlls_edit_light *light,
                               const dlls_edit_options *options, const dlls_affine *view,
                               dlls_overlay_v2 *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        const Affine screen = affineFromC(view);
        const Overlay o =
            layoutOverlay(editLightFromC(light), optionsWithRotation(options), screen);
        dlls_overlay_v2 c{};
        c.struct_size = sizeof c;
        c.overlay = overlayToC(o, screen);
        const Overlay::Entry &rotate = o.handles[size_t(Handle::GelRotate)];
        c.rotate.kind = DLLS_HANDLE_GEL_ROTATE;
        c.rotate.visible = rotate.visible;
        put(c.rotate.canvas, rotate.canvas);
        put(c.rotate.screen, screen.apply(rotate.canvas));
        c.gel_rotation_deg = o.gelRotationDeg;
        writeVersionedOutput(out, c);
    });
}

dlls_result DLLS_ABI hitTestC(dlls_instance inst, const dlls_light_params *params,
                              const dlls_edit_options *options, const dlls_affine *view,
                              const double pointer[2], double tolerancePx, uint32_t *handle) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(handle, "handle");
        *handle = uint32_t(hitTest(paramsFromC(params),
                                   optionsFromC(readVersionedInput(options, "options")),
                                   affineFromC(view), pointFromC(pointer, "pointer"), tolerancePx));
    });
}

dlls_result DLLS_ABI dragBegin(dlls_instance inst, const dlls_light_params *params,
                               const dlls_edit_options *options, const dlls_affine *view,
                               uint32_t handle, const double pointer[2], dlls_drag *drag) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(drag, "drag");
        const LightParams start = paramsFromC(params);
        validateLightParams(start);
        const EditOptions o = optionsFromC(readVersionedInput(options, "options"));
        handleFromC(handle, kHandleCountV1);
        writeVersionedOutput(
            drag, dragRecord<dlls_drag>(handle, lightParamsToC(start), o, view, pointer));
    });
}

dlls_result DLLS_ABI dragUpdate(dlls_instance inst, const dlls_drag *drag, const double pointer[2],
                                uint32_t modifiers, dlls_light_params *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        const dlls_drag d = readVersionedInput(drag, "drag");
        requireKnownModifiers(modifiers);
        const DragStart start = dragStartOf(
            d, kHandleCountV1, [&] { return paramsFromC(&d.start); },
            [&] { return optionsFromC(readVersionedInput(&d.options, "drag->options")); });
        writeVersionedOutput(
            out, lightParamsToC(dragTo(start, pointFromC(pointer, "pointer"), modifiers)));
    });
}

dlls_result DLLS_ABI hitTestV2(dlls_instance inst, const dlls_edit_light *light,
                               const dlls_edit_options *options, const dlls_affine *view,
                               const double pointer[2], double tolerancePx, uint32_t *handle) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(handle, "handle");
        *handle = uint32_t(hitTest(editLightFromC(light), optionsWithRotation(options),
                                   affineFromC(view), pointFromC(pointer, "pointer"), tolerancePx));
    });
}

dlls_result DLLS_ABI dragBeginV2(dlls_instance inst, const dlls_edit_light *light,
                                 const dlls_edit_options *options, const dlls_affine *view,
                                 uint32_t handle, const double pointer[2], dlls_drag_v2 *drag) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(drag, "drag");
        const LightParams start = editLightFromC(light);
        validateLightParams(start);
        const EditOptions o = optionsWithRotation(options);
        handleFromC(handle, kHandleCount);
        writeVersionedOutput(
            drag, dragRecord<dlls_drag_v2>(handle, editLightToC(start), o, view, pointer));
    });
}

dlls_result DLLS_ABI dragUpdateV2(dlls_instance inst, const dlls_drag_v2 *drag,
                                  const double pointer[2], uint32_t modifiers,
                                  dlls_edit_light *out) {
    return guarded(inst, [&](dlls_instance_t &) {
        checkVersionedOutput(out, "out");
        const dlls_drag_v2 d = readVersionedInput(drag, "drag");
        requireKnownModifiers(modifiers);
        const DragStart start = dragStartOf(
            d, kHandleCount, [&] { return editLightFromC(&d.start); },
            [&] { return optionsWithRotation(&d.options); });
        writeVersionedOutput(
            out, editLightToC(dragTo(start, pointFromC(pointer, "pointer"), modifiers)));
    });
}

}  // namespace

const dlls_edit_v2 &editInterfaceV2() {
    static const dlls_edit_v2 table = {optionsDefault, overlayV2,    hitTestV2,
                                       dragBeginV2,    dragUpdateV2, dragUpdateV2};
    return table;
}

const dlls_edit_v1 &editInterfaceV1() {
    static const dlls_edit_v1 table = {optionsDefault, overlay,    hitTestC,
                                       dragBegin,      dragUpdate, dragUpdate};
    return table;
}

}  // namespace dlls::abi
