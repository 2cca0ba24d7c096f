// image_io_api.cpp: "dlls.image-io/1" and "/2": a host's image to a PNG or EXR file
// (image/image_file.h).
#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "image/image_file.h"

namespace dlls::abi {
namespace {

void write(const char *path, const dlls_image_view *view, const dlls_image_write_options &o) {
    requirePointer(path, "path");
    requirePointer(view, "pixels");
    if (view->width <= 0 || view->height <= 0) throwInvalid("the image is empty");
    checkView(view, "pixels", view->width, view->height,
              {DLLS_PIXEL_RGB_F32, DLLS_PIXEL_RGBA_F32, DLLS_PIXEL_RGBA8_SRGB});
    if (o.bits_per_channel > 32)
        throwInvalid("options->bits_per_channel must be 0, 8, 16 or 32, got " +
                     std::to_string(o.bits_per_channel));
    writeImageFile(path, pixelViewOf(*view), int(o.bits_per_channel), o.dots_per_inch);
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
