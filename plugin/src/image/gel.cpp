#include "image/gel.h"

#include <OpenImageIO/imageio.h>
#include <gio/gio.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/vector_clones.h"
#include "image/color.h"

namespace dlls {

Gel::Gel(int width, int height, std::vector<float> rgb)
    : width_(width), height_(height), rgb_(std::move(rgb)) {
    if (width <= 0 || height <= 0 || rgb_.size() != size_t(width) * height * 3)
        throw Error(ErrorCode::InvalidArgument, "gel: inconsistent image size");
    for (float &v : rgb_)
        if (!std::isfinite(v) || v < 0) v = 0;  // a transmission is finite and non-negative
}

namespace {

// Where a point of the unit square reads: its first texel (a float offset), the steps to the
// texels right of and below it (0 at the last column or row: edge clamp) and the bilinear
// weights, for texel centres at (i + 1/2) / W.
struct Taps {
    int32_t first, right, down;
    float fx, fy;
};

inline Taps tapsAt(double ux, double uy, int width, int height) {
    const double w = width, h = height;
    // (min/max by value rather than std::clamp's references, which keep the loops from
    // vectorizing.)
    const double x = std::max(0.0, std::min(ux * w - 0.5, w - 1));
    const double y = std::max(0.0, std::min(uy * h - 0.5, h - 1));
    const int i0 = std::min(int(x), width - 1), j0 = std::min(int(y), height - 1);
    Taps t;
    t.fx = float(x - i0);
    t.fy = float(y - j0);
    t.first = (j0 * width + i0) * 3;
    t.right = i0 + 1 < width ? 3 : 0;
    t.down = j0 + 1 < height ? width * 3 : 0;
    return t;
}

inline Rgb blend(const float *rgb, const Taps &t) {
    const float *a = rgb + t.first, *b = a + t.right, *c = a + t.down, *d = c + t.right;
    Rgb out;
    for (int ch = 0; ch < 3; ++ch) {
        const float top = a[ch] + (b[ch] - a[ch]) * t.fx;
        const float bottom = c[ch] + (d[ch] - c[ch]) * t.fx;
        out[size_t(ch)] = top + (bottom - top) * t.fy;
    }
    return out;
}

// (Non-short-circuit, so the loops that use it stay branch free.)
inline bool onGel(double x, double y) {
    return (x >= 0) & (x <= 1) & (y >= 0) & (y <= 1);
}

}  // namespace

Rgb Gel::sample(Point2 u) const {
    if (!onGel(u.x, u.y)) return {0, 0, 0};
    return blend(rgb_.data(), tapsAt(u.x, u.y, width_, height_));
}

DLLS_VECTOR_CLONES void Gel::sample(int count, const double *x, const double *y, const bool *active,
                                    Rgb *out) const {
    count = std::min(count, kColumns);
    // The index arithmetic of all points first, as columns so that it vectorizes (points
    // beside the gel, NaN included, index texel 0 and are not read).
    int32_t first[kColumns], right[kColumns], down[kColumns];
    float fx[kColumns], fy[kColumns];
    const int width = width_, height = height_;
    for (int k = 0; k < count; ++k) {
        const bool inside = onGel(x[k], y[k]);
        const Taps t = tapsAt(inside ? x[k] : 0, inside ? y[k] : 0, width, height);
        first[k] = t.first;
        right[k] = t.right;
        down[k] = t.down;
        fx[k] = t.fx;
        fy[k] = t.fy;
    }
    for (int k = 0; k < count; ++k)
        if (active[k])
            out[k] = onGel(x[k], y[k])
                         ? blend(rgb_.data(), {first[k], right[k], down[k], fx[k], fy[k]})
                         : Rgb{0, 0, 0};
}

Rgb Gel::mean() const {
    double sum[3] = {0, 0, 0};
    for (size_t i = 0; i < rgb_.size(); ++i) sum[i % 3] += rgb_[i];
    const double n = double(width_) * height_;
    return {float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)};
}

