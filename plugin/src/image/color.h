// color.h: sRGB <-> linear light, and Cairo's premultiplied 8-bit pixels as linear floats.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"

namespace dlls {

// The IEC 61966-2-1 transfer functions (what OpenImageIO's "sRGB" colour space applies).
float srgbToLinear(float encoded);
float linearToSrgb(float linear);
uint8_t linearToSrgb8(float linear);

// A Cairo ARGB32 surface (premultiplied, sRGB-encoded) as linear premultiplied RGBA floats.
std::vector<float> linearRgbaFromCairo(cairo_surface_t *surface);

// Rasterizes with draw(cairo_t *) into a w x h ARGB32 surface; returns linear premultiplied
// RGBA. Throws Error(OutOfMemory) when Cairo cannot allocate the surface.
template <class Draw>
std::vector<float> rasterizeLinearRgba(int w, int h, Draw &&draw) {
    cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(surface);
        throw Error(ErrorCode::OutOfMemory, "cannot allocate a " + std::to_string(w) + " x " +
                                                std::to_string(h) + " raster");
    }
    cairo_t *cr = cairo_create(surface);
    try {
        draw(cr);
    } catch (...) {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
        throw;
    }
    cairo_destroy(cr);
    std::vector<float> rgba = linearRgbaFromCairo(surface);
    cairo_surface_destroy(surface);
    return rgba;
}

}  // namespace dlls
