#include "scene/scene.h"

#include <gio/gio.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>

#include "core/deep_stack.h"
#include "core/error.h"
#include "scene/parsed_batches.h"

namespace dlls {
namespace {

Rect canvasOf(RsvgHandle *handle) {
    gboolean hasWidth, hasHeight, hasViewBox;
    RsvgLength width, height;
    RsvgRectangle viewBox;
    rsvg_handle_get_intrinsic_dimensions(handle, &hasWidth, &width, &hasHeight, &height,
                                         &hasViewBox, &viewBox);
    Rect canvas;
    if (hasViewBox) {
        canvas = {viewBox.x, viewBox.y, viewBox.width, viewBox.height};
    } else {
        double w = 0, h = 0;
        if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &w, &h))
            throw Error(ErrorCode::Parse,
                        "the SVG has neither a viewBox nor an absolute width and height");
        canvas = {0, 0, w, h};
    }
    if (!(std::isfinite(canvas.width) && std::isfinite(canvas.height) && canvas.width > 0 &&
          canvas.height > 0 && std::isfinite(canvas.x) && std::isfinite(canvas.y)))
        throw Error(ErrorCode::Parse, "the SVG canvas must have a positive, finite size, got " +
                                          formatNumber(canvas.width) + " x " +
                                          formatNumber(canvas.height));
    return canvas;
}

// A length in CSS pixels, or 0 when it is relative (%, em, ex) or not positive.
double cssPixels(const RsvgLength &length) {
    double perUnit = 0;
    switch (length.unit) {
        case RSVG_UNIT_PX:
            perUnit = 1;
            break;
        case RSVG_UNIT_IN:
            perUnit = 96;
            break;
        case RSVG_UNIT_CM:
            perUnit = 96 / 2.54;
            break;
        case RSVG_UNIT_MM:
            perUnit = 96 / 25.4;
            break;
        case RSVG_UNIT_PT:
            perUnit = 96.0 / 72;
            break;
        case RSVG_UNIT_PC:
            perUnit = 16;
            break;
        default:
            return 0;
    }
    const double px = length.length * perUnit;
    return std::isfinite(px) && px > 0 ? px : 0;
}

double pxPerUnitOf(RsvgHandle *handle, const Rect &canvas, const std::string &aspect) {
    gboolean hasWidth, hasHeight, hasViewBox;
    RsvgLength width, height;
    RsvgRectangle viewBox;
    rsvg_handle_get_intrinsic_dimensions(handle, &hasWidth, &width, &hasHeight, &height,
                                         &hasViewBox, &viewBox);
    if (!hasViewBox) return 1;  // the canvas is in CSS pixels already
    const double w = hasWidth ? cssPixels(width) : 0, h = hasHeight ? cssPixels(height) : 0;
    const double sx = w / canvas.width, sy = h / canvas.height;
    double s = 0;
    if (w > 0 && h > 0)
        s = aspect.rfind("none", 0) == 0                ? sx
            : aspect.find("slice") != std::string::npos ? std::max(sx, sy)
                                                        : std::min(sx, sy);
    else
        s = w > 0 ? sx : h > 0 ? sy : 1;  // the other side follows the viewBox's aspect
    return std::isfinite(s) && s > 0 ? s : 1;
}

}  // namespace

std::shared_ptr<const Scene> Scene::load(std::span<const uint8_t> svg, const std::string &baseDir,
                                         const std::vector<HeightOverride> &overrides) {
    return load(svg, Confinement{baseDir, {}}, overrides);
}

std::shared_ptr<const Scene> Scene::load(std::span<const uint8_t> svg, const Confinement &files,
                                         const std::vector<HeightOverride> &overrides,
                                         const std::vector<ProfileOverride> &profiles) {
    SvgDocuments docs = prepareSvg(svg, overrides, files, profiles);
    std::shared_ptr<Scene> scene(new Scene());
    // The full document draws only data-receives regions (which may hold raised objects); the
    // flat one has the same root, so the same canvas.
    if (!docs.regions.empty()) scene->full_ = parseSvgHandle(docs.full);
    scene->flat_ = parseSvgHandle(docs.flat);
    scene->objectBatches_ = std::make_unique<ParsedBatches>(
        std::move(docs.objectBatches.documents), kParsedBatchBytes);
    scene->shapeBatches_ = std::make_unique<ParsedBatches>(
        std::move(docs.shapeBatches.documents), kParsedBatchBytes);
    // Every batch parsed once now, so a document librsvg refuses fails here, not in a render
    // (the shapes' below, for their ink bounds; those that fit stay parsed).
    for (size_t b = 0; b < scene->objectBatches_->size(); ++b) scene->objectBatches_->handle(b);
    scene->canvas_ = canvasOf(scene->flat_);
    scene->pxPerUnit_ = pxPerUnitOf(scene->flat_, scene->canvas_, docs.preserveAspectRatio);

    // (One move onto librsvg's deep stack for all objects, not one per object.)
    runOnDeepStack([&] {
        for (size_t k = 0; k < docs.objects.size(); ++k) {
            const SvgObject &o = docs.objects[k];
            SceneObject object{
                o.id,    o.layerId,  o.elevation, o.height, o.opacity, o.tinted, o.transmittance,
                o.casts, o.receives, o.filtered,  {},       0,         {},       0};
            object.batch = k / docs.shapeBatches.objectsPerBatch;
            object.bounds = scene->inkBounds(object.batch, o.layerId);
            if (!(object.bounds.width > 0 && object.bounds.height > 0)) continue;  // casts nothing
            object.profile = o.profile;
            if (o.profile.kind == ProfileKind::Plane) {
                const Vector2 u = o.profile.riseDirection();
                object.rise =
                    o.profile.slope *
                    (std::abs(u.x) * object.bounds.width + std::abs(u.y) * object.bounds.height) /
                    2;
            }
            scene->objects_.push_back(object);
        }
    });
    scene->regions_ = docs.regions;
    return scene;
}

