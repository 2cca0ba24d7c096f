#include "image/image_file.h"

#include <algorithm>
#include <filesystem>

#include "core/ascii.h"
#include "core/error.h"
#include "image/image_codecs.h"
#include "image/pixel_pack.h"
#include "image/png_file.h"
#include "io/temporary_file.h"

namespace dlls {

std::string lowerExtension(const std::string &path) {
    return asciiLower(std::filesystem::path(path).extension().string());
}

void writeImageFile(const std::string &path, const PixelView &view, int bitsPerChannel,
                    double dotsPerInch) {
    const std::string ext = lowerExtension(path);
    const bool png = ext == ".png", exr = ext == ".exr";
    if (!png && !exr)
        throw Error(ErrorCode::Unsupported,
                    "cannot write " + path + ": the extension must be .png or .exr");
    const int bits = bitsPerChannel ? bitsPerChannel : (exr ? 32 : 8);
    if (png ? (bits != 8 && bits != 16) : bits != 32)
        throwInvalid(std::string("options->bits_per_channel: ") + (png ? "a PNG" : "an EXR") +
                     " file has " + (png ? "8 or 16" : "32") + " bits per channel, got " +
                     std::to_string(bits));
    if (!(dotsPerInch >= 0 && dotsPerInch <= 1e6))
        throwInvalid("options->dots_per_inch must be in [0, 1e6], got " +
                     std::to_string(dotsPerInch));
    const int w = view.width, h = view.height;
    const int outChannels = exr ? 3 : (view.format == PixelFormat::RgbF32 ? 3 : 4);
    // An 8-bit sRGB view is what an 8-bit PNG stores: written from the host's rows as they
    // are; anything else is packed first.
    const bool asIs =
        png && bits == 8 && view.format == PixelFormat::Rgba8Srgb && view.rowBytes > 0;
    const PackedPixels packed = asIs ? PackedPixels{} : packPixels(view, bits, outChannels);
    const void *data = asIs         ? view.pixels
                       : exr        ? static_cast<const void *>(packed.floats.data())
                       : bits == 16 ? static_cast<const void *>(packed.words.data())
                                    : static_cast<const void *>(packed.bytes.data());

    // Write beside the target, then rename: the target is never partial or clobbered.
    const std::filesystem::path target(path);
    const std::filesystem::path temp = createTemporaryBeside(target, ext);
    struct Discard {  // the temporary, unless renamed into place
        const std::filesystem::path &path;
        bool keep = false;
        ~Discard() {
            std::error_code ec;
            if (!keep) std::filesystem::remove(path, ec);
        }
    } discard{temp};
    if (png) {
        // libpng (loaded with Cairo): writing a PNG loads no codecs module.
        char why[256] = "";
        const size_t rowBytes = asIs ? size_t(view.rowBytes) : size_t(w) * outChannels * (bits / 8);
        if (dlls_png_write(temp.c_str(), w, h, outChannels, int32_t(bits), data, rowBytes, 1,
                           dotsPerInch, why, sizeof why))
            throw Error(ErrorCode::Io, "cannot write " + path + ": " + why);
    } else {  // EXR: float RGB, zip-compressed
        ImageFileSpec spec;
        spec.width = w;
        spec.height = h;
        spec.channels = outChannels;
        spec.type = SampleType::F32;
        spec.zip = true;
        spec.dotsPerInch = float(dotsPerInch);
        std::string why;
        if (!imageCodecs().writeImage(temp.string(), spec, data, why))
            throw Error(ErrorCode::Io, "cannot write " + path + ": " + why);
    }
    std::error_code ec;
    std::filesystem::rename(temp, target, ec);
    if (ec) throw Error(ErrorCode::Io, "cannot write " + path + ": " + ec.message());
    discard.keep = true;
}

}  // namespace dlls
