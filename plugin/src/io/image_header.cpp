#include "io/image_header.h"

#include <cstring>

#include "core/error.h"

namespace dlls {
namespace {

uint32_t be32(const uint8_t *p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}
uint32_t be16(const uint8_t *p) {
    return uint32_t(p[0]) << 8 | p[1];
}
int32_t le32(const uint8_t *p) {
    return int32_t(uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 |
                   uint32_t(p[3]) << 24);
}

bool startsWith(std::span<const uint8_t> b, const char *magic, size_t n) {
    return b.size() >= n && std::memcmp(b.data(), magic, n) == 0;
}

[[noreturn]] void malformed(const std::string &what, const char *format, const char *why) {
    throw Error(ErrorCode::Parse, what + ": malformed " + format + " header (" + why + ")");
}

ImageHeader pngHeader(std::span<const uint8_t> b, const std::string &what) {
    // Signature, then IHDR first: length 13, "IHDR", width, height (big-endian).
    if (b.size() < 33 || be32(&b[8]) != 13 || std::memcmp(&b[12], "IHDR", 4) != 0)
        malformed(what, "PNG", "no IHDR chunk first");
    ImageHeader h{ImageFormat::Png, be32(&b[16]), be32(&b[20])};
    if (h.width == 0 || h.height == 0 || h.width > INT32_MAX || h.height > INT32_MAX)
        malformed(what, "PNG", "zero or out-of-range size");
    return h;
}

ImageHeader jpegHeader(std::span<const uint8_t> b, const std::string &what) {
    // Markers after SOI until a start-of-frame (SOF0-15 but DHT C4, JPG C8, DAC CC).
    size_t p = 2;
    while (p + 4 <= b.size()) {
        if (b[p] != 0xFF) malformed(what, "JPEG", "marker expected");
        const uint8_t marker = b[p + 1];
        if (marker == 0xFF) {  // fill byte
            ++p;
            continue;
        }
        if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
            p += 2;
            continue;
        }
        if (marker == 0xD9 || marker == 0xDA) malformed(what, "JPEG", "no frame before the scan");
        const size_t length = be16(&b[p + 2]);
        if (length < 2) malformed(what, "JPEG", "segment length");
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
            marker != 0xCC) {
            if (p + 2 + 7 > b.size() || length < 8) malformed(what, "JPEG", "truncated frame");
            ImageHeader h{ImageFormat::Jpeg, be16(&b[p + 7]), be16(&b[p + 5])};
            if (h.width == 0 || h.height == 0) malformed(what, "JPEG", "zero size");
            return h;
        }
        p += 2 + length;
    }
    malformed(what, "JPEG", "no frame");
}

ImageHeader exrHeader(std::span<const uint8_t> b, const std::string &what) {
    if (b.size() < 8) malformed(what, "EXR", "truncated");
    const uint32_t version = uint32_t(le32(&b[4]));
    if ((version & 0xFF) != 2) malformed(what, "EXR", "version");
    const bool tiled = version & 0x200, deep = version & 0x800, multipart = version & 0x1000;
    if (deep || multipart)
        throw Error(ErrorCode::Unsupported,
                    what + ": deep or multi-part EXR files are not read (a gel is one image)");
    const size_t nameCap = (version & 0x400) ? 255 : 31;
    bool haveWindow = false, haveTiles = !tiled;
    ImageHeader h{ImageFormat::Exr, 0, 0};
    size_t p = 8;
    auto readName = [&](std::string &out) {
        const size_t start = p;
        while (p < b.size() && b[p] != 0) ++p;
        if (p >= b.size() || p - start > nameCap) malformed(what, "EXR", "attribute name");
        out.assign(reinterpret_cast<const char *>(&b[start]), p - start);
        ++p;
    };
    for (;;) {
        if (p >= b.size()) malformed(what, "EXR", "truncated attributes");
        if (b[p] == 0) break;  // end of header
        std::string name, type;
        readName(name);
        readName(type);
        if (p + 4 > b.size()) malformed(what, "EXR", "attribute size");
        const int32_t size = le32(&b[p]);
        p += 4;
        if (size < 0 || size_t(size) > b.size() - p) malformed(what, "EXR", "attribute size");
        const uint8_t *v = &b[p];
        if (name == "dataWindow") {
            if (type != "box2i" || size != 16) malformed(what, "EXR", "dataWindow");
            const int64_t x0 = le32(v), y0 = le32(v + 4), x1 = le32(v + 8), y1 = le32(v + 12);
            h.width = x1 - x0 + 1;
            h.height = y1 - y0 + 1;
            haveWindow = true;
        } else if (name == "tiles") {
            if (type != "tiledesc" || size != 9) malformed(what, "EXR", "tiles");
            const int64_t tx = uint32_t(le32(v)), ty = uint32_t(le32(v + 4));
            if ((v[8] & 0x0F) != 0)
                throw Error(ErrorCode::Unsupported,
                            what + ": mip- or rip-mapped EXR files are not read");
            if (tx < 16 || ty < 16)
                throw Error(ErrorCode::Unsupported,
                            what + ": EXR tiles smaller than 16 x 16 are not read");
            haveTiles = true;
        }
        p += size_t(size);
    }
    if (!haveWindow || !haveTiles) malformed(what, "EXR", "no dataWindow or tiles");
    if (h.width <= 0 || h.height <= 0) malformed(what, "EXR", "empty dataWindow");
    return h;
}

}  // namespace

