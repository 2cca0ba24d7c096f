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

Rgb Gel::sample(Point2 u) const {
    if (!(u.x >= 0 && u.x <= 1 && u.y >= 0 && u.y <= 1)) return {0, 0, 0};
    const double x = std::clamp(u.x * width_ - 0.5, 0.0, double(width_ - 1));
    const double y = std::clamp(u.y * height_ - 0.5, 0.0, double(height_ - 1));
    const int i0 = std::min(int(x), width_ - 1), j0 = std::min(int(y), height_ - 1);
    const int i1 = std::min(i0 + 1, width_ - 1), j1 = std::min(j0 + 1, height_ - 1);
    const float fx = float(x - i0), fy = float(y - j0);
    const float *t00 = &rgb_[(size_t(j0) * width_ + i0) * 3];
    const float *t10 = &rgb_[(size_t(j0) * width_ + i1) * 3];
    const float *t01 = &rgb_[(size_t(j1) * width_ + i0) * 3];
    const float *t11 = &rgb_[(size_t(j1) * width_ + i1) * 3];
    Rgb out;
    for (int c = 0; c < 3; ++c) {
        const float top = t00[c] + (t10[c] - t00[c]) * fx;
        const float bottom = t01[c] + (t11[c] - t01[c]) * fx;
        out[c] = top + (bottom - top) * fy;
    }
    return out;
}

DLLS_VECTOR_CLONES void Gel::sample(int count, const double *x, const double *y, const bool *active, Rgb *out) const {
    count = std::min(count, kColumns);
    int32_t t00[kColumns], dx[kColumns], dy[kColumns];
    float fx[kColumns], fy[kColumns];
    const double w = width_, h = height_;
    for (int k = 0; k < count; ++k) {
        // As sample(): texel centres, clamped to the edge texels (points beside the gel, NaN
        // included, index texel 0 and are not read).
        const double ux = x[k] >= 0 && x[k] <= 1 ? x[k] : 0, uy = y[k] >= 0 && y[k] <= 1 ? y[k] : 0;
        const double px = std::clamp(ux * w - 0.5, 0.0, w - 1);
        const double py = std::clamp(uy * h - 0.5, 0.0, h - 1);
        const int i0 = std::min(int(px), width_ - 1), j0 = std::min(int(py), height_ - 1);
        fx[k] = float(px - i0);
        fy[k] = float(py - j0);
        t00[k] = (j0 * width_ + i0) * 3;
        dx[k] = i0 + 1 < width_ ? 3 : 0;
        dy[k] = j0 + 1 < height_ ? width_ * 3 : 0;
    }
    for (int k = 0; k < count; ++k) {
        if (!active[k]) continue;
        if (!(x[k] >= 0 && x[k] <= 1 && y[k] >= 0 && y[k] <= 1)) {
            out[k] = {0, 0, 0};
            continue;
        }
        const float *a = &rgb_[size_t(t00[k])], *b = a + dx[k], *c = a + dy[k], *d = c + dx[k];
        for (int ch = 0; ch < 3; ++ch) {
            const float top = a[ch] + (b[ch] - a[ch]) * fx[k];
            const float bottom = c[ch] + (d[ch] - c[ch]) * fx[k];
            out[k][size_t(ch)] = top + (bottom - top) * fy[k];
        }
    }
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
