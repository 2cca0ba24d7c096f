/** @file
 * dlls_edit.h: "dlls.edit/1": on-canvas handles for a light, hit-testing and drag gestures.
 *
 * A host draws the overlay (handle positions, the rectangle, the shadow guide, the blur
 * ellipse) over its canvas and forwards pointer events. Every function here is pure: the new
 * light parameters are a function of (parameters at drag start, handle, pointer positions,
 * modifiers, options, view), so the host owns undo (keep the parameters from drag_begin) and
 * may replay or cancel a drag at will. Nothing is allocated and no handle is created.
 *
 * Frames: canvas units (SVG user units, y down) and screen pixels, related by the host's
 * affine view transform screen_from_canvas. Tolerances and handle spacing are in screen pixels
 * so handles stay grabbable at any zoom.
 */
#ifndef DLLS_EDIT_H
#define DLLS_EDIT_H

#include "dlls_core.h"
#include "dlls_light.h"
#include "dlls_types.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_EDIT_ID "dlls.edit/1"

/** The handles of a light. Values are stable. */
enum {
    DLLS_HANDLE_NONE = 0,
    DLLS_HANDLE_RECT_MOVE = 1,     /**< inside the texture rectangle: moves it */
    DLLS_HANDLE_RECT_TOP_LEFT = 2, /**< corners */
    DLLS_HANDLE_RECT_TOP_RIGHT = 3,
    DLLS_HANDLE_RECT_BOTTOM_RIGHT = 4,
    DLLS_HANDLE_RECT_BOTTOM_LEFT = 5,
    DLLS_HANDLE_RECT_TOP = 6, /**< edges */
    DLLS_HANDLE_RECT_RIGHT = 7,
    DLLS_HANDLE_RECT_BOTTOM = 8,
    DLLS_HANDLE_RECT_LEFT = 9,
    DLLS_HANDLE_SHADOW = 10,     /**< end of the shadow an object of reference_height casts */
    DLLS_HANDLE_BLUR_A = 11,     /**< end of the blur ellipse's a axis: k_a and the angle */
    DLLS_HANDLE_BLUR_B = 12,     /**< end of its b axis: k_b */
    DLLS_HANDLE_ALPHA_E = 13,    /**< slider under the rectangle: the emitter ratio */
    DLLS_HANDLE_GEL_HEIGHT = 14, /**< top of the gel-height stem above the texture centre */
    DLLS_HANDLE_COUNT = 15
};

/** Modifier flags of a drag (the host maps its keys; these are the usual ones). */
enum {
    /** Rect corners: keep the aspect ratio. Rect move: move along one axis only. Shadow and
     * blur a: snap the angle to 15 degrees. Blur b: make the ellipse a circle. */
    DLLS_MODIFIER_SHIFT = 1u << 0,
    /** Rect corners and edges: resize about the centre. Blur a: scale both axes together. */
    DLLS_MODIFIER_ALT = 1u << 1
};

/** An affine map, SVG/Cairo order: x' = xx x + xy y + x0, y' = yx x + yy y + y0. */
typedef struct dlls_affine {
    double xx, yx, xy, yy, x0, y0;
} dlls_affine;

/** How handles are laid out and constrained. Fill with edit->options_default. */
typedef struct dlls_edit_options {
    uint32_t struct_size; /**< sizeof(dlls_edit_options) */
    uint32_t reserved;    /**< 0 */
    /** The object height the shadow handle's length refers to (the length of its shadow is
     * the handle's distance from the texture centre); > 0. */
    double reference_height;
    /** Gel height shown when params.gel_height is 0 (automatic), and the least a gel-height
     * drag may set (above the tallest object top); > 0 and >= 0. */
    double automatic_gel_height;
    double min_gel_height;
    /** Canvas units of stem per unit of gel height (the stem points up the screen); > 0. */
    double gel_height_stem_scale;
    /** Screen pixels: the least distance of a blur handle from the centre (a zero blur stays
     * grabbable), the slider's offset below the rectangle, the least rectangle side. */
    double min_handle_distance_px;
    double slider_offset_px;
    double min_rect_size_px;
    double max_alpha_e; /**< the slider's upper end, in (0, 1) */
} dlls_edit_options;

