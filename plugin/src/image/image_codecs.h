// image_codecs.h: reading and writing image files (PNG, JPEG, EXR, TIFF), behind a boundary.
//
// The codecs live in a private companion module, libdlls-codecs.so (OpenImageIO and the ~200
// libraries it pulls in), loaded beside the module that holds this code on the first call that
// reads or writes an image file. A host that renders SVG scenes into its own buffers never
// loads it: creating an instance costs what Cairo and librsvg cost.
//
// The interface is C++ (both sides are built together, from this header; the module checks
// kImageCodecsVersion) and never throws: failures come back as false and a message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace dlls {

// What a decoder found in a file (its own view, to be checked against the header we parsed).
struct DecodedImageInfo {
    int width = 0, height = 0, depth = 1, channels = 0;
    int alphaChannel = -1;  // -1: none named
    int tileHeight = 0;     // 0: scanlines
    bool floatingPoint = false;
    std::string colorSpace;  // the decoder's "oiio:ColorSpace", may be empty
};

class ImageReader {
  public:
    virtual ~ImageReader() = default;
    virtual const DecodedImageInfo &info() const = 0;
    // Rows [y0, y1) as `channels` floats per pixel (associated alpha), row-major.
    virtual bool readRows(int y0, int y1, float *out, std::string &why) = 0;
};

enum class SampleType { U8, U16, F32 };

struct ImageFileSpec {
    int width = 0, height = 0, channels = 0;
    SampleType type = SampleType::U8;
    int tileSize = 0;  // 0: scanlines
    bool srgb = false;
    bool zip = false;  // EXR compression
    float dotsPerInch = 0;
};

class ImageWriter {
  public:
    virtual ~ImageWriter() = default;
    // A whole tile (tileSize^2 pixels of the spec's channels and type; edge tiles padded).
    virtual bool writeTile(int x, int y, const void *pixels, std::string &why) = 0;
    virtual bool close(std::string &why) = 0;
};

class ImageCodecs {
  public:
    // reader: "jpeg" or "openexr" (PNG is read by image/png_file.h); `name` appears in
    // messages only.
    virtual std::unique_ptr<ImageReader> openMemory(const char *reader,
                                                    std::span<const uint8_t> bytes,
                                                    const std::string &name,
                                                    std::string &why) const = 0;
    // The whole image at `path` (format from its extension), pixels packed row-major.
    virtual bool writeImage(const std::string &path, const ImageFileSpec &spec, const void *pixels,
                            std::string &why) const = 0;
    // A tiled file at `path`, written tile by tile; null and `why` when it cannot be opened.
    virtual std::unique_ptr<ImageWriter> createTiled(const std::string &path,
                                                     const ImageFileSpec &spec,
                                                     std::string &why) const = 0;

  protected:
    ~ImageCodecs() = default;
};

inline constexpr uint32_t kImageCodecsVersion = 1;
inline constexpr const char *kImageCodecsModule = "libdlls-codecs.so";
inline constexpr const char *kImageCodecsEntry = "dlls_image_codecs";
// The module's one exported function: the codecs, or null for another interface version.
using ImageCodecsEntry = const ImageCodecs *(*)(uint32_t version);

// The codecs, loaded on first use (thread-safe; the module stays loaded). Throws
// Error(Unsupported) naming the module's path when it cannot be loaded.
const ImageCodecs &imageCodecs();

}  // namespace dlls
