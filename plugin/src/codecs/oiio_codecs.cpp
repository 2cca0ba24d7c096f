// oiio_codecs.cpp: libdlls-codecs.so, the image codecs module (image/image_codecs.h) over
// OpenImageIO. The plugin loads it on the first image file it reads or writes.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image/image_codecs.h"

namespace dlls {
namespace {

OIIO::TypeDesc typeOf(SampleType t) {
    return t == SampleType::F32   ? OIIO::TypeDesc::FLOAT
           : t == SampleType::U16 ? OIIO::TypeDesc::UINT16
                                  : OIIO::TypeDesc::UINT8;
}

OIIO::ImageSpec specOf(const ImageFileSpec &s) {
    OIIO::ImageSpec spec(s.width, s.height, s.channels, typeOf(s.type));
    if (s.tileSize > 0) spec.tile_width = spec.tile_height = s.tileSize;
    if (s.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    if (s.zip) spec.attribute("compression", "zip");
    if (s.dotsPerInch > 0) {  // PNG: pHYs
        spec.attribute("XResolution", s.dotsPerInch);
        spec.attribute("YResolution", s.dotsPerInch);
        spec.attribute("ResolutionUnit", "in");
    }
    return spec;
}

// OpenImageIO keeps a per-thread error; read it once so it does not leak into the next call.
std::string globalError() {
    return OIIO::geterror();
}

class OiioReader final : public ImageReader {
  public:
    OiioReader(std::span<const uint8_t> bytes) : memory_(bytes.data(), bytes.size()) {}

    bool open(const char *reader, const std::string &name, std::string &why) {
        input_ = OIIO::ImageInput::create(reader, false, nullptr, &memory_);
        OIIO::ImageSpec spec;
        if (!input_ || !input_->open(name, spec)) {
            why = input_ ? input_->geterror() : globalError();
            (void)globalError();
            if (why.empty()) why = "not a readable image";
            return false;
        }
        origin_ = {spec.x, spec.y};
        info_.width = spec.width;
        info_.height = spec.height;
        info_.depth = spec.depth;
        info_.channels = spec.nchannels;
        info_.alphaChannel = spec.alpha_channel;
        info_.tileHeight = spec.tile_width > 0 ? std::max(1, spec.tile_height) : 0;
        info_.floatingPoint = spec.format.is_floating_point();
        info_.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
        return true;
    }
    ~OiioReader() override {
        if (input_) input_->close();
    }

    const DecodedImageInfo &info() const override { return info_; }

    bool readRows(int y0, int y1, float *out, std::string &why) override {
        const int nc = info_.channels;
        const bool ok =
            info_.tileHeight > 0
                ? input_->read_tiles(0, 0, origin_[0], origin_[0] + info_.width, origin_[1] + y0,
                                     origin_[1] + y1, 0, 1, 0, nc, OIIO::TypeDesc::FLOAT, out)
                : input_->read_scanlines(0, 0, origin_[1] + y0, origin_[1] + y1, 0, 0, nc,
                                         OIIO::TypeDesc::FLOAT, out);
        if (!ok) {
            why = input_->geterror();
            (void)globalError();
        }
        return ok;
    }

  private:
    OIIO::Filesystem::IOMemReader memory_;
    std::unique_ptr<OIIO::ImageInput> input_;
    DecodedImageInfo info_;
    std::array<int, 2> origin_{0, 0};
};

class OiioTiledWriter final : public ImageWriter {
  public:
    explicit OiioTiledWriter(std::unique_ptr<OIIO::ImageOutput> out, OIIO::TypeDesc type)
        : out_(std::move(out)), type_(type) {}
    ~OiioTiledWriter() override {
        if (out_) out_->close();
    }
    bool writeTile(int x, int y, const void *pixels, std::string &why) override {
        if (out_->write_tile(x, y, 0, type_, pixels)) return true;
        why = out_->geterror();
        return false;
    }
    bool close(std::string &why) override {
        const bool ok = out_->close();
        if (!ok) why = out_->geterror();
        out_.reset();
        return ok;
    }

  private:
    std::unique_ptr<OIIO::ImageOutput> out_;
    OIIO::TypeDesc type_;
};

class OiioCodecs final : public ImageCodecs {
  public:
    std::unique_ptr<ImageReader> openMemory(const char *reader, std::span<const uint8_t> bytes,
                                            const std::string &name,
                                            std::string &why) const override {
        auto r = std::make_unique<OiioReader>(bytes);
        if (!r->open(reader, name, why)) return nullptr;
        return r;
    }

    bool writeImage(const std::string &path, const ImageFileSpec &s, const void *pixels,
                    std::string &why) const override {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) {
            (void)globalError();
            why = "no writer for this file type";
            return false;
        }
        const bool ok =
            out->open(path, specOf(s)) && out->write_image(typeOf(s.type), pixels) && out->close();
        if (!ok) why = out->geterror();
        return ok;
    }

    std::unique_ptr<ImageWriter> createTiled(const std::string &path, const ImageFileSpec &s,
                                             std::string &why) const override {
        auto out = OIIO::ImageOutput::create(path);
        if (!out || !out->supports("tiles")) {
            (void)globalError();
            why = "the file type cannot hold tiles";
            return nullptr;
        }
        if (!out->open(path, specOf(s))) {
            why = out->geterror();
            return nullptr;
        }
        return std::make_unique<OiioTiledWriter>(std::move(out), typeOf(s.type));
    }
};

}  // namespace
}  // namespace dlls

extern "C" __attribute__((visibility("default"))) const dlls::ImageCodecs *dlls_image_codecs(
    uint32_t version) {
    static const dlls::OiioCodecs codecs;
    return version == dlls::kImageCodecsVersion ? &codecs : nullptr;
}
