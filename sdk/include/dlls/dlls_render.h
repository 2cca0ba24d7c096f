/** @file
 * dlls_render.h: "dlls.render/1": irradiance and the lit composite into host buffers, and
 * "dlls.image-io/1": writing them to files.
 *
 * Pixel grid: pixel (i, j) covers the canvas square [origin + i/scale, origin + (i+1)/scale]
 * (x and y alike, row 0 at the top). A request renders the half-open window of that grid;
 * every buffer is window-sized. For a given seed and sample count the result is bit-identical
 * whatever the thread count, window split or tile size, at every level. (One exception: the
 * raised objects' masks share a budget of max(2^22, 16 x window pixels) cells; where objects
 * need more than that at the render scale, a smaller window masks them more coarsely.)
 */
#ifndef DLLS_RENDER_H
#define DLLS_RENDER_H

#include "dlls_light.h"
#include "dlls_light_set.h"
#include "dlls_scene.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_RENDER_ID "dlls.render/1"
#define DLLS_IMAGE_IO_ID "dlls.image-io/1"

/** Quality levels (docs/rendering.md has the algorithms, docs/performance.md their costs and
 * measured errors):
 *   draft      analytic unshadowed light x 1 hard-shadow pass
 *   preview    analytic unshadowed light x the mean of 8 hard-shadow passes (half resolution)
 *   final      16 full-resolution hard-shadow passes (8 with the emitter point on its rim), plus
 *              per-pixel samples (64 / 32 without blur) of the exact shadow ratio wherever the
 *              passes disagree (penumbrae, edges)
 *   reference  the per-pixel Monte Carlo estimator everywhere: from 256 / 64 samples per pixel,
 *              refined until each pixel's estimated standard error is at most
 *              0.3 % of its mean (of 1 % of the centre irradiance in the dark) or 16384
 *              samples; stats report the most samples a pixel took and the largest estimate
 * `samples` overrides the per-pixel count of final (penumbra) and reference (every pixel, then
 * fixed: no refinement). */
enum {
    DLLS_QUALITY_DRAFT = 0,
    DLLS_QUALITY_PREVIEW = 1,
    DLLS_QUALITY_FINAL = 2,
    DLLS_QUALITY_REFERENCE = 3
};

enum {
    DLLS_COMPOSITE_UNDER_ART = 0, /**< raised objects painted unlit over the lit backdrop */
    DLLS_COMPOSITE_LIGHT_ART = 1, /**< raised objects lit at their own top */
    /** Since 1.8: the light alone, for a host that keeps the design as vectors and multiplies
     * this over it as it draws it (the composite buffer holds it, alpha 1). As
     * DLLS_PIXEL_RGBA_F32: the linear light, ambient + (1 - ambient) E on the canvas and the
     * same at each raised object's own top, blended by the objects' coverage in document
     * order (the design lit as if it were white). As DLLS_PIXEL_RGBA8_SRGB: per channel
     * sRGB(lit design) / sRGB(design as drawn), the factor a multiply in sRGB (SVG's
     * mix-blend-mode) needs to give the lit design (1 under black art), at most 1: a multiply
     * only darkens. */
    DLLS_COMPOSITE_LIGHT_MAP = 2,
    /** Since 1.8, DLLS_PIXEL_RGBA8_SRGB only: what the light map cannot say, where the light is
     * brighter than the design as drawn (E above 1: a lamp off the texture centre, an intensity
     * above 1): per channel 1 - sRGB(design) / sRGB(lit design) there, 0 elsewhere, so that a
     * color-dodge of it over the multiplied design gives the lit design. */
    DLLS_COMPOSITE_LIGHT_BRIGHTEN = 3
};

/** The pixel budget of one render call. */
#define DLLS_MAX_RENDER_PIXELS (1u << 26) /* 67 Mpx */
#define DLLS_MAX_RENDER_SIDE 16384

typedef struct dlls_render_request {
    uint32_t struct_size; /**< sizeof(dlls_render_request) */
    uint32_t quality;     /**< DLLS_QUALITY_* */
    double origin[2];     /**< canvas point at the top-left corner of pixel (0, 0) */
    double scale;         /**< pixels per canvas unit, > 0 */
    dlls_rect_i window;   /**< the pixels to render */
    uint32_t samples;     /**< samples per pixel; 0 = the quality's default */
    uint32_t threads;     /**< 0 = one per core */
    uint64_t seed;
    uint32_t composite_mode;   /**< DLLS_COMPOSITE_* */
    uint32_t reserved;         /**< must be 0 */
    dlls_progress_fn progress; /**< [optional] called on the calling thread, per tile */
    void *progress_user;
    /** [optional] E(p): DLLS_PIXEL_RGB_F32 or RGBA_F32, linear; Î_c = 1 means E = 1 at an
     * unshadowed white-gel centre. */
    const dlls_image_view *irradiance;
    /** [optional] the lit design: DLLS_PIXEL_RGBA_F32 (linear) or DLLS_PIXEL_RGBA8_SRGB. */
    const dlls_image_view *composite;
} dlls_render_request;

