// image_io_api.cpp: "dlls.image-io/1": PNG (libpng) and EXR (the image codecs) output, atomically.
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "abi/pixel_pack.h"
#include "image/image_codecs.h"
#include "image/png_file.h"
#include "io/temporary_file.h"

namespace dlls::abi {
namespace {

void write(const char *path, const dlls_image_view *view, const dlls_image_write_options &o) {
    {
        requirePointer(path, "path");
        requirePointer(view, "pixels");
        if (view->width <= 0 || view->height <= 0) throwInvalid("the image is empty");
        checkView(view, "pixels", view->width, view->height,
                  {DLLS_PIXEL_RGB_F32, DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        const bool png = ext == ".png", exr = ext == ".exr";
        if (!png && !exr)
            throw Error(ErrorCode::Unsupported, std::string("cannot write ") + path +
                                                    ": the extension must be .png or .exr");
        const uint32_t bits = o.bits_per_channel ? o.bits_per_channel : (exr ? 32 : 8);
        if (png ? (bits != 8 && bits != 16) : bits != 32)
            throwInvalid(std::string("options->bits_per_channel: ") + (png ? "a PNG" : "an EXR") +
                         " file has " + (png ? "8 or 16" : "32") + " bits per channel, got " +
                         std::to_string(bits));
        if (!(o.dots_per_inch >= 0 && o.dots_per_inch <= 1e6))
            throwInvalid("options->dots_per_inch must be in [0, 1e6], got " +
                         std::to_string(o.dots_per_inch));
        const int w = view->width, h = view->height;
        const int outChannels = exr ? 3 : (view->format == DLLS_PIXEL_RGB_F32 ? 3 : 4);
        // An 8-bit sRGB view is what an 8-bit PNG stores: written from the host's rows as they
        // are; anything else is packed first.
        const bool asIs =
            png && bits == 8 && view->format == DLLS_PIXEL_RGBA8_SRGB && view->row_bytes > 0;
        const PackedPixels packed =
            asIs ? PackedPixels{} : packPixels(*view, int(bits), outChannels);
        const void *data = asIs         ? view->pixels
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
            const size_t rowBytes =
                asIs ? size_t(view->row_bytes) : size_t(w) * outChannels * (bits / 8);
            if (dlls_png_write(temp.c_str(), w, h, outChannels, int32_t(bits), data, rowBytes, 1,
                               o.dots_per_inch, why, sizeof why))
                throw Error(ErrorCode::Io, std::string("cannot write ") + path + ": " + why);
        } else {  // EXR: float RGB, zip-compressed
            ImageFileSpec spec;
            spec.width = w;
            spec.height = h;
            spec.channels = outChannels;
            spec.type = SampleType::F32;
            spec.zip = true;
            spec.dotsPerInch = float(o.dots_per_inch);
            std::string why;
            if (!imageCodecs().writeImage(temp.string(), spec, data, why))
                throw Error(ErrorCode::Io, std::string("cannot write ") + path + ": " + why);
        }
        std::error_code ec;
        std::filesystem::rename(temp, target, ec);
        if (ec)
            throw Error(ErrorCode::Io, std::string("cannot write ") + path + ": " + ec.message());
        discard.keep = true;
    }
}

dlls_result DLLS_ABI writeImage(dlls_instance inst, const char *path, const dlls_image_view *view) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_write_options defaults{};
        defaults.struct_size = sizeof defaults;
        write(path, view, defaults);
    });
}

dlls_result DLLS_ABI writeImageWith(dlls_instance inst, const char *path,
                                    const dlls_image_view *view,
                                    const dlls_image_write_options *options) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_write_options o{};
        o.struct_size = sizeof o;
        if (options) o = readVersionedInput(options, "options");
        write(path, view, o);
    });
}

}  // namespace

const dlls_image_io_v1 &imageIoInterfaceV1() {
    static const dlls_image_io_v1 table = {writeImage};
    return table;
}

const dlls_image_io_v2 &imageIoInterfaceV2() {
    static const dlls_image_io_v2 table = {writeImage, writeImageWith};
    return table;
}

}  // namespace dlls::abi
