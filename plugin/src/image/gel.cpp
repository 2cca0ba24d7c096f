#include "image/gel.h"

#include <gio/gio.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include "core/ascii.h"
#include "core/deep_stack.h"
#include "core/error.h"
#include "core/generation.h"
#include "core/vector_clones.h"
#include "image/color.h"
#include "image/image_codecs.h"
#include "image/png_file.h"
#include "io/image_header.h"
#include "svg/svg_safety.h"
#include "svg/svg_xml.h"

namespace dlls {

Gel::Gel(int width, int height, std::vector<float> rgb)
    : width_(width), height_(height), rgb_(std::move(rgb)), id_(nextGeneration()) {
    if (width <= 0 || height <= 0 || rgb_.size() != size_t(width) * height * 3)
        throw Error(ErrorCode::InvalidArgument, "gel: inconsistent image size");
    // A transmission is finite, non-negative and at most kMaxGelValue (an HDR cookie may
    // exceed 1; a corrupt file's garbage must not overflow the irradiance).
    for (float &v : rgb_) v = std::isfinite(v) && v > 0 ? std::min(v, kMaxGelValue) : 0.0f;
    for (float v : rgb_) peak_ = std::max(peak_, v);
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

DLLS_MEMBER_VECTOR_CLONES void Gel::sample(int count, const double *x, const double *y,
                                           const bool *active, Rgb *out) const {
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

struct HandleUnref {
    void operator()(RsvgHandle *h) const { g_object_unref(h); }
};

// An SVG gel: the scene's safety pass (its images read inside its own folder and inlined),
// then librsvg from memory, rasterized at `resolution` texels on the long side.
std::shared_ptr<const Gel> svgGel(std::span<const uint8_t> bytes, const std::string &name,
                                  const std::string &folder, int resolution) {
    XmlDocPtr doc = parseSvgXml(bytes);
    SvgBudget budget;
    secureSvgDocument(doc.get(), Confinement{folder, {}}, budget);
    const std::string svg = serializeXml(doc.get());
    GError *error = nullptr;
    std::unique_ptr<RsvgHandle, HandleUnref> handle(rsvg_handle_new_from_data(
        reinterpret_cast<const guint8 *>(svg.data()), gsize(svg.size()), &error));
    if (!handle) {
        const std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        throw Error(ErrorCode::Parse, "cannot read gel " + name + ": " + message);
    }
    gboolean hw, hh, hv;
    RsvgLength lw, lh;
    RsvgRectangle vb;
    rsvg_handle_get_intrinsic_dimensions(handle.get(), &hw, &lw, &hh, &lh, &hv, &vb);
    double w = 0, h = 0;
    if (hv) {
        w = vb.width;
        h = vb.height;
    } else if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h)) {
        throw Error(ErrorCode::Parse, "gel " + name + " has no size");
    }
    if (!(w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h)))
        throw Error(ErrorCode::Parse, "gel " + name + " has an empty size");
    const double s = resolution / std::max(w, h);
    const int width = int(std::clamp(std::round(w * s), 1.0, double(resolution))),
              height = int(std::clamp(std::round(h * s), 1.0, double(resolution)));
    CairoImage image(CAIRO_FORMAT_ARGB32, width, height);
    image.draw([&](cairo_t *cr) {
        const RsvgRectangle viewport{0, 0, double(width), double(height)};
        gboolean ok = false;
        runOnDeepStack(
            [&] { ok = rsvg_handle_render_document(handle.get(), cr, &viewport, &error); });
        if (!ok) {
            const std::string message = error ? error->message : "unknown error";
            if (error) g_error_free(error);
            throw Error(ErrorCode::Parse, "cannot render gel " + name + ": " + message);
        }
    });
    // Linear premultiplied colour straight from Cairo's bytes (transmission = colour x alpha).
    const PremultipliedDecode &decode = premultipliedDecode();
    std::vector<float> rgb(size_t(width) * height * 3);
    for (int j = 0; j < height; ++j) {
        const auto *row =
            reinterpret_cast<const uint32_t *>(image.data() + size_t(j) * image.stride());
        for (int i = 0; i < width; ++i) {
            float px[4];
            linearFromArgb(decode, row[i], px);
            std::copy(px, px + 3, &rgb[(size_t(j) * width + i) * 3]);
        }
    }
    return std::make_shared<Gel>(width, height, std::move(rgb));
}

