/** @file
 * dlls_overlay_cairo.h: draws a dlls_overlay (dlls_edit.h) with Cairo, in screen pixels.
 *
 * Header-only C (static inline); include after cairo.h. The context's transform should be
 * the identity in screen pixels (the overlay is already on screen). Handles are drawn as
 * small squares (rectangle), discs (shadow, blur), a diamond (alpha_e) and a triangle
 * (gel height); `hot` (a DLLS_HANDLE_*, or 0) is drawn highlighted. The shadow handle is
 * labelled with the reference height and the length of the shadow it casts.
 */
#ifndef DLLS_OVERLAY_CAIRO_H
#define DLLS_OVERLAY_CAIRO_H

#include <cairo.h>
#include <math.h>
#include <stdio.h>

#include "../dlls_edit.h"

#define DLLS_OVERLAY_PI_ 3.14159265358979323846

typedef struct dlls_overlay_style {
    double line_width;  /**< px */
    double handle_size; /**< px: side of a handle's box */
    double color[3];    /**< outlines and handles (sRGB 0..1) */
    double hot_color[3];
} dlls_overlay_style;

static inline dlls_overlay_style dlls_overlay_style_default(void) {
    dlls_overlay_style s = {1.5, 9.0, {1.0, 1.0, 1.0}, {1.0, 0.75, 0.1}};
    return s;
}

/** A segment clipped to a generous box, so far-away handles (a very long shadow) do not
 * overflow Cairo's fixed-point coordinates. */
static inline void dlls_overlay_line_(cairo_t *cr, const double a[2], const double b[2]) {
    const double limit = 1e6;
    double ax = a[0], ay = a[1], bx = b[0], by = b[1];
    const double len = hypot(bx - ax, by - ay);
    if (!(len > 0) || !isfinite(len)) return;
    if (len > limit) {
        bx = ax + (bx - ax) / len * limit;
        by = ay + (by - ay) / len * limit;
    }
    cairo_move_to(cr, ax, ay);
    cairo_line_to(cr, bx, by);
}

static inline void dlls_overlay_handle_(cairo_t *cr, const dlls_handle_info *h, double size) {
    const double x = h->screen[0], y = h->screen[1], r = size / 2;
    if (!h->visible || !isfinite(x) || !isfinite(y) || fabs(x) > 1e6 || fabs(y) > 1e6) return;
    switch (h->kind) {
        case DLLS_HANDLE_SHADOW:
        case DLLS_HANDLE_BLUR_A:
        case DLLS_HANDLE_BLUR_B:
            cairo_new_sub_path(cr);
            cairo_arc(cr, x, y, r, 0, 2 * DLLS_OVERLAY_PI_);
            break;
        case DLLS_HANDLE_ALPHA_E:
            cairo_move_to(cr, x, y - r);
            cairo_line_to(cr, x + r, y);
            cairo_line_to(cr, x, y + r);
            cairo_line_to(cr, x - r, y);
            cairo_close_path(cr);
            break;
        case DLLS_HANDLE_GEL_HEIGHT:
            cairo_move_to(cr, x, y - r);
            cairo_line_to(cr, x + r, y + r);
            cairo_line_to(cr, x - r, y + r);
            cairo_close_path(cr);
            break;
        default:
            cairo_rectangle(cr, x - r, y - r, size, size);
            break;
    }
}

