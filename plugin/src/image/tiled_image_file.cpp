#include "image/tiled_image_file.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"
#include "image/image_file.h"
#include "image/pixel_pack.h"
#include "io/temporary_file.h"

namespace dlls {

TiledImageFile::TiledImageFile(const std::string &path, int width, int height, int tileSize,
                               PixelFormat format)
    : target_(path), width_(width), height_(height), tile_(tileSize), format_(format) {
    if (width <= 0 || height <= 0)
        throwInvalid("the image must be at least 1 x 1, got " + std::to_string(width) + " x " +
                     std::to_string(height));
    if (tileSize < 16 || tileSize > 4096 || tileSize % 16 != 0)
        throwInvalid("tile_size must be a multiple of 16 in [16, 4096], got " +
                     std::to_string(tileSize));
    const std::string ext = lowerExtension(path);
    const bool exr = ext == ".exr", tif = ext == ".tif" || ext == ".tiff";
    if (!exr && !tif)
        throw Error(ErrorCode::Unsupported,
                    "cannot stream " + path + ": the extension must be .exr, .tif or .tiff");
    if (exr && format == PixelFormat::Rgba8Srgb)
        throw Error(ErrorCode::Unsupported,
                    "an EXR stream takes float tiles (RGB_F32 or RGBA_F32)");
    floatFile_ = format != PixelFormat::Rgba8Srgb;
    channels_ = floatFile_ ? 3 : 4;
    const int64_t tilesX = (width + tileSize - 1) / tileSize,
                  tilesY = (height + tileSize - 1) / tileSize;
    written_.assign(size_t(tilesX * tilesY), 0);
    remaining_ = tilesX * tilesY;
    temp_ = createTemporaryBeside(target_, ext);
    ImageFileSpec spec;
    spec.width = width;
    spec.height = height;
    spec.channels = channels_;
    spec.type = floatFile_ ? SampleType::F32 : SampleType::U8;
    spec.tileSize = tileSize;
    spec.zip = exr;
    spec.srgb = !floatFile_;
    std::string why;
    out_ = imageCodecs().createTiled(temp_.string(), spec, why);
    if (!out_) {
        std::error_code ec;
        std::filesystem::remove(temp_, ec);
        throw Error(ErrorCode::Io, "cannot write tiles to " + path + ": " + why);
    }
}

TiledImageFile::~TiledImageFile() {
    std::string why;
    if (out_) out_->close(why);
    std::error_code ec;
    if (!temp_.empty()) std::filesystem::remove(temp_, ec);  // not committed: discard
}

void TiledImageFile::writeTile(int x, int y, const PixelView &tile) {
    if (!isTileOrigin(x, y))
        throwInvalid("tile origin (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") is not a tile of the " + std::to_string(width_) + " x " +
                     std::to_string(height_) + " image");
    const int w = std::min(tile_, width_ - x), h = std::min(tile_, height_ - y);
    if (tile.width != w || tile.height != h || tile.format != format_)
        throwInvalid("the tile at (" + std::to_string(x) + ", " + std::to_string(y) + ") must be " +
                     std::to_string(w) + " x " + std::to_string(h) + " in the stream's format");
    const size_t index = size_t(y / tile_) * ((width_ + tile_ - 1) / tile_) + size_t(x / tile_);
    if (written_[index])
        throwInvalid("tile (" + std::to_string(x) + ", " + std::to_string(y) +
                     ") was already written");
    // OpenImageIO takes whole tiles: pad the edge tiles.
    const PackedPixels packed = packPixels(tile, floatFile_ ? 32 : 8, channels_);
    const size_t pixel = size_t(channels_) * (floatFile_ ? 4 : 1);
    std::vector<uint8_t> full(size_t(tile_) * tile_ * pixel, 0);
    const auto *src =
        floatFile_ ? reinterpret_cast<const uint8_t *>(packed.floats.data()) : packed.bytes.data();
    for (int j = 0; j < h; ++j)
        std::memcpy(&full[size_t(j) * tile_ * pixel], src + size_t(j) * w * pixel,
                    size_t(w) * pixel);
    std::string why;
    if (!out_->writeTile(x, y, full.data(), why))
        throw Error(ErrorCode::Io, "cannot write a tile of " + target_.string() + ": " + why);
    written_[index] = 1;
    --remaining_;
}

void TiledImageFile::commit() {
    if (remaining_ > 0)
        throwInvalid(std::to_string(remaining_) + " tiles of " + target_.string() +
                     " were never written; nothing was saved");
    std::string why;
    const bool closed = out_->close(why);
    out_.reset();
    if (!closed) throw Error(ErrorCode::Io, "cannot write " + target_.string() + ": " + why);
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    if (ec) throw Error(ErrorCode::Io, "cannot write " + target_.string() + ": " + ec.message());
    temp_.clear();  // committed: nothing to discard
}

}  // namespace dlls
