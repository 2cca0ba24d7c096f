// composite.h: the lit design, in linear light (docs/design.md, "Conventions").
//
//   backdrop = flat art over the canvas background
//   lit      = backdrop * (ambient + (1 - ambient) E)   per channel (ambient is an RGB fraction)
//   raised objects painted over it in document order, unlit, or (lightArt) each multiplied by
//   the irradiance at its own top, shadowed by taller objects.
//
// A pixel's E is the mean over its area, and an opaque object resting on the canvas makes E
// zero where it covers the pixel (coverage c): E = (1 - c) E_visible. The visible canvas
// then weighs (1 - a) E_visible = (1 - a) / (1 - c) E, so an edge pixel is lit on its
// uncovered part instead of being darkened by the coverage twice.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/pixel_grid.h"
#include "core/rgb.h"
#include "image/cairo_image.h"
#include "scene/scene.h"

namespace dlls {

// The irradiance at the top of raised object `object` (at height h) over pixel (i, j): the sum
// over a light set's lights that reach it (lightArt).
using TopIrradiance =
    std::function<Rgb(const PixelGrid &grid, int64_t i, int64_t j, double height, size_t object)>;

struct CompositeOptions {
    RgbFactor ambient{0.2, 0.2, 0.2};
    bool lightArt = false;
    // The light alone, to multiply over the design as a host draws it: the composite of a
    // white canvas and of every raised object painted white at its own coverage (its art's
    // alpha), lit as lightArt lights them.
    bool lightMap = false;
    Rgb background{1, 1, 1};  // linear
};

// The art of a window, rasterized once per scene and view and reused by every light, as Cairo
// drew it (premultiplied sRGB bytes, 9 bytes per pixel; decoded per row while compositing): the
// flat art, and all raised objects composited in document order over transparent ("over" is
// associative); the coverage of the opaque objects resting on the canvas, when there are any.
struct ArtLayers {
    int width = 0, height = 0;
    std::unique_ptr<CairoImage> flat, raised;
    std::unique_ptr<CairoImage> resting;  // A8; null: nothing rests on the canvas
    Rgb background{1, 1, 1};              // linear
};
ArtLayers rasterizeArtLayers(const Scene &scene, const PixelGrid &grid, int x0, int y0, int x1,
                             int y1, const Rgb &background);

// Per row j of the window, 4 floats per pixel (linear RGBA, alpha 1):
//   raised + backdrop ((1 - alpha) ambient + w (1 - ambient) E),  w = min(1, (1 - alpha) / (1 - c))
// with alpha the raised objects' and c the resting coverage (backdrop = flat art over the
// background), handed to rowOut(j, row) from the worker threads (each row once, any order).
// Irradiance rows are rowFloats apart.
void compositeUnderArt(const ArtLayers &layers, const float *irradiance, int64_t rowFloats,
                       const RgbFactor &ambient,
                       const std::function<void(int, const float *)> &rowOut, int threads);

// irradiance: the window's E (RGB, 3 floats per pixel, row-major). out: RGBA linear,
// straight alpha = 1, 4 floats per pixel, row-major. topIrradiance is used only with lightArt.
void compositeWindow(const Scene &scene, const PixelGrid &grid, int x0, int y0, int x1, int y1,
                     const float *irradiance, const TopIrradiance &topIrradiance,
                     const CompositeOptions &options, float *out, int threads);

}  // namespace dlls
