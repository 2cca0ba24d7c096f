/** @file
 * dlls_types.h: plain-data types shared by the interfaces. */
#ifndef DLLS_TYPES_H
#define DLLS_TYPES_H

#include "dlls_platform.h"

/** A rectangle in canvas units (SVG user units, y down), SVG rect convention. */
typedef struct dlls_rect_d {
    double x;
    double y;
    double width;
    double height;
} dlls_rect_d;

/** A half-open pixel window [x0, x1) x [y0, y1). */
typedef struct dlls_rect_i {
    int32_t x0;
    int32_t y0;
    int32_t x1;
    int32_t y1;
} dlls_rect_i;

/** Pixel formats for host-provided buffers. Values are stable. */
enum {
    DLLS_PIXEL_RGB_F32 = 1,    /**< 3 x float32, linear light */
    DLLS_PIXEL_RGBA_F32 = 2,   /**< 4 x float32, linear light, alpha 1 */
    DLLS_PIXEL_RGBA8_SRGB = 3, /**< 4 x uint8, sRGB-encoded, straight alpha */
    DLLS_PIXEL_FORCE_32BIT = 0x7FFFFFFF
};

/** A host-owned pixel buffer. row_bytes may be negative (bottom-up buffers): row j starts at
 * (uint8_t *)pixels + j * row_bytes. */
typedef struct dlls_image_view {
    void *pixels;
    int64_t row_bytes;
    int32_t width;
    int32_t height;
    uint32_t format;   /**< DLLS_PIXEL_* */
    uint32_t reserved; /**< must be 0 */
} dlls_image_view;

/** Progress report for long operations: fraction in [0, 1]. Return non-zero to cancel; the
 * operation then returns DLLS_ERR_CANCELLED. Called from the thread that made the call. */
typedef uint32_t(DLLS_ABI *dlls_progress_fn)(void *user_data, double fraction);

#endif /* DLLS_TYPES_H */