// A PNG gel, decoded by libpng (loaded with Cairo: reading one loads no codecs module) after its
// header passed our checks, a row at a time into the texels.
std::shared_ptr<const Gel> pngGel(std::span<const uint8_t> bytes, const std::string &name) {
    const ImageHeader header = readImageHeader(bytes, ImageFormat::Png, "gel " + name);
    checkImageSize(header, kMaxGelSide, kMaxGelPixels, "gel " + name);
    // The texels are allocated for the size the header said (checked: at most kMaxGelSide a
    // side); the decoder must see the same.
    const int width = int(header.width), height = int(header.height);
    struct Rows {
        int width, height;
        dlls_png_info info{};
        std::vector<float> rgb;
    } rows{width, height, {}, std::vector<float>(size_t(width) * size_t(height) * 3)};
    auto begin = [](void *user, const dlls_png_info *info) {
        Rows &r = *static_cast<Rows *>(user);
        r.info = *info;
        return info->width == r.width && info->height == r.height ? 0 : 1;
    };
    // Straight alpha: the colour is sRGB-decoded as stored, then multiplied by alpha.
    auto store = [](void *user, int32_t y, const uint16_t *samples) {
        Rows &r = *static_cast<Rows *>(user);
        const int nc = r.info.channels;
        const bool hasAlpha = nc == 2 || nc == 4;
        auto value = [&](uint16_t v) {
            return r.info.bits == 8 ? float(v / 257) / 255.0f : float(v) / 65535.0f;
        };
        float *out = &r.rgb[size_t(y) * r.width * 3];
        for (int32_t i = 0; i < r.width; ++i) {
            const uint16_t *px = samples + size_t(i) * nc;
            const float a = hasAlpha ? value(px[nc - 1]) : 1.0f;
            for (int c = 0; c < 3; ++c)
                out[i * 3 + c] = a > 0 ? srgbToLinear(value(px[nc >= 3 ? c : 0])) * a : 0.0f;
        }
    };
    char why[256] = "";
    if (dlls_png_read(bytes.data(), bytes.size(), begin, store, &rows, why, sizeof why)) {
        if (rows.info.width > 0 &&
            (rows.info.width != header.width || rows.info.height != header.height))
            throw Error(ErrorCode::Parse,
                        "gel " + name + ": the decoder sees " + std::to_string(rows.info.width) +
                            " x " + std::to_string(rows.info.height) + ", the header says " +
                            std::to_string(header.width) + " x " + std::to_string(header.height));
        throw Error(ErrorCode::Parse, "cannot read gel " + name + ": " + why);
    }
    return std::make_shared<Gel>(rows.width, rows.height, std::move(rows.rgb));
}

// A JPEG or EXR gel, decoded by the codecs' reader for exactly that format from memory,
// after its header passed our checks; rows are converted band by band (no full-size float
// copy of the file's channels).
std::shared_ptr<const Gel> rasterGel(std::span<const uint8_t> bytes, ImageFormat format,
                                     const std::string &name) {
    const ImageHeader header = readImageHeader(bytes, format, "gel " + name);
    checkImageSize(header, kMaxGelSide, kMaxGelPixels, "gel " + name);
    const char *reader = format == ImageFormat::Jpeg ? "jpeg" : "openexr";
    std::string why;
    const std::unique_ptr<ImageReader> input = imageCodecs().openMemory(reader, bytes, name, why);
    if (!input) throw Error(ErrorCode::Parse, "cannot read gel " + name + ": " + why);
    const DecodedImageInfo &spec = input->info();
    // What the decoder will write must be what we checked.
    if (spec.width != header.width || spec.height != header.height)
        throw Error(ErrorCode::Parse,
                    "gel " + name + ": the decoder sees " + std::to_string(spec.width) + " x " +
                        std::to_string(spec.height) + ", the header says " +
                        std::to_string(header.width) + " x " + std::to_string(header.height));
    if (spec.depth != 1)
        throw Error(ErrorCode::Unsupported, "gel " + name + " is a volume (depth " +
                                                std::to_string(spec.depth) +
                                                "); a gel is a 2-D image");
    if (spec.channels < 1 || spec.channels > 4)
        throw Error(ErrorCode::Unsupported,
                    "gel " + name + " has " + std::to_string(spec.channels) + " channels");
    // 8- and 16-bit integer files carry sRGB-encoded colour; float files are linear.
    const bool isSrgb =
        spec.colorSpace == "sRGB" || (spec.colorSpace.empty() && !spec.floatingPoint);
    const int nc = spec.channels, w = spec.width, h = spec.height;
    const int alpha =
        spec.alphaChannel >= 0 ? spec.alphaChannel : (nc == 2 || nc == 4 ? nc - 1 : -1);
    const int band = spec.tileHeight > 0 ? spec.tileHeight * std::max(1, 64 / spec.tileHeight) : 64;
    std::vector<float> rgb(size_t(w) * h * 3), pixels(size_t(w) * band * nc);
    for (int y0 = 0; y0 < h; y0 += band) {
        const int y1 = std::min(h, y0 + band);
        if (!input->readRows(y0, y1, pixels.data(), why))
            throw Error(ErrorCode::Parse, "cannot read gel " + name + ": " + why);
        // Decoders hand back associated (premultiplied) alpha: decode colour unpremultiplied,
        // then multiply the transmission by alpha.
        for (size_t p = 0; p < size_t(w) * (y1 - y0); ++p) {
            const float *px = &pixels[p * nc];
            const float a = alpha >= 0 ? std::clamp(px[alpha], 0.0f, 1.0f) : 1.0f;
            for (int c = 0; c < 3; ++c) {
                float v = px[nc >= 3 ? c : 0];  // grey gels
                if (isSrgb) v = srgbToLinear(a > 0 ? v / a : 0.0f) * a;
                rgb[(size_t(y0) * w + p) * 3 + c] = v;
            }
        }
    }
    return std::make_shared<Gel>(w, h, std::move(rgb));
}