/** What a call did, counted (since 1.1). Tiles are 32 x 32 output pixels. */
typedef struct dlls_work_counters {
    uint64_t tiles_shaded;     /**< tiles inside the light's footprint */
    uint64_t tiles_skipped;    /**< tiles outside it: written as zero light, no work */
    uint64_t shadow_tiles;     /**< tiles inside some object's shadow sweep (cumulative) */
    uint64_t hard_passes;      /**< hard-shadow passes added */
    uint64_t shadow_sweeps;    /**< per-object sheared sweep tables built */
    uint64_t shadow_rays;      /**< exact shadow-ray queries */
    uint64_t penumbra_pixels;  /**< pixels that received per-pixel penumbra samples */
    uint64_t penumbra_samples; /**< those samples */
    uint64_t rasterizations;   /**< SVG rasterizations (occluder masks, art layers) */
    uint64_t gel_filterings;   /**< gel resampled onto the pixel grid (unshadowed light) */
    uint64_t blur_filterings;  /**< of those, convolved with the blur ellipse (0 without blur) */
} dlls_work_counters;

typedef struct dlls_render_stats {
    uint32_t struct_size; /**< sizeof(dlls_render_stats) */
    uint32_t samples;     /**< reference: most samples per pixel; final: per penumbra pixel */
    uint64_t pixels;      /**< pixels rendered */
    double gel_height;    /**< z_g used */
    /** since 1.1 */
    uint32_t pass;             /**< progressive: passes since the accumulator last reset */
    uint32_t hard_passes;      /**< hard-shadow passes in the estimate */
    uint32_t penumbra_samples; /**< most per-pixel penumbra samples in the estimate */
    dlls_bool converged;       /**< progressive: further passes would change nothing */
    double estimated_error;    /**< largest per-tile RMS error estimate in penumbrae (E units);
                                  reference: the largest per-pixel standard error estimate */
    dlls_work_counters work;
} dlls_render_stats;

typedef struct dlls_render_v1 {
    /** [reentrant] Renders request->window into the request's buffers (at least one). gel may
     * be NULL (white). stats is [optional]. On failure the buffers' contents are unspecified.
     * Fails with DLLS_ERR_INVALID_ARGUMENT when an object reaches the gel (the message names
     * it), DLLS_ERR_LIMIT beyond the pixel budget, DLLS_ERR_CANCELLED when progress asked. */
    dlls_result(DLLS_ABI *render)(dlls_instance inst, dlls_scene scene,
                                  const dlls_light_params *light, dlls_gel gel,
                                  const dlls_render_request *request, dlls_render_stats *stats);
} dlls_render_v1;

/** "dlls.progressive/1" (since 1.1): refinement into an accumulation state the host owns.
 *
 * An accumulator caches what a light gesture does not change (the filtered gel, hard-shadow
 * passes, penumbra samples, per scene, light, gel and view) and accumulates passes. Each
 * render_pass call adds one bounded pass and writes the current estimate into the request's
 * buffers, so a host can show every pass and stop at any time. When the scene, light, gel or
 * view differ from the previous call, only what they invalidate is dropped: a shadow-handle
 * drag keeps the filtered gel and the occluder masks; a rect drag under a distant emitter
 * keeps the hard-shadow passes.
 *
 * request->quality is the ceiling: DRAFT and PREVIEW converge after one pass; FINAL refines
 * penumbrae to 64 samples per pixel (32 without blur); REFERENCE until every penumbra tile's
 * error estimate is below 1/4 of an 8-bit level, or request->samples (default 1024 / 256). */
#define DLLS_PROGRESSIVE_ID "dlls.progressive/1"

typedef struct dlls_accumulator_t *dlls_accumulator;

typedef struct dlls_progressive_v1 {
    /** [any-thread] *out is [transfer: release with accumulator_destroy]. */
    dlls_result(DLLS_ABI *accumulator_create)(dlls_instance inst, dlls_accumulator *out);
    /** [any-thread] NULL and already-destroyed handles are ignored. */
    void(DLLS_ABI *accumulator_destroy)(dlls_accumulator accumulator);
    /** [object-serial] (per accumulator) One pass, as
     * render() otherwise (same buffers, same errors). stats->pass, converged and
     * estimated_error describe the refinement. */
    dlls_result(DLLS_ABI *render_pass)(dlls_instance inst, dlls_accumulator accumulator,
                                       dlls_scene scene, const dlls_light_params *light,
                                       dlls_gel gel, const dlls_render_request *request,
                                       dlls_render_stats *stats);
} dlls_progressive_v1;

/** "dlls.render/2" and "dlls.progressive/2" (since 1.6): dlls.render/1 and dlls.progressive/1
 * for a set of lights (dlls_light_set.h). The request, buffers, stats and errors are as there;
 * stats->work sums the lights' counters, stats->gel_height is the first light's (0 without
 * lights), hard_passes sums the lights' and converged is every light's. A light that reaches
 * DLLS_ERR_INVALID_ARGUMENT names its index ("lights[1]: ...").
 * An accumulator serves either version; with progressive/2 a gesture on one light re-renders
 * only that light (the others' passes and samples stay cached, matched by name). */