Rect Scene::inkBounds(size_t batch, const std::string &id) const {
    // What the object draws, recorded (not rasterized) at one device unit per canvas unit
    // through the same viewport as every render: its extents are where its ink is, whatever
    // the document's width, height and viewBox (librsvg's layer geometry is not: it misplaces
    // objects of documents whose width differs from the viewBox's).
    cairo_surface_t *recording = cairo_recording_surface_create(CAIRO_CONTENT_ALPHA, nullptr);
    cairo_t *cr = cairo_create(recording);
    try {
        draw(*shapeBatches_, batch, ("#" + id).c_str(), cr, PixelGrid{{0, 0}, 1}, 0, 0);
    } catch (...) {
        cairo_destroy(cr);
        cairo_surface_destroy(recording);
        throw;
    }
    cairo_destroy(cr);
    double x = 0, y = 0, w = 0, h = 0;
    cairo_recording_surface_ink_extents(recording, &x, &y, &w, &h);
    cairo_surface_destroy(recording);
    return {x, y, w, h};
}

Scene::~Scene() {
    for (RsvgHandle *h : {full_, flat_})
        if (h) g_object_unref(h);
}

double Scene::tallestTop() const {
    double top = 0;
    for (const auto &o : objects_) top = std::max(top, o.top());
    return top;
}

void Scene::draw(ParsedBatches &batches, size_t batch, const char *id, cairo_t *cr,
                 const PixelGrid &grid, int x0, int y0) const {
    std::lock_guard lock(rsvgMutex_);
    drawLocked(batches.handle(batch), id, cr, grid, x0, y0);
}

void Scene::draw(RsvgHandle *handle, const char *id, cairo_t *cr, const PixelGrid &grid, int x0,
                 int y0) const {
    std::lock_guard lock(rsvgMutex_);
    drawLocked(handle, id, cr, grid, x0, y0);
}

void Scene::drawLocked(RsvgHandle *handle, const char *id, cairo_t *cr, const PixelGrid &grid,
                       int x0, int y0) const {
    const RsvgRectangle viewport{(canvas_.x - grid.origin.x) * grid.scale - x0,
                                 (canvas_.y - grid.origin.y) * grid.scale - y0,
                                 canvas_.width * grid.scale, canvas_.height * grid.scale};
    GError *error = nullptr;
    gboolean ok = false;
    runOnDeepStack([&] {
        ok = id ? rsvg_handle_render_layer(handle, cr, id, &viewport, &error)
                : rsvg_handle_render_document(handle, cr, &viewport, &error);
    });
    if (!ok) {
        const std::string message = error ? error->message : "unknown error";
        if (error) g_error_free(error);
        throw Error(ErrorCode::Parse, "librsvg cannot render the SVG: " + message);
    }
}

void Scene::drawFlat(cairo_t *cr, const PixelGrid &grid, int x0, int y0) const {
    draw(flat_, nullptr, cr, grid, x0, y0);
}

void Scene::drawObject(size_t index, cairo_t *cr, const PixelGrid &grid, int x0, int y0) const {
    const SceneObject &o = objects_.at(index);
    draw(*objectBatches_, o.batch, ("#" + o.layerId).c_str(), cr, grid, x0, y0);
}

void Scene::drawObjectShape(size_t index, cairo_t *cr, const PixelGrid &grid, int x0,
                            int y0) const {
    const SceneObject &o = objects_.at(index);
    draw(*shapeBatches_, o.batch, ("#" + o.layerId).c_str(), cr, grid, x0, y0);
}

void Scene::drawRegion(size_t index, cairo_t *cr, const PixelGrid &grid, int x0, int y0) const {
    draw(full_, ("#" + regions_.at(index).layerId).c_str(), cr, grid, x0, y0);
}

}  // namespace dlls
