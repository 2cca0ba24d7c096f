// tiled_image_file.h: a tiled EXR or TIFF written tile by tile through the codecs module into a
// temporary beside the target, renamed into place on commit (discarded otherwise).
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "image/image_codecs.h"
#include "image/pixel_view.h"

namespace dlls {

class TiledImageFile {
  public:
    // .exr (float tiles) or .tif/.tiff (float, or 8-bit sRGB); tileSize a multiple of 16 in
    // [16, 4096]. Throws Error (InvalidArgument, Unsupported, Io).
    TiledImageFile(const std::string &path, int width, int height, int tileSize,
                   PixelFormat format);
    ~TiledImageFile();  // not committed: the temporary is removed
    TiledImageFile(const TiledImageFile &) = delete;
    TiledImageFile &operator=(const TiledImageFile &) = delete;

    // The tile whose top-left pixel is (x, y), of the tile's size (smaller at the right and
    // bottom edges), in the file's format; each tile once.
    void writeTile(int x, int y, const PixelView &tile);
    // Whether (x, y) is the top-left pixel of one of the image's tiles.
    bool isTileOrigin(int x, int y) const {
        return x >= 0 && y >= 0 && x < width_ && y < height_ && x % tile_ == 0 && y % tile_ == 0;
    }
    // Every tile written: the file replaces the target. Throws otherwise (nothing saved).
    void commit();

    int width() const { return width_; }
    int height() const { return height_; }
    int tileSize() const { return tile_; }
    PixelFormat format() const { return format_; }

  private:
    std::unique_ptr<ImageWriter> out_;
    std::filesystem::path target_, temp_;
    int width_, height_, tile_, channels_ = 3;
    PixelFormat format_;
    bool floatFile_;
    std::vector<uint8_t> written_;  // per tile
    int64_t remaining_ = 0;
};

}  // namespace dlls