#define DLLS_RENDER_V2_ID "dlls.render/2"
#define DLLS_PROGRESSIVE_V2_ID "dlls.progressive/2"

typedef struct dlls_render_v2 {
    /** [reentrant] As dlls.render/1's render, for every light of the set. */
    dlls_result(DLLS_ABI *render)(dlls_instance inst, dlls_scene scene,
                                  const dlls_light_set *lights,
                                  const dlls_render_request *request, dlls_render_stats *stats);
} dlls_render_v2;

typedef struct dlls_progressive_v2 {
    /** [any-thread] As dlls.progressive/1's. */
    dlls_result(DLLS_ABI *accumulator_create)(dlls_instance inst, dlls_accumulator *out);
    /** [any-thread] As dlls.progressive/1's. */
    void(DLLS_ABI *accumulator_destroy)(dlls_accumulator accumulator);
    /** [object-serial] (per accumulator) One bounded pass over the set; the lights still
     * refining share its time budget. */
    dlls_result(DLLS_ABI *render_pass)(dlls_instance inst, dlls_accumulator accumulator,
                                       dlls_scene scene, const dlls_light_set *lights,
                                       const dlls_render_request *request,
                                       dlls_render_stats *stats);
} dlls_progressive_v2;

typedef struct dlls_image_io_v1 {
    /** [any-thread] Writes pixels to path: ".png" (8-bit sRGB; float input is encoded) or
     * ".exr" (float, linear). Written to a temporary file beside path and renamed, so path is
     * never left partial or clobbered on failure. */
    dlls_result(DLLS_ABI *write)(dlls_instance inst, const char *path,
                                 const dlls_image_view *pixels);
} dlls_image_io_v1;

/** "dlls.image-io/2" (since 1.5): dlls.image-io/1 plus how the file is written. */
#define DLLS_IMAGE_IO_V2_ID "dlls.image-io/2"

typedef struct dlls_image_write_options {
    uint32_t struct_size;      /**< sizeof(dlls_image_write_options) */
    uint32_t bits_per_channel; /**< PNG: 8 (0: 8) or 16, sRGB-encoded; EXR: 0 or 32 (float) */
    double dots_per_inch;      /**< > 0: the resolution the file records (PNG pHYs, EXR); 0: none */
} dlls_image_write_options;

typedef struct dlls_image_io_v2 {
    /** [any-thread] As dlls.image-io/1's. */
    dlls_result(DLLS_ABI *write)(dlls_instance inst, const char *path,
                                 const dlls_image_view *pixels);
    /** [any-thread] As write, with options ([optional]: NULL writes as write does). */
    dlls_result(DLLS_ABI *write_with)(dlls_instance inst, const char *path,
                                      const dlls_image_view *pixels,
                                      const dlls_image_write_options *options);
} dlls_image_io_v2;

/** "dlls.image-stream/1" (since 1.1): an image written tile by tile, for renders larger than
 * one call's pixel budget, in bounded memory. The file appears at `path` only when close()
 * commits with every tile written; until then (and on any failure) it lives in a temporary
 * file beside `path` that close() removes: `path` is never partial or clobbered.
 *   .exr         float RGB (linear), from DLLS_PIXEL_RGB_F32 or RGBA_F32 tiles
 *   .tif, .tiff  8-bit RGBA (sRGB) from RGBA8_SRGB tiles, or float RGB from float tiles */
#define DLLS_IMAGE_STREAM_ID "dlls.image-stream/1"

typedef struct dlls_image_stream_t *dlls_image_stream;

typedef struct dlls_image_stream_v1 {
    /** [any-thread] tile_size: 16..4096, a multiple of 16. format: the DLLS_PIXEL_* of every
     * tile to come. *out is [transfer: release with close]. */
    dlls_result(DLLS_ABI *open)(dlls_instance inst, const char *path, int32_t width, int32_t height,
                                int32_t tile_size, uint32_t format, dlls_image_stream *out);
    /** [object-serial] (one thread per stream at a time) The tile with top-left pixel (x, y), both
     * multiples of tile_size; the view is tile_size square, clipped at the right and bottom edges.
     * Any order, each tile once. */
    dlls_result(DLLS_ABI *write_tile)(dlls_instance inst, dlls_image_stream stream, int32_t x,
                                      int32_t y, const dlls_image_view *tile);
    /** [any-thread] Always releases the stream. commit = DLLS_TRUE renames the finished file
     * into place (DLLS_ERR_INVALID_ARGUMENT, and nothing at path, if tiles are missing);
     * DLLS_FALSE discards it. */
    dlls_result(DLLS_ABI *close)(dlls_instance inst, dlls_image_stream stream, dlls_bool commit);
} dlls_image_stream_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_RENDER_H */