const char *formatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png:
            return "PNG";
        case ImageFormat::Jpeg:
            return "JPEG";
        case ImageFormat::Exr:
            return "EXR";
        case ImageFormat::Svg:
            return "SVG";
        case ImageFormat::Tiff:
            return "TIFF";
        case ImageFormat::Other:
            return "an image format not read here";
        case ImageFormat::Unknown:
            break;
    }
    return "not an image";
}

ImageFormat sniffImageFormat(std::span<const uint8_t> b) {
    if (startsWith(b, "\x89PNG\r\n\x1a\n", 8)) return ImageFormat::Png;
    if (startsWith(b, "\xFF\xD8\xFF", 3)) return ImageFormat::Jpeg;
    if (startsWith(b, "v/1\x01", 4)) return ImageFormat::Exr;
    if (startsWith(b, "II*\0", 4) || startsWith(b, "MM\0*", 4) || startsWith(b, "II+\0", 4) ||
        startsWith(b, "MM\0+", 4))
        return ImageFormat::Tiff;
    if (startsWith(b, "BM", 2) || startsWith(b, "GIF8", 4) || startsWith(b, "DDS ", 4) ||
        startsWith(b, "RIFF", 4) || startsWith(b, "8BPS", 4) || startsWith(b, "\0\0\0\x0C", 4))
        return ImageFormat::Other;
    size_t p = startsWith(b, "\xEF\xBB\xBF", 3) ? 3 : 0;
    while (p < b.size() && (b[p] == ' ' || b[p] == '\t' || b[p] == '\r' || b[p] == '\n')) ++p;
    if (p < b.size() && b[p] == '<') {
        const size_t n = std::min<size_t>(b.size(), 4096);
        const std::string head(reinterpret_cast<const char *>(b.data()), n);
        if (head.find("<svg") != std::string::npos || head.find(":svg") != std::string::npos)
            return ImageFormat::Svg;
    }
    return ImageFormat::Unknown;
}

ImageHeader readImageHeader(std::span<const uint8_t> bytes, ImageFormat format,
                            const std::string &what) {
    switch (format) {
        case ImageFormat::Png:
            return pngHeader(bytes, what);
        case ImageFormat::Jpeg:
            return jpegHeader(bytes, what);
        case ImageFormat::Exr:
            return exrHeader(bytes, what);
        default:
            break;
    }
    throw Error(ErrorCode::Unsupported, what + " is " + formatName(format));
}

void checkImageSize(const ImageHeader &h, int64_t maxSide, int64_t maxPixels,
                    const std::string &what) {
    if (h.width > maxSide || h.height > maxSide || h.width * h.height > maxPixels)
        throw Error(ErrorCode::Limit, what + " is " + std::to_string(h.width) + " x " +
                                          std::to_string(h.height) + " pixels; the limit is " +
                                          std::to_string(maxPixels >> 20) + " Mpx and " +
                                          std::to_string(maxSide) + " per side");
}

}  // namespace dlls