/** Draws the overlay. view: the screen_from_canvas used to make it (for the blur ellipse). */
static inline void dlls_overlay_draw_cairo(cairo_t *cr, const dlls_overlay *o,
                                           const dlls_affine *view, uint32_t hot,
                                           const dlls_overlay_style *style) {
    int k;
    uint32_t h;
    cairo_save(cr);
    cairo_set_line_width(cr, style->line_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    /** Lines: a dark halo under a light stroke reads on any background. */
    for (k = 0; k < 2; ++k) {
        const double w = style->line_width * (k == 0 ? 3 : 1);
        cairo_new_path(cr);
        cairo_move_to(cr, o->rect_screen[0][0], o->rect_screen[0][1]);
        cairo_line_to(cr, o->rect_screen[1][0], o->rect_screen[1][1]);
        cairo_line_to(cr, o->rect_screen[2][0], o->rect_screen[2][1]);
        cairo_line_to(cr, o->rect_screen[3][0], o->rect_screen[3][1]);
        cairo_close_path(cr);
        dlls_overlay_line_(cr, o->shadow_guide_screen[0], o->shadow_guide_screen[1]);
        dlls_overlay_line_(cr, o->slider_screen[0], o->slider_screen[1]);
        dlls_overlay_line_(cr, o->stem_screen[0], o->stem_screen[1]);
        /** The blur ellipse at its true size: the unit circle through the view and the axes. */
        if (o->blur_semi_axes[0] > 0 || o->blur_semi_axes[1] > 0) {
            const double a = o->blur_angle_deg * DLLS_OVERLAY_PI_ / 180;
            cairo_matrix_t m;
            cairo_matrix_t axes;
            cairo_matrix_init(&m, view->xx, view->yx, view->xy, view->yy, view->x0, view->y0);
            cairo_matrix_init(&axes, cos(a) * o->blur_semi_axes[0], sin(a) * o->blur_semi_axes[0],
                              -sin(a) * o->blur_semi_axes[1], cos(a) * o->blur_semi_axes[1],
                              o->blur_center[0], o->blur_center[1]);
            cairo_matrix_multiply(&m, &axes, &m);
            cairo_save(cr);
            cairo_transform(cr, &m);
            cairo_new_sub_path(cr);
            cairo_arc(cr, 0, 0, 1, 0, 2 * DLLS_OVERLAY_PI_);
            cairo_restore(cr);
        }
        cairo_set_line_width(cr, w);
        if (k == 0)
            cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
        else
            cairo_set_source_rgb(cr, style->color[0], style->color[1], style->color[2]);
        cairo_stroke(cr);
    }
    /** The shadow guide's meaning: the reference height and the length of its shadow. */
    {
        const double *end = o->shadow_guide_screen[1];
        if (o->handles[DLLS_HANDLE_SHADOW].visible && isfinite(end[0]) && isfinite(end[1]) &&
            fabs(end[0]) < 1e6 && fabs(end[1]) < 1e6) {
            char label[96];
            snprintf(label, sizeof label, "h %.3g \xe2\x86\x92 shadow %.3g", o->reference_height,
                     o->shadow_length);
            cairo_set_font_size(cr, 11);
            cairo_move_to(cr, end[0] + 9, end[1] - 7);
            cairo_text_path(cr, label);
            cairo_set_source_rgba(cr, 0, 0, 0, 0.6);
            cairo_set_line_width(cr, 3);
            cairo_stroke_preserve(cr);
            cairo_set_source_rgb(cr, style->color[0], style->color[1], style->color[2]);
            cairo_fill(cr);
        }
    }
    /** Handles on top. */
    for (h = DLLS_HANDLE_RECT_TOP_LEFT; h < DLLS_HANDLE_COUNT; ++h) {
        const double *c = h == hot ? style->hot_color : style->color;
        cairo_new_path(cr);
        dlls_overlay_handle_(cr, &o->handles[h], style->handle_size);
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        cairo_fill_preserve(cr);
        cairo_set_source_rgba(cr, 0, 0, 0, 0.7);
        cairo_set_line_width(cr, 1);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

/** Draws a dlls.edit/2 overlay: the one above, plus the rotation handle (a round knob on a
 * stem from the top edge's middle). */
static inline void dlls_overlay_v2_draw_cairo(cairo_t *cr, const dlls_overlay_v2 *o,
                                              const dlls_affine *view, uint32_t hot,
                                              const dlls_overlay_style *style) {
    const double *top = o->overlay.handles[DLLS_HANDLE_RECT_TOP].screen;
    const double *knob = o->rotate.screen;
    const double *c = hot == DLLS_HANDLE_GEL_ROTATE ? style->hot_color : style->color;
    int k;
    dlls_overlay_draw_cairo(cr, &o->overlay, view, hot, style);
    if (!o->rotate.visible) return;
    cairo_save(cr);
    for (k = 0; k < 2; ++k) {
        cairo_new_path(cr);
        dlls_overlay_line_(cr, top, knob);
        cairo_set_line_width(cr, style->line_width * (k == 0 ? 3 : 1));
        if (k == 0)
            cairo_set_source_rgba(cr, 0, 0, 0, 0.45);
        else
            cairo_set_source_rgb(cr, style->color[0], style->color[1], style->color[2]);
        cairo_stroke(cr);
    }
    cairo_new_path(cr);
    cairo_arc(cr, knob[0], knob[1], style->handle_size * 0.6, 0, 2 * DLLS_OVERLAY_PI_);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.7);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    cairo_restore(cr);
}

#endif /* DLLS_OVERLAY_CAIRO_H */
