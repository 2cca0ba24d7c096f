// image_stream_api.cpp: "dlls.image-stream/1": a tiled EXR or TIFF written tile by tile
// (image/tiled_image_file.h).
#include <algorithm>
#include <mutex>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "image/tiled_image_file.h"

struct dlls_image_stream_t {
    std::mutex mutex;  // (tiles may come from several threads)
    std::unique_ptr<dlls::TiledImageFile> file;
    uint32_t format = 0;  // DLLS_PIXEL_*, the tiles'
};

namespace dlls::abi {
namespace {

dlls_image_stream_t &requireStream(dlls_image_stream handle) {
    dlls_image_stream_t *s = liveObject(handle, HandleKind::ImageStream);
    if (!s)
        throw Error(ErrorCode::InvalidHandle,
                    handle ? "the image stream handle is not valid (closed or foreign)"
                           : "the image stream handle is NULL");
    return *s;
}

dlls_result DLLS_ABI streamOpen(dlls_instance inst, const char *path, int32_t width, int32_t height,
                                int32_t tileSize, uint32_t format, dlls_image_stream *result) {
    return guarded(inst, [&](dlls_instance_t &) {
        requirePointer(path, "path");
        requirePointer(result, "out");
        if (format != DLLS_PIXEL_RGB_F32 && format != DLLS_PIXEL_RGBA_F32 &&
            format != DLLS_PIXEL_RGBA8_SRGB)
            throw Error(ErrorCode::Unsupported,
                        "pixel format " + std::to_string(format) + " is not accepted here");
        auto s = std::make_unique<dlls_image_stream_t>();
        s->file =
            std::make_unique<TiledImageFile>(path, width, height, tileSize, pixelFormatOf(format));
        s->format = format;
        registerHandle(s.get(), HandleKind::ImageStream);
        *result = s.release();
    });
}

dlls_result DLLS_ABI streamWriteTile(dlls_instance inst, dlls_image_stream handle, int32_t x,
                                     int32_t y, const dlls_image_view *tile) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_stream_t &s = requireStream(handle);
        std::lock_guard lock(s.mutex);
        const TiledImageFile &f = *s.file;
        // (A bad origin is the file's to name, before the view is looked at.)
        if (f.isTileOrigin(x, y))
            checkView(tile, "tile", std::min(f.tileSize(), f.width() - x),
                      std::min(f.tileSize(), f.height() - y), {s.format});
        s.file->writeTile(x, y, tile ? pixelViewOf(*tile) : PixelView{});
    });
}

dlls_result DLLS_ABI streamClose(dlls_instance inst, dlls_image_stream handle, dlls_bool commit) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_stream_t &s = requireStream(handle);
        unregisterHandle(&s);
        std::unique_ptr<dlls_image_stream_t> owned(&s);  // released whatever happens below
        if (commit) s.file->commit();
    });
}

}  // namespace

const dlls_image_stream_v1 &imageStreamInterfaceV1() {
    static const dlls_image_stream_v1 table = {streamOpen, streamWriteTile, streamClose};
    return table;
}

}  // namespace dlls::abi
