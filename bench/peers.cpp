#include "peers.h"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "timing.h"

namespace bench {
namespace {

double timeDocument(const std::string &svg, const BenchScene &scene, const View &view, int runs) {
    GError *error = nullptr;
    RsvgHandle *handle = rsvg_handle_new_from_data(reinterpret_cast<const guint8 *>(svg.data()),
                                                   gsize(svg.size()), &error);
    if (!handle) {
        const std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        throw std::runtime_error("librsvg: " + message);
    }
    const auto once = [&] {
        cairo_surface_t *surface =
            cairo_image_surface_create(CAIRO_FORMAT_ARGB32, view.width, view.height);
        cairo_t *cr = cairo_create(surface);
        // The same canvas-to-pixel map as the DLLS render.
        const RsvgRectangle viewport{-view.origin[0] * view.scale + scene.canvasX * view.scale,
                                     -view.origin[1] * view.scale + scene.canvasY * view.scale,
                                     scene.canvasWidth * view.scale,
                                     scene.canvasHeight * view.scale};
        GError *e = nullptr;
        const bool ok = rsvg_handle_render_document(handle, cr, &viewport, &e);
        if (e) g_error_free(e);
        cairo_destroy(cr);
        cairo_surface_flush(surface);
        cairo_surface_destroy(surface);
        if (!ok) throw std::runtime_error("librsvg could not render the document");
    };
    const double ms = medianMilliseconds(runs, once);
    g_object_unref(handle);
    return ms;
}

}  // namespace

double timeLibrsvgArt(const BenchScene &scene, const View &view, int runs) {
    return timeDocument(std::string(scene.svg.begin(), scene.svg.end()), scene, view, runs);
}

std::string spotLightDocument(const BenchScene &scene) {
    // The light sits above the texture centre at the gel's height scale, aimed at the canvas.
    const dlls_light_params &l = scene.light;
    const double cx = l.texture_rect.x + 0.5 * l.texture_rect.width;
    const double cy = l.texture_rect.y + 0.5 * l.texture_rect.height;
    const double z = std::max(l.texture_rect.width, l.texture_rect.height);
    std::string inner(scene.svg.begin(), scene.svg.end());
    if (const size_t decl = inner.find("?>");
        inner.rfind("<?xml", 0) == 0 && decl != std::string::npos)
        inner = inner.substr(decl + 2);
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='" << scene.canvasX << ' '
        << scene.canvasY << ' ' << scene.canvasWidth << ' ' << scene.canvasHeight << "' width='"
        << scene.canvasWidth << "' height='" << scene.canvasHeight << "'>"
        << "<filter id='lit' filterUnits='userSpaceOnUse' x='" << scene.canvasX << "' y='"
        << scene.canvasY << "' width='" << scene.canvasWidth << "' height='" << scene.canvasHeight
        << "' color-interpolation-filters='linearRGB'>"
        << "<feDiffuseLighting in='SourceAlpha' surfaceScale='4' diffuseConstant='1.2' "
           "lighting-color='#fff4e0' result='light'>"
        << "<feSpotLight x='" << cx << "' y='" << cy << "' z='" << z << "' pointsAtX='" << cx
        << "' pointsAtY='" << cy << "' pointsAtZ='0' specularExponent='4' limitingConeAngle='50'/>"
        << "</feDiffuseLighting>"
        << "<feComposite in='SourceGraphic' in2='light' operator='arithmetic' k1='1'/>"
        << "</filter><g filter='url(#lit)'>" << inner << "</g></svg>";
    return svg.str();
}

double timeLibrsvgSpotLight(const BenchScene &scene, const View &view, int runs) {
    return timeDocument(spotLightDocument(scene), scene, view, runs);
}

}  // namespace bench