std::shared_ptr<const Gel> gelFromFile(std::span<const uint8_t> bytes, const std::string &path,
                                       int svgResolution) {
    const ImageFormat format = sniffImageFormat(bytes);
    switch (format) {
        case ImageFormat::Svg:
            return svgGel(bytes, path, std::filesystem::path(path).parent_path().string(),
                          svgResolution);
        case ImageFormat::Png:
            return pngGel(bytes, path);
        case ImageFormat::Jpeg:
        case ImageFormat::Exr:
            return rasterGel(bytes, format, path);
        default:
            break;
    }
    throw Error(format == ImageFormat::Unknown ? ErrorCode::Parse : ErrorCode::Unsupported,
                "cannot read gel " + path + ": it is " + formatName(format) +
                    "; gels are PNG, JPEG, EXR or SVG");
}

}  // namespace

std::shared_ptr<const Gel> Gel::load(const std::string &path, int svgResolution) {
    const std::vector<uint8_t> bytes = readBounded(path, kMaxGelFileBytes, "gel");
    return gelFromFile(bytes, path, svgResolution);
}

std::shared_ptr<const Gel> Gel::loadEmbedded(std::span<const uint8_t> svg, const std::string &id,
                                             int svgResolution) {
    const std::string name = "#" + id;
    XmlDocPtr doc = parseSvgXml(svg);
    // The element with that id (document order), and its href.
    std::vector<xmlNode *> stack{xmlDocGetRootElement(doc.get())};
    xmlNode *found = nullptr;
    while (!stack.empty() && !found) {
        xmlNode *n = stack.back();
        stack.pop_back();
        for (; n && !found; n = n->next) {
            if (n->type != XML_ELEMENT_NODE) continue;
            if (xmlAttribute(n, "id") == id) found = n;
            if (n->children) stack.push_back(n->children);
        }
    }
    if (!found) throw Error(ErrorCode::Parse, "the document has no gel " + name);
    const std::vector<std::string> hrefs = hrefsOf(found);
    const std::string url = hrefs.empty() ? "" : hrefs.front();
    if (asciiLower(std::string_view(url).substr(0, 5)) != "data:")
        throw Error(ErrorCode::Unsupported,
                    "gel " + name + " is not an embedded image (its href is not a data: URL)");
    const DataUrl data = decodeDataUrl(url, kMaxGelFileBytes, "gel " + name);
    return gelFromFile(data.bytes, name, svgResolution);
}

std::shared_ptr<const Gel> Gel::loadStored(const std::string &reference,
                                           const Confinement &confinement, int svgResolution) {
    const ConfinedFile file = readConfined(reference, confinement, kMaxGelFileBytes, "gel");
    return gelFromFile(file.bytes, file.path, svgResolution);
}

}  // namespace dlls