typedef struct dlls_handle_info {
    uint32_t kind;    /**< DLLS_HANDLE_* */
    uint32_t visible; /**< 0 when the handle does not apply (e.g. shadow handle overhead) */
    double canvas[2]; /**< position in canvas units */
    double screen[2]; /**< position in screen pixels */
} dlls_handle_info;

/** Everything a host draws, in canvas units and screen pixels. */
typedef struct dlls_overlay {
    uint32_t struct_size; /**< sizeof(dlls_overlay) */
    uint32_t reserved;
    dlls_handle_info handles[DLLS_HANDLE_COUNT]; /**< indexed by DLLS_HANDLE_*; [0] unused */
    double rect_screen[4][2]; /**< the rectangle's corners on screen, clockwise from top-left */
    double center_screen[2];  /**< the texture centre */
    double shadow_guide_screen[2][2]; /**< from the centre to the shadow handle */
    double reference_height;          /**< the height the shadow guide's length refers to */
    double shadow_length;             /**< that shadow's length, canvas units */
    double shadow_angle_deg;          /**< direction of the guide */
    /** The blur ellipse (true size) on the canvas, centred on the texture centre. */
    double blur_center[2];
    double blur_semi_axes[2];
    double blur_angle_deg;
    double slider_screen[2][2]; /**< the alpha_e slider's track, 0 at [0], max_alpha_e at [1] */
    double stem_screen[2][2];   /**< gel-height stem, from the centre to the handle */
    double gel_height;          /**< the gel height the stem shows */
} dlls_overlay;

/** The state of one drag: plain data the host keeps between begin and end. */
typedef struct dlls_drag {
    uint32_t struct_size;    /**< sizeof(dlls_drag) */
    uint32_t handle;         /**< DLLS_HANDLE_* being dragged */
    dlls_light_params start; /**< parameters when the drag began (the host's undo point) */
    dlls_edit_options options;
    dlls_affine screen_from_canvas;
    double pointer_start[2]; /**< screen pixels */
} dlls_drag;

typedef struct dlls_edit_v1 {
    /** [any-thread] Fills *options with the defaults: reference_height 20,
     * automatic_gel_height 100, min_gel_height 0, gel_height_stem_scale 0.5,
     * min_handle_distance_px 14, slider_offset_px 22, min_rect_size_px 4, max_alpha_e 0.9.
     * Set options->struct_size first. */
    dlls_result(DLLS_ABI *options_default)(dlls_instance inst, dlls_edit_options *options);

    /** [any-thread] The overlay of a light at this view. */
    dlls_result(DLLS_ABI *overlay)(dlls_instance inst, const dlls_light_params *params,
                                   const dlls_edit_options *options,
                                   const dlls_affine *screen_from_canvas, dlls_overlay *out);

    /** [any-thread] The handle under screen point `pointer` within tolerance_px (the nearest
     * point handle wins, then rectangle edges, then the inside); DLLS_HANDLE_NONE if none. */
    dlls_result(DLLS_ABI *hit_test)(dlls_instance inst, const dlls_light_params *params,
                                    const dlls_edit_options *options,
                                    const dlls_affine *screen_from_canvas, const double pointer[2],
                                    double tolerance_px, uint32_t *handle);

    /** [any-thread] Starts dragging `handle` at screen point `pointer`: fills *drag. */
    dlls_result(DLLS_ABI *drag_begin)(dlls_instance inst, const dlls_light_params *params,
                                      const dlls_edit_options *options,
                                      const dlls_affine *screen_from_canvas, uint32_t handle,
                                      const double pointer[2], dlls_drag *drag);

    /** [any-thread] The parameters with the pointer now at `pointer` (screen pixels) and these
     * modifiers. Always valid parameters: degenerate drags are clamped (a rectangle keeps
     * min_rect_size_px, a zero shadow vector means overhead light, blur stays >= 0). */
    dlls_result(DLLS_ABI *drag_update)(dlls_instance inst, const dlls_drag *drag,
                                       const double pointer[2], uint32_t modifiers,
                                       dlls_light_params *out);

    /** [any-thread] The final parameters of the drag (what drag_update gives for the last
     * pointer position); after it the drag struct may be discarded. */
    dlls_result(DLLS_ABI *drag_end)(dlls_instance inst, const dlls_drag *drag,
                                    const double pointer[2], uint32_t modifiers,
                                    dlls_light_params *out);
} dlls_edit_v1;

