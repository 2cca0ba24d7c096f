// image_io_api.cpp: "dlls.image-io/1": PNG and EXR output through OpenImageIO, atomically.
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "abi/pixel_pack.h"
#include "io/temporary_file.h"

namespace dlls::abi {
namespace {

dlls_result DLLS_ABI writeImage(dlls_instance inst, const char *path, const dlls_image_view *view) {
    return guarded(inst, [&](dlls_instance_t &) {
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
        const int w = view->width, h = view->height;
        const int outChannels = exr ? 3 : (view->format == DLLS_PIXEL_RGB_F32 ? 3 : 4);
        const PackedPixels packed = packPixels(*view, exr, outChannels);
        const std::vector<float> &floats = packed.floats;
        const std::vector<uint8_t> &bytes = packed.bytes;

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
        auto out = OIIO::ImageOutput::create(temp.string());
        if (!out) {
            (void)OIIO::geterror();
            throw Error(ErrorCode::Io, std::string("cannot write ") + path);
        }
        OIIO::ImageSpec spec(w, h, outChannels,
                             exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
        if (png) spec.attribute("oiio:ColorSpace", "sRGB");
        if (exr) spec.attribute("compression", "zip");
        const bool ok =
            out->open(temp.string(), spec) &&
            out->write_image(exr ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8,
                             exr ? static_cast<const void *>(floats.data()) : bytes.data()) &&
            out->close();
        if (!ok)
            throw Error(ErrorCode::Io,
                        std::string("cannot write ") + path + ": " + out->geterror());
        std::error_code ec;
        std::filesystem::rename(temp, target, ec);
        if (ec)
            throw Error(ErrorCode::Io, std::string("cannot write ") + path + ": " + ec.message());
        discard.keep = true;
    });
}

}  // namespace

const dlls_image_io_v1 &imageIoInterfaceV1() {
    static const dlls_image_io_v1 table = {writeImage};
    return table;
}

}  // namespace dlls::abi
