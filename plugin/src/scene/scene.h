// scene.h: an immutable SVG scene: the canvas, its raised objects and the librsvg documents
// that draw it. Built once from bytes; rendered from any thread (librsvg calls are serialized
// inside, since an RsvgHandle is not thread-safe).
#pragma once

#include <cairo.h>

#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/pixel_grid.h"
#include "io/confined_file.h"
#include "scene/svg_objects.h"

typedef struct _RsvgHandle RsvgHandle;

namespace dlls {

class ParsedBatches;

// Bytes of batch documents a scene keeps parsed at a time, per kind (art, shapes): librsvg's
// parse of 2 MiB of elements is some 40 MiB (a map of 10 000 buildings stays parsed whole).
inline constexpr size_t kParsedBatchBytes = size_t(2) << 20;

struct SceneObject {
    std::string id;                                // as the document names it
    std::string layerId;                           // what librsvg draws it by
    double elevation = 0, height = 0;              // z in [elevation, elevation + height]
    double opacity = 1;                            // transmits 1 - opacity (grey), unless tinted
    bool tinted = false;                           // transmits `transmittance` per channel instead
    std::array<double, 3> transmittance{0, 0, 0};  // linear
    LightList casts, receives;  // the lights it casts for / receives (data-casts, data-receives)
    bool filtered = false;      // a filter applies to it (svg_objects.h)
    Rect bounds;                // ink bounds in canvas units
    size_t batch = 0;           // the batch documents that draw it
    // The top's shape (data-profile). A plane's top is elevation + height at the bounds'
    // centre and rises by `rise` to its highest corner; the other profiles reach
    // elevation + height at their highest.
    HeightProfile profile;
    double rise = 0;
    double top() const { return elevation + height + rise; }  // the highest point
};

class Scene {
  public:
    // svg: the document bytes; baseDir: where relative references may resolve (empty: only
    // data: URLs); overrides: per-id heights that replace data-height.
    static std::shared_ptr<const Scene> load(std::span<const uint8_t> svg,
                                             const std::string &baseDir,
                                             const std::vector<HeightOverride> &overrides);
    // The same, with references resolving in files.baseDir and into files.extraRoots, and
    // `profiles` replacing the data-profile of the raised elements they name.
    static std::shared_ptr<const Scene> load(std::span<const uint8_t> svg, const Confinement &files,
                                             const std::vector<HeightOverride> &overrides,
                                             const std::vector<ProfileOverride> &profiles = {});
    ~Scene();
    Scene(const Scene &) = delete;
    Scene &operator=(const Scene &) = delete;

    const Rect &canvas() const { return canvas_; }
    // CSS pixels (1/96 inch) per canvas unit, from the root's width and height (mm, cm, in,
    // pt, pc, px) against its viewBox, as preserveAspectRatio fits one into the other (meet:
    // the smaller ratio, slice: the larger, none: the horizontal one); 1 when the document
    // gives no absolute width and height (its user units are then CSS pixels).
    double pxPerUnit() const { return pxPerUnit_; }
    const std::vector<SceneObject> &objects() const { return objects_; }
    // Flat elements with data-receives (scene/svg_objects.h).
    const std::vector<SvgRegion> &regions() const { return regions_; }
    double tallestTop() const;

    // Draws into `cr` (whose device space is the pixel grid's pixels, translated so that pixel
    // (x0, y0) is at the surface origin). Thread-safe.
    void drawFlat(cairo_t *cr, const PixelGrid &grid, int x0, int y0) const;
    void drawObject(size_t index, cairo_t *cr, const PixelGrid &grid, int x0, int y0) const;
    void drawObjectShape(size_t index, cairo_t *cr, const PixelGrid &grid, int x0, int y0) const;
    // A data-receives region as it is drawn (its coverage masks the lights it does not name).
    void drawRegion(size_t index, cairo_t *cr, const PixelGrid &grid, int x0, int y0) const;

  private:
    Scene() = default;
    Rect inkBounds(size_t batch, const std::string &id) const;
    void draw(RsvgHandle *handle, const char *id, cairo_t *cr, const PixelGrid &grid, int x0,
              int y0) const;
    void draw(ParsedBatches &batches, size_t batch, const char *id, cairo_t *cr,
              const PixelGrid &grid, int x0, int y0) const;
    void drawLocked(RsvgHandle *handle, const char *id, cairo_t *cr, const PixelGrid &grid, int x0,
                    int y0) const;  // (rsvgMutex_ held)

    Rect canvas_;
    double pxPerUnit_ = 1;
    std::vector<SceneObject> objects_;
    std::vector<SvgRegion> regions_;
    RsvgHandle *full_ = nullptr, *flat_ = nullptr;
    // Per batch of objects (scene/svg_object_batches.h): their art, their shapes, parsed on
    // demand (scene/parsed_batches.h; guarded by rsvgMutex_).
    std::unique_ptr<ParsedBatches> objectBatches_, shapeBatches_;
    mutable std::mutex rsvgMutex_;
};

}  // namespace dlls
