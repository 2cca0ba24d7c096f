// gel.h: the lighting gel's transmission, linear RGB with alpha already multiplied in.
//
// Lookup convention (docs/design.md, "Conventions"): texel (i, j) of a W x H image covers
// u in [i/W, (i+1)/W] x [j/H, (j+1)/H]; row 0 is the top of the rectangle (toward -y).
// Values are bilinear between texel centres, clamped to the edge texels inside the unit
// square, and exactly 0 outside it (no light passes beside the gel).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/rgb.h"
#include "io/confined_file.h"

namespace dlls {

class Gel {
  public:
    // width x height texels of linear RGB transmission (alpha multiplied in).
    Gel(int width, int height, std::vector<float> rgb);

    // Reads a gel file the host names: PNG, JPEG, EXR (OpenImageIO's reader for the format the
    // magic bytes say, after io/image_header.h checked the header; 8/16-bit files are
    // sRGB-decoded) or SVG (the scene's safety pass, then librsvg, rasterized at
    // svgResolution texels on the long side). Other formats are refused. Throws Error.
    static std::shared_ptr<const Gel> load(const std::string &path, int svgResolution = 1024);
    // The gel a document embeds: the data: URL of the element with id `id` in `svg` (a stored
    // light's gel "#id"), decoded and checked as a gel file. Throws Error.
    static std::shared_ptr<const Gel> loadEmbedded(std::span<const uint8_t> svg,
                                                   const std::string &id, int svgResolution = 1024);
    // The gel a document names (a stored light's path): read only inside `confinement`.
    static std::shared_ptr<const Gel> loadStored(const std::string &reference,
                                                 const Confinement &confinement,
                                                 int svgResolution = 1024);

    Rgb sample(Point2 u) const;
    // sample() at count points (x[k], y[k]) with active[k] set (count <= kColumns): the index
    // arithmetic of all of them in one loop (it vectorizes), then the texel reads. Bit for bit
    // the same as sample().
    static constexpr int kColumns = 16;
    void sample(int count, const double *x, const double *y, const bool *active, Rgb *out) const;
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<float> &texels() const { return rgb_; }
    Rgb mean() const;
    float peak() const { return peak_; }  // the largest texel value (0 for a black gel)
    // What caches key this gel by (core/generation.h): never another gel's, even at its address.
    uint64_t id() const { return id_; }

  private:
    int width_, height_;
    std::vector<float> rgb_;
    float peak_ = 0;
    uint64_t id_;
};

// Limits for untrusted gels (a gel is filtered to the canvas; 16 Mpx is beyond any view).
inline constexpr int64_t kMaxGelPixels = int64_t(1) << 24;  // 16 Mpx
inline constexpr int kMaxGelSide = 16384;
inline constexpr size_t kMaxGelFileBytes = size_t(256) << 20;
// The largest transmission a texel keeps (half float's largest value); above it is clamped.
inline constexpr float kMaxGelValue = 65504.0f;

}  // namespace dlls
