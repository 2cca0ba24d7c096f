// color.h: sRGB <-> linear light, and Cairo's premultiplied 8-bit pixels as linear floats.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <vector>

namespace dlls {

// The IEC 61966-2-1 transfer functions (what OpenImageIO's "sRGB" colour space applies).
float srgbToLinear(float encoded);
float linearToSrgb(float linear);
uint8_t linearToSrgb8(float linear);

// A Cairo ARGB32 surface (premultiplied, sRGB-encoded) as linear premultiplied RGBA floats.
std::vector<float> linearRgbaFromCairo(cairo_surface_t *surface);

}  // namespace dlls
