// image_stream_api.cpp: "dlls.image-stream/1": tiled EXR / TIFF written tile by tile through
// the image codecs into a temporary file beside the target, renamed into place on commit.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "abi/guard.h"
#include "abi/interfaces.h"
#include "abi/objects.h"
#include "abi/pixel_pack.h"
#include "image/image_codecs.h"
#include "io/temporary_file.h"

struct dlls_image_stream_t {
    std::mutex mutex;
    std::unique_ptr<dlls::ImageWriter> out;
    std::filesystem::path target, temp;
    int width = 0, height = 0, tile = 0, channels = 3;
    uint32_t format = 0;
    bool floatFile = true;
    std::vector<uint8_t> written;  // per tile
    int64_t remaining = 0;

    ~dlls_image_stream_t() {
        std::string why;
        if (out) out->close(why);
        std::error_code ec;
        if (!temp.empty()) std::filesystem::remove(temp, ec);  // not committed: discard
    }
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
        if (width <= 0 || height <= 0)
            throwInvalid("the image must be at least 1 x 1, got " + std::to_string(width) + " x " +
                         std::to_string(height));
        if (tileSize < 16 || tileSize > 4096 || tileSize % 16 != 0)
            throwInvalid("tile_size must be a multiple of 16 in [16, 4096], got " +
                         std::to_string(tileSize));
        if (format != DLLS_PIXEL_RGB_F32 && format != DLLS_PIXEL_RGBA_F32 &&
            format != DLLS_PIXEL_RGBA8_SRGB)
            throw Error(ErrorCode::Unsupported,
                        "pixel format " + std::to_string(format) + " is not accepted here");
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        const bool exr = ext == ".exr", tif = ext == ".tif" || ext == ".tiff";
        if (!exr && !tif)
            throw Error(ErrorCode::Unsupported, std::string("cannot stream ") + path +
                                                    ": the extension must be .exr, .tif or .tiff");
        if (exr && format == DLLS_PIXEL_RGBA8_SRGB)
            throw Error(ErrorCode::Unsupported,
                        "an EXR stream takes float tiles (RGB_F32 or RGBA_F32)");
        auto s = std::make_unique<dlls_image_stream_t>();
        s->target = path;
        s->temp = createTemporaryBeside(s->target, ext);
        s->width = width;
        s->height = height;
        s->tile = tileSize;
        s->format = format;
        s->floatFile = format != DLLS_PIXEL_RGBA8_SRGB;
        s->channels = s->floatFile ? 3 : 4;
        const int64_t tilesX = (width + tileSize - 1) / tileSize,
                      tilesY = (height + tileSize - 1) / tileSize;
        s->written.assign(size_t(tilesX * tilesY), 0);
        s->remaining = tilesX * tilesY;
        ImageFileSpec spec;
        spec.width = width;
        spec.height = height;
        spec.channels = s->channels;
        spec.type = s->floatFile ? SampleType::F32 : SampleType::U8;
        spec.tileSize = tileSize;
        spec.zip = exr;
        spec.srgb = !s->floatFile;
        std::string why;
        s->out = imageCodecs().createTiled(s->temp.string(), spec, why);
        if (!s->out)
            throw Error(ErrorCode::Io, std::string("cannot write tiles to ") + path + ": " + why);
        registerHandle(s.get(), HandleKind::ImageStream);
        *result = s.release();
    });
}

dlls_result DLLS_ABI streamWriteTile(dlls_instance inst, dlls_image_stream handle, int32_t x,
                                     int32_t y, const dlls_image_view *tile) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_stream_t &s = requireStream(handle);
        std::lock_guard lock(s.mutex);
        if (x < 0 || y < 0 || x >= s.width || y >= s.height || x % s.tile || y % s.tile)
            throwInvalid("tile origin (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") is not a tile of the " + std::to_string(s.width) + " x " +
                         std::to_string(s.height) + " image");
        const int w = std::min(s.tile, s.width - x), h = std::min(s.tile, s.height - y);
        checkView(tile, "tile", w, h, {s.format});
        const size_t index =
            size_t(y / s.tile) * ((s.width + s.tile - 1) / s.tile) + size_t(x / s.tile);
        if (s.written[index])
            throwInvalid("tile (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") was already written");
        // OpenImageIO takes whole tiles: pad the edge tiles.
        const PackedPixels packed = packPixels(*tile, s.floatFile ? 32 : 8, s.channels);
        const size_t pixel = size_t(s.channels) * (s.floatFile ? 4 : 1);
        std::vector<uint8_t> full(size_t(s.tile) * s.tile * pixel, 0);
        const auto *src = s.floatFile ? reinterpret_cast<const uint8_t *>(packed.floats.data())
                                      : packed.bytes.data();
        for (int j = 0; j < h; ++j)
            std::memcpy(&full[size_t(j) * s.tile * pixel], src + size_t(j) * w * pixel,
                        size_t(w) * pixel);
        std::string why;
        if (!s.out->writeTile(x, y, full.data(), why))
            throw Error(ErrorCode::Io, "cannot write a tile of " + s.target.string() + ": " + why);
        s.written[index] = 1;
        --s.remaining;
    });
}

dlls_result DLLS_ABI streamClose(dlls_instance inst, dlls_image_stream handle, dlls_bool commit) {
    return guarded(inst, [&](dlls_instance_t &) {
        dlls_image_stream_t &s = requireStream(handle);
        unregisterHandle(&s);
        std::unique_ptr<dlls_image_stream_t> owned(&s);  // released whatever happens below
        if (!commit) return;
        if (s.remaining > 0)
            throwInvalid(std::to_string(s.remaining) + " tiles of " + s.target.string() +
                         " were never written; nothing was saved");
        std::string why;
        const bool closed = s.out->close(why);
        s.out.reset();
        if (!closed) throw Error(ErrorCode::Io, "cannot write " + s.target.string() + ": " + why);
        std::error_code ec;
        std::filesystem::rename(s.temp, s.target, ec);
        if (ec)
            throw Error(ErrorCode::Io, "cannot write " + s.target.string() + ": " + ec.message());
        s.temp.clear();  // committed: nothing to discard
    });
}

}  // namespace

const dlls_image_stream_v1 &imageStreamInterfaceV1() {
    static const dlls_image_stream_v1 table = {streamOpen, streamWriteTile, streamClose};
    return table;
}

}  // namespace dlls::abi
