#include "composite/composite.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/deep_stack.h"
#include "core/error.h"
#include "core/parallel.h"
#include "image/color.h"

namespace dlls {

namespace {

// (A tinted object lets light through: it darkens nothing by covering it.)
bool restsOnCanvas(const SceneObject &o) {
    return o.elevation <= 0 && o.opacity >= 1 && !o.tinted;
}

bool anyRests(const Scene &scene) {
    return std::any_of(scene.objects().begin(), scene.objects().end(), restsOnCanvas);
}

// The shapes of the opaque objects that rest on the canvas (whose E is zero under them).
void drawResting(const Scene &scene, const PixelGrid &grid, int x0, int y0, cairo_t *cr) {
    for (size_t index = 0; index < scene.objects().size(); ++index)
        if (restsOnCanvas(scene.objects()[index])) scene.drawObjectShape(index, cr, grid, x0, y0);
}

// Their coverage of the window, one float per pixel.
std::vector<float> restingCoverage(const Scene &scene, const PixelGrid &grid, int x0, int y0, int w,
                                   int h) {
    if (!anyRests(scene)) return std::vector<float>(size_t(w) * h, 0.0f);
    return rasterizeCoverage(w, h, [&](cairo_t *cr) { drawResting(scene, grid, x0, y0, cr); });
}

// What E is multiplied by to light the visible part of a pixel whose resting coverage is c:
// 1 / (1 - c), or 0 where the pixel is all but covered (its canvas then weighs nothing).
float visibleFactor(float c) {
    return c >= 1 - 1e-2f ? 0 : 1 / (1 - c);
}

}  // namespace

ArtLayers rasterizeArtLayers(const Scene &scene, const PixelGrid &grid, int x0, int y0, int x1,
                             int y1, const Rgb &background) {
    ArtLayers layers;
    layers.width = x1 - x0;
    layers.height = y1 - y0;
    layers.background = background;
    layers.flat = std::make_unique<CairoImage>(CAIRO_FORMAT_ARGB32, layers.width, layers.height);
    layers.flat->draw([&](cairo_t *cr) { scene.drawFlat(cr, grid, x0, y0); });
    layers.raised = std::make_unique<CairoImage>(CAIRO_FORMAT_ARGB32, layers.width, layers.height);
    layers.raised->draw([&](cairo_t *cr) {
        runOnDeepStack([&] {  // once for all objects
            for (size_t index = 0; index < scene.objects().size(); ++index)
                scene.drawObject(index, cr, grid, x0, y0);
        });
    });
    if (anyRests(scene)) {
        layers.resting = std::make_unique<CairoImage>(CAIRO_FORMAT_A8, layers.width, layers.height);
        layers.resting->draw([&](cairo_t *cr) { drawResting(scene, grid, x0, y0, cr); });
    }
    return layers;
}

void compositeUnderArt(const ArtLayers &layers, const float *irradiance, int64_t rowFloats,
                       const RgbFactor &ambient,
                       const std::function<void(int, const float *)> &rowOut, int threads) {
    const int w = layers.width;
    const float a[3] = {float(ambient[0]), float(ambient[1]), float(ambient[2])};
    const float b[3] = {float(1 - ambient[0]), float(1 - ambient[1]), float(1 - ambient[2])};
    const PremultipliedDecode &decode = premultipliedDecode();
    const Rgb &background = layers.background;
    parallelTiles(
        {0, 0, 1, layers.height}, 16, threads,
        [&](const TileWindow &t) {
            std::vector<float> out(size_t(w) * 4);
            for (int j = t.y0; j < t.y1; ++j) {
                const float *e = irradiance + int64_t(j) * rowFloats;
                const auto *flat = reinterpret_cast<const uint32_t *>(
                    layers.flat->data() + size_t(j) * layers.flat->stride());
                const auto *raised = reinterpret_cast<const uint32_t *>(
                    layers.raised->data() + size_t(j) * layers.raised->stride());
                const uint8_t *resting =
                    layers.resting ? layers.resting->data() + size_t(j) * layers.resting->stride()
                                   : nullptr;
                for (int i = 0; i < w; ++i) {
                    float f[4], r[4];
                    linearFromArgb(decode, flat[i], f);
                    linearFromArgb(decode, raised[i], r);
                    // (1 - a) of the canvas shows, lit by E / (1 - c).
                    const float visible = 1 - r[3];
                    const float c = resting ? resting[i] / 255.0f : 0.0f;
                    const float weight = std::min(1.0f, visible * visibleFactor(c));
                    float *o = &out[size_t(i) * 4];
                    for (int k = 0; k < 3; ++k) {
                        const float backdrop = f[k] + (1 - f[3]) * background[k];
                        o[k] = r[k] + backdrop * (visible * a[k] + weight * b[k] * e[i * 3 + k]);
                    }
                    o[3] = 1;
                }
                rowOut(j, out.data());
            }
        },
        nullptr);
}

void compositeWindow(const Scene &scene, const PixelGrid &grid, int x0, int y0, int x1, int y1,
                     const float *irradiance, const TopIrradiance &topIrradiance,
                     const CompositeOptions &options, float *out, int threads) {
    const int w = x1 - x0, h = y1 - y0;
    const RgbFactor &ambient = options.ambient;
    // (A light map lights a white canvas: no flat art to draw.)
    const std::vector<float> flat =
        options.lightMap
            ? std::vector<float>()
            : rasterizeLinearRgba(w, h, [&](cairo_t *cr) { scene.drawFlat(cr, grid, x0, y0); });
    // E on the visible canvas: E / (1 - c) under the resting objects' edges (the objects'
    // "over" below then keeps 1 - alpha of it).
    const std::vector<float> resting = restingCoverage(scene, grid, x0, y0, w, h);
    for (size_t p = 0; p < size_t(w) * h; ++p) {
        const float a = options.lightMap ? 1 : flat[p * 4 + 3];
        const float unhidden = visibleFactor(resting[p]);
        for (int c = 0; c < 3; ++c) {
            const float backdrop =
                options.lightMap ? 1 : flat[p * 4 + c] + (1 - a) * options.background[c];
            const float m = float(ambient[c] + (1 - ambient[c]) * irradiance[p * 3 + c] * unhidden);
            out[p * 4 + c] = backdrop * m;
        }
        out[p * 4 + 3] = 1;
    }

    for (size_t index = 0; index < scene.objects().size(); ++index) {
        const SceneObject &object = scene.objects()[index];
        // The object's pixels within the window, clamped in floating point first (an origin or
        // scale far from the object would overflow the conversion).
        auto pixel = [&](double canvas, double origin, int lo, int hi, double round) {
            const double v = round < 0 ? std::floor((canvas - origin) * grid.scale) - 1
                                       : std::ceil((canvas - origin) * grid.scale) + 1;
            return std::isnan(v) ? lo : int(std::clamp(v, double(lo), double(hi)));
        };
        const Rect &ob = object.bounds;
        const int bx0 = pixel(ob.x, grid.origin.x, x0, x1, -1);
        const int by0 = pixel(ob.y, grid.origin.y, y0, y1, -1);
        const int bx1 = pixel(ob.x + ob.width, grid.origin.x, x0, x1, 1);
        const int by1 = pixel(ob.y + ob.height, grid.origin.y, y0, y1, 1);
        if (bx0 >= bx1 || by0 >= by1) continue;
        const int bw = bx1 - bx0, bh = by1 - by0;
        const std::vector<float> art = rasterizeLinearRgba(
            bw, bh, [&](cairo_t *cr) { scene.drawObject(index, cr, grid, bx0, by0); });
        parallelTiles(
            {bx0, by0, bx1, by1}, 32, threads,
            [&](const TileWindow &t) {
                for (int j = t.y0; j < t.y1; ++j) {
                    for (int i = t.x0; i < t.x1; ++i) {
                        const float *a = &art[(size_t(j - by0) * bw + (i - bx0)) * 4];
                        if (a[3] <= 0) continue;
                        Rgb m{1, 1, 1};
                        if (options.lightArt) {
                            const Rgb e = topIrradiance(grid, i, j, object.top(), index);
                            for (int c = 0; c < 3; ++c)
                                m[c] = float(ambient[c] + (1 - ambient[c]) * e[c]);
                        }
                        float *o = &out[(size_t(j - y0) * w + (i - x0)) * 4];
                        for (int c = 0; c < 3; ++c)
                            o[c] = (options.lightMap ? a[3] : a[c]) * m[c] + (1 - a[3]) * o[c];
                    }
                }
            },
            nullptr);
    }
}

}  // namespace dlls
