/* The Cairo overlay helper, compiled as C99 -pedantic: it draws each handle where the overlay
 * puts it, highlights the hot one, and survives far-away and non-finite positions. */
#include <cairo.h>
#include <stdio.h>
#include <string.h>

#include <dlls/cairo/dlls_overlay_cairo.h>

static int failures = 0;
#define CHECK(cond)                                                    \
    do {                                                               \
        if (!(cond)) {                                                 \
            fprintf(stderr, "%s:%d: %s\n", __FILE__, __LINE__, #cond); \
            ++failures;                                                \
        }                                                              \
    } while (0)

static const unsigned char *pixel(cairo_surface_t *s, int x, int y) {
    return cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s) + x * 4;
}

int main(void) {
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 200, 120);
    cairo_t *cr = cairo_create(s);
    dlls_overlay o;
    dlls_affine view = {1, 0, 0, 1, 0, 0};
    dlls_overlay_style style = dlls_overlay_style_default();
    uint32_t h;
    const unsigned char *p;
    memset(&o, 0, sizeof o);
    o.struct_size = sizeof o;
    for (h = 1; h < DLLS_HANDLE_COUNT; ++h) {
        o.handles[h].kind = h;
        o.handles[h].visible = 1;
        o.handles[h].screen[0] = 10.0 + 12.0 * h;
        o.handles[h].screen[1] = 60;
    }
    o.handles[DLLS_HANDLE_BLUR_B].screen[0] = 1e300; /* far away: skipped, no overflow */
    o.handles[DLLS_HANDLE_GEL_HEIGHT].visible = 0;
    o.rect_screen[1][0] = 199;
    o.rect_screen[2][0] = 199;
    o.rect_screen[2][1] = 119;
    o.rect_screen[3][1] = 119;
    o.shadow_guide_screen[1][0] = 1e30; /* clipped */
    o.blur_center[0] = 100;
    o.blur_center[1] = 30;
    o.blur_semi_axes[0] = 20;
    o.blur_semi_axes[1] = 10;

    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_paint(cr);
    dlls_overlay_draw_cairo(cr, &o, &view, DLLS_HANDLE_SHADOW, &style);
    cairo_surface_flush(s);
    CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
    /* A rectangle handle is white, the hot (shadow) one amber, a hidden one not drawn. */
    p = pixel(s, 10 + 12 * DLLS_HANDLE_RECT_LEFT, 60);
    CHECK(p[0] > 200 && p[1] > 200 && p[2] > 200);
    p = pixel(s, 10 + 12 * DLLS_HANDLE_SHADOW, 60);
    CHECK(p[2] > 200 && p[1] > 150 && p[0] < 80);
    p = pixel(s, 10 + 12 * DLLS_HANDLE_GEL_HEIGHT, 60);
    CHECK(p[0] == 0 && p[1] == 0 && p[2] == 0);
    /* The blur ellipse's rightmost point (120, 30) is stroked; its centre is not. */
    p = pixel(s, 120, 30);
    CHECK(p[1] > 100);
    p = pixel(s, 100, 30);
    CHECK(p[1] == 0);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    if (failures) return 1;
    puts("overlay helper: ok");
    return 0;
}
