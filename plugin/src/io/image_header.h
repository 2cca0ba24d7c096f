// image_header.h: what an image file is and how large it claims to be, read from its first
// bytes by us, before any decoder sees it.
//
// Decoders allocate from the header (OpenEXR its offset tables, libpng and libjpeg their rows,
// gdk-pixbuf a whole RGBA buffer): a 262-byte PNG claiming 40000 x 40000 pixels, or a 969-byte
// EXR claiming 2^30 lines, costs gigabytes before a check after open() could refuse it. So
// the formats a gel or an embedded image may be are sniffed from their magic bytes (never the
// file name), their dimensions read here and checked against the caller's caps, and only
// then is a decoder for exactly that format created.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace dlls {

enum class ImageFormat { Unknown, Png, Jpeg, Exr, Svg, Tiff, Other };

const char *formatName(ImageFormat format);

struct ImageHeader {
    ImageFormat format = ImageFormat::Unknown;
    int64_t width = 0, height = 0;
};

// The format from the magic bytes (SVG: optional BOM and whitespace, then '<' and an <svg
// element within the first 4 KiB). Tiff and Other are recognised only to be named in errors.
ImageFormat sniffImageFormat(std::span<const uint8_t> bytes);

// The header of a PNG, JPEG or EXR (width and height > 0). Throws Error(Parse) when the header
// is malformed or truncated, Error(Unsupported) for EXR files that are deep, multi-part or
// mip/rip-mapped, or tiled with tiles under 16 pixels (their offset tables would be huge).
ImageHeader readImageHeader(std::span<const uint8_t> bytes, ImageFormat format,
                            const std::string &what);

// Refuses (Error Limit) an image wider or taller than maxSide or with more than maxPixels.
void checkImageSize(const ImageHeader &header, int64_t maxSide, int64_t maxPixels,
                    const std::string &what);

}  // namespace dlls