/** "dlls.edit/2" (since 1.6): dlls.edit/1 for a light with a turned gel. The rectangle's
 * corners and edges turn with the gel (a corner or edge drag works in the rectangle's own
 * frame), and a rotation handle sits rotation_handle_offset_px beyond the top edge's middle:
 * dragging it turns the gel about the texture centre (Shift: 15-degree steps). */
#define DLLS_EDIT_V2_ID "dlls.edit/2"

enum {
    DLLS_HANDLE_GEL_ROTATE = 15, /**< beyond the top edge: the gel's rotation (dlls.edit/2) */
    DLLS_HANDLE_COUNT_V2 = 16
};

/** The light an edit works on: the gestures and the gel's rotation. */
typedef struct dlls_edit_light {
    uint32_t struct_size;     /**< sizeof(dlls_edit_light) */
    uint32_t reserved;        /**< 0 */
    dlls_light_params params; /**< params.struct_size must be sizeof params (embedded) */
    double gel_rotation_deg;  /**< as dlls_set_light's */
} dlls_edit_light;

typedef struct dlls_overlay_v2 {
    uint32_t struct_size; /**< sizeof(dlls_overlay_v2) */
    uint32_t reserved;
    dlls_overlay overlay;    /**< rect_screen and the rectangle's handles turned with the gel */
    dlls_handle_info rotate; /**< DLLS_HANDLE_GEL_ROTATE */
    double gel_rotation_deg;
} dlls_overlay_v2;

typedef struct dlls_drag_v2 {
    uint32_t struct_size;  /**< sizeof(dlls_drag_v2) */
    uint32_t handle;       /**< DLLS_HANDLE_* being dragged, DLLS_HANDLE_GEL_ROTATE included */
    dlls_edit_light start; /**< the light when the drag began (the host's undo point) */
    dlls_edit_options options;
    dlls_affine screen_from_canvas;
    double pointer_start[2]; /**< screen pixels */
} dlls_drag_v2;

typedef struct dlls_edit_v2 {
    /** [any-thread] As dlls.edit/1's. */
    dlls_result(DLLS_ABI *options_default)(dlls_instance inst, dlls_edit_options *options);
    /** [any-thread] As dlls.edit/1's, with the rotation handle. */
    dlls_result(DLLS_ABI *overlay)(dlls_instance inst, const dlls_edit_light *light,
                                   const dlls_edit_options *options,
                                   const dlls_affine *screen_from_canvas, dlls_overlay_v2 *out);
    /** [any-thread] As dlls.edit/1's; may answer DLLS_HANDLE_GEL_ROTATE. */
    dlls_result(DLLS_ABI *hit_test)(dlls_instance inst, const dlls_edit_light *light,
                                    const dlls_edit_options *options,
                                    const dlls_affine *screen_from_canvas, const double pointer[2],
                                    double tolerance_px, uint32_t *handle);
    /** [any-thread] As dlls.edit/1's. */
    dlls_result(DLLS_ABI *drag_begin)(dlls_instance inst, const dlls_edit_light *light,
                                      const dlls_edit_options *options,
                                      const dlls_affine *screen_from_canvas, uint32_t handle,
                                      const double pointer[2], dlls_drag_v2 *drag);
    /** [any-thread] As dlls.edit/1's. */
    dlls_result(DLLS_ABI *drag_update)(dlls_instance inst, const dlls_drag_v2 *drag,
                                       const double pointer[2], uint32_t modifiers,
                                       dlls_edit_light *out);
    /** [any-thread] As dlls.edit/1's. */
    dlls_result(DLLS_ABI *drag_end)(dlls_instance inst, const dlls_drag_v2 *drag,
                                    const double pointer[2], uint32_t modifiers,
                                    dlls_edit_light *out);
} dlls_edit_v2;

DLLS_EXTERN_C_END

#endif /* DLLS_EDIT_H */