namespace {

std::shared_ptr<const Gel> loadSvgGel(const std::string &path, int resolution) {
    GError *error = nullptr;
    GFile *file = g_file_new_for_path(path.c_str());
    RsvgHandle *handle =
        rsvg_handle_new_from_gfile_sync(file, RSVG_HANDLE_FLAGS_NONE, nullptr, &error);
    g_object_unref(file);
    if (!handle) {
        const std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        throw Error(ErrorCode::Parse, "cannot read gel " + path + ": " + message);
    }
    gboolean hw, hh, hv;
    RsvgLength lw, lh;
    RsvgRectangle vb;
    rsvg_handle_get_intrinsic_dimensions(handle, &hw, &lw, &hh, &lh, &hv, &vb);
    double w = 0, h = 0;
    if (hv) {
        w = vb.width;
        h = vb.height;
    } else if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &w, &h)) {
        g_object_unref(handle);
        throw Error(ErrorCode::Parse, "gel " + path + " has no size");
    }
    if (!(w > 0 && h > 0)) {
        g_object_unref(handle);
        throw Error(ErrorCode::Parse, "gel " + path + " has an empty size");
    }
    const double s = resolution / std::max(w, h);
    const int width = std::max(1, int(std::lround(w * s))),
              height = std::max(1, int(std::lround(h * s)));
    std::vector<float> rgba;
    try {
        rgba = rasterizeLinearRgba(width, height, [&](cairo_t *cr) {
            const RsvgRectangle viewport{0, 0, double(width), double(height)};
            if (!rsvg_handle_render_document(handle, cr, &viewport, &error)) {
                const std::string message = error ? error->message : "unknown error";
                if (error) g_error_free(error);
                throw Error(ErrorCode::Parse, "cannot render gel " + path + ": " + message);
            }
        });
    } catch (...) {
        g_object_unref(handle);
        throw;
    }
    g_object_unref(handle);
    std::vector<float> rgb(size_t(width) * height * 3);
    for (size_t p = 0; p < size_t(width) * height; ++p)
        for (int c = 0; c < 3; ++c) rgb[p * 3 + c] = rgba[p * 4 + c];  // premultiplied
    return std::make_shared<Gel>(width, height, std::move(rgb));
}

}  // namespace

std::shared_ptr<const Gel> Gel::load(const std::string &path, int svgResolution) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw Error(ErrorCode::Io, "cannot read gel " + path + ": no such file");
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".svg") return loadSvgGel(path, svgResolution);

    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        (void)OIIO::geterror();
        throw Error(ErrorCode::Parse, "cannot read gel " + path + ": not a readable image");
    }
    const OIIO::ImageSpec spec = input->spec();
    // Check the header ourselves: OIIO 2.4's own limits are enforced by its TIFF reader only.
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxGelSide ||
        spec.height > kMaxGelSide || int64_t(spec.width) * spec.height > kMaxGelPixels)
        throw Error(ErrorCode::Limit, "gel " + path + " is " + std::to_string(spec.width) + " x " +
                                          std::to_string(spec.height) +
                                          " pixels; the limit is 64 Mpx and 32768 per side");
    // A volume (depth > 1, e.g. a DDS 3-D texture) would be read depth times over the buffer.
    if (spec.depth != 1)
        throw Error(ErrorCode::Unsupported, "gel " + path + " is a volume (depth " +
                                                std::to_string(spec.depth) +
                                                "); a gel is a 2-D image");
    if (spec.nchannels < 1 || spec.nchannels > 4)
        throw Error(ErrorCode::Unsupported,
                    "gel " + path + " has " + std::to_string(spec.nchannels) + " channels");
    // 8- and 16-bit integer files carry sRGB-encoded colour; float files are linear.
    const std::string colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    const bool isSrgb =
        colorSpace == "sRGB" || (colorSpace.empty() && !spec.format.is_floating_point());
    const int nc = spec.nchannels;
    const int alpha =
        spec.alpha_channel >= 0 ? spec.alpha_channel : (nc == 2 || nc == 4 ? nc - 1 : -1);
    std::vector<float> pixels(size_t(spec.width) * spec.height * nc);
    if (!input->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, pixels.data())) {
        const std::string why = input->geterror();
        (void)OIIO::geterror();
        throw Error(ErrorCode::Parse, "cannot read gel " + path + ": " + why);
    }
    input->close();
    std::vector<float> rgb(size_t(spec.width) * spec.height * 3);
    // OIIO hands back associated (premultiplied) alpha: decode colour unpremultiplied, then
    // multiply the transmission by alpha.
    for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p) {
        const float *px = &pixels[p * nc];
        const float a = alpha >= 0 ? std::clamp(px[alpha], 0.0f, 1.0f) : 1.0f;
        for (int c = 0; c < 3; ++c) {
            const int channel = nc >= 3 ? c : 0;  // grey gels
            float v = px[channel];
            if (isSrgb) {
                const float straight = a > 0 ? v / a : 0.0f;
                v = srgbToLinear(straight) * a;
            }
            rgb[p * 3 + c] = v;
        }
    }
    return std::make_shared<Gel>(spec.width, spec.height, std::move(rgb));
}

}  // namespace dlls
