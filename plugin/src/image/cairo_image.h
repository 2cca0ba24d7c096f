// cairo_image.h: a Cairo image surface owned for one scope, and drawing into one.
#pragma once

#include <cairo.h>

#include <string>

#include "core/error.h"

namespace dlls {

class CairoImage {
  public:
    // Throws Error(OutOfMemory) when Cairo cannot allocate the surface.
    CairoImage(cairo_format_t format, int width, int height)
        : surface_(cairo_image_surface_create(format, width, height)) {
        if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(surface_);
            throw Error(ErrorCode::OutOfMemory, "cannot allocate a " + std::to_string(width) +
                                                    " x " + std::to_string(height) + " raster");
        }
    }
    ~CairoImage() { cairo_surface_destroy(surface_); }
    CairoImage(const CairoImage &) = delete;
    CairoImage &operator=(const CairoImage &) = delete;

    // Runs draw(cairo_t *) on a context of this surface (released if draw throws), then
    // flushes the surface so its pixels can be read.
    template <class Draw>
    void draw(Draw &&draw) {
        cairo_t *cr = cairo_create(surface_);
        try {
            draw(cr);
        } catch (...) {
            cairo_destroy(cr);
            throw;
        }
        cairo_destroy(cr);
        cairo_surface_flush(surface_);
    }

    cairo_surface_t *surface() const { return surface_; }
    const unsigned char *data() const { return cairo_image_surface_get_data(surface_); }
    int stride() const { return cairo_image_surface_get_stride(surface_); }

  private:
    cairo_surface_t *surface_;
};

}  // namespace dlls
