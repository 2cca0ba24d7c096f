/* dlls_render.h: "dlls.render/1": irradiance and the lit composite into host buffers, and
 * "dlls.image-io/1": writing them to files.
 *
 * Pixel grid: pixel (i, j) covers the canvas square [origin + i/scale, origin + (i+1)/scale]
 * (x and y alike, row 0 at the top). A request renders the half-open window of that grid;
 * every buffer is window-sized. For a given seed and sample count the result is bit-identical
 * whatever the window split, tile size or thread count.
 */
#ifndef DLLS_RENDER_H
#define DLLS_RENDER_H

#include "dlls_light.h"
#include "dlls_scene.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_RENDER_ID "dlls.render/1"
#define DLLS_IMAGE_IO_ID "dlls.image-io/1"

/* Quality levels: samples per pixel by default (area emitter / point emitter):
 * draft 4/1, preview 16/4, final 64/16, reference 256/64. */
enum {
    DLLS_QUALITY_DRAFT = 0,
    DLLS_QUALITY_PREVIEW = 1,
    DLLS_QUALITY_FINAL = 2,
    DLLS_QUALITY_REFERENCE = 3
};

enum {
    DLLS_COMPOSITE_UNDER_ART = 0, /* raised objects painted unlit over the lit backdrop */
    DLLS_COMPOSITE_LIGHT_ART = 1  /* raised objects lit at their own top */
};

/* The pixel budget of one render call. */
#define DLLS_MAX_RENDER_PIXELS (1u << 26) /* 67 Mpx */
#define DLLS_MAX_RENDER_SIDE 16384

typedef struct dlls_render_request {
    uint32_t struct_size; /* sizeof(dlls_render_request) */
    uint32_t quality;     /* DLLS_QUALITY_* */
    double origin[2];     /* canvas point at the top-left corner of pixel (0, 0) */
    double scale;         /* pixels per canvas unit, > 0 */
    dlls_rect_i window;   /* the pixels to render */
    uint32_t samples;     /* samples per pixel; 0 = the quality's default */
    uint32_t threads;     /* 0 = one per core */
    uint64_t seed;
    uint32_t composite_mode; /* DLLS_COMPOSITE_* */
    uint32_t reserved;       /* must be 0 */
    dlls_progress_fn progress; /* [optional] called on the calling thread, per tile */
    void *progress_user;
    /* [optional] E(p): DLLS_PIXEL_RGB_F32 or RGBA_F32, linear; Î_c = 1 means E = 1 at an
     * unshadowed white-gel centre. */
    const dlls_image_view *irradiance;
    /* [optional] the lit design: DLLS_PIXEL_RGBA_F32 (linear) or DLLS_PIXEL_RGBA8_SRGB. */
    const dlls_image_view *composite;
} dlls_render_request;

typedef struct dlls_render_stats {
    uint32_t struct_size; /* sizeof(dlls_render_stats) */
    uint32_t samples;     /* samples per pixel used */
    uint64_t pixels;      /* pixels rendered */
    double gel_height;    /* z_g used */
} dlls_render_stats;

typedef struct dlls_render_v1 {
    /* [reentrant] Renders request->window into the request's buffers (at least one). gel may
     * be NULL (white). stats is [optional]. On failure the buffers' contents are unspecified.
     * Fails with DLLS_ERR_INVALID_ARGUMENT when an object reaches the gel (the message names
     * it), DLLS_ERR_LIMIT beyond the pixel budget, DLLS_ERR_CANCELLED when progress asked. */
    dlls_result(DLLS_ABI *render)(dlls_instance inst, dlls_scene scene,
                                  const dlls_light_params *light, dlls_gel gel,
                                  const dlls_render_request *request, dlls_render_stats *stats);
} dlls_render_v1;

typedef struct dlls_image_io_v1 {
    /* [any-thread] Writes pixels to path: ".png" (8-bit sRGB; float input is encoded) or
     * ".exr" (float, linear). Written to a temporary file beside path and renamed, so path is
     * never left partial or clobbered on failure. */
    dlls_result(DLLS_ABI *write)(dlls_instance inst, const char *path,
                                 const dlls_image_view *pixels);
} dlls_image_io_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_RENDER_H */
