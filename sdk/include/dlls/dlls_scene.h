/** @file
 * dlls_scene.h: "dlls.scene/1" (SVG scenes with per-object heights) and "dlls.gel/1" (gels).
 *
 * A scene is an immutable snapshot of one SVG document: build it once, render it from any
 * number of threads. Raised objects come from data-height / data-elevation attributes (the
 * element's or its nearest ancestor's; a group with data-height is one object) or from
 * overrides by element id. Untrusted input is the norm: before librsvg sees a document it is
 * checked against caps librsvg lacks (docs/scenes.md, "Limits and confinement": size, elements,
 * attributes, text, nesting with \<use\> expanded, feTurbulence octaves, embedded image headers and
 * pixels; entity declarations, XInclude, \@import and references to other files refused), and every
 * image it names is read by the plugin, only inside base_dir or allowed_dirs after symlinks (no
 * base_dir: only data: URLs), checked the same way and inlined; librsvg itself never opens a
 * file and nothing is fetched from the network.
 */
#ifndef DLLS_SCENE_H
#define DLLS_SCENE_H

#include "dlls_core.h"
#include "dlls_types.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_SCENE_ID "dlls.scene/1"
#define DLLS_GEL_ID "dlls.gel/1"
#define DLLS_GEL_V2_ID "dlls.gel/2" /* since ABI 1.4 */
#define DLLS_GEL_V3_ID "dlls.gel/3" /* since ABI 1.5 */

typedef struct dlls_scene_t *dlls_scene;
typedef struct dlls_gel_t *dlls_gel;

/** The largest SVG document a scene accepts (hosts can refuse larger files before reading). */
#define DLLS_MAX_SCENE_BYTES (64u << 20)

typedef struct dlls_height_override {
    const char *id;   /**< element id, UTF-8 */
    double height;    /**< > 0 raises the element; 0 makes it flat */
    double elevation; /**< >= 0: the object occupies z in [elevation, elevation + height] */
} dlls_height_override;

/** ABI 1.9: a raised element's top shape by id, replacing its data-profile: "flat", "bevel W",
 * "round W", "dome" or "plane SLOPE ANGLE" (docs/scenes.md, "Relief"). */
typedef struct dlls_profile_override {
    const char *id;      /**< element id, UTF-8; the element must be raised */
    const char *profile; /**< data-profile's grammar, UTF-8 */
} dlls_profile_override;

typedef struct dlls_scene_desc {
    uint32_t struct_size;    /**< sizeof(dlls_scene_desc) */
    uint32_t override_count; /**< entries in overrides */
    const uint8_t *svg_data; /**< [borrowed: during the call] the SVG document */
    uint64_t svg_size;
    const char *base_dir; /**< [optional] directory relative references resolve in */
    const dlls_height_override *overrides; /**< [optional] [borrowed: during the call] */
    /** ABI 1.5: further folders the document's files may resolve into, after every symlink
     * (a shared asset library, say), besides base_dir. [optional] [borrowed: during the call]
     * allowed_count entries; hosts of 1.4 and before pass a struct_size without them. */
    const char *const *allowed_dirs;
    uint32_t allowed_count;
    uint32_t reserved; /**< 0 */
    /** ABI 1.9: profiles replacing the data-profile of the raised elements they name.
     * [optional] [borrowed: during the call] profile_count entries; hosts of 1.8 and before
     * pass a struct_size without them. */
    const dlls_profile_override *profiles;
    uint32_t profile_count;
    uint32_t reserved2; /**< 0 */
} dlls_scene_desc;

typedef struct dlls_scene_info {
    uint32_t struct_size;   /**< sizeof(dlls_scene_info) */
    uint32_t object_count;  /**< raised objects */
    dlls_rect_d canvas;     /**< the viewBox (or 0, 0, width, height) in canvas units */
    double tallest_top;     /**< highest elevation + height; 0 without raised objects */
    double auto_gel_height; /**< the gel height used when a light's gel_height is 0 */
    /** ABI 1.3: CSS pixels (1/96 inch) per canvas unit, from the root's absolute width and
     * height against its viewBox (preserveAspectRatio meet: the smaller ratio, slice: the
     * larger, none: the horizontal one); 1 without them. A render at D dots per inch uses
     * scale = px_per_unit * D / 96. 0 from plugins before 1.3. */
    double px_per_unit;
} dlls_scene_info;

#define DLLS_ID_CAPACITY 256
#define DLLS_PROFILE_CAPACITY 64
typedef struct dlls_object_info {
    uint32_t struct_size; /**< sizeof(dlls_object_info) */
    uint32_t reserved;
    char id[DLLS_ID_CAPACITY]; /**< NUL-terminated, truncated if longer */
    double height, elevation;
    double opacity;     /**< transmits 1 - opacity */
    dlls_rect_d bounds; /**< ink bounds in canvas units */
    /** ABI 1.9: the highest point of the top (elevation + height, and a tilted plane's rise),
     * and the top's shape in data-profile's grammar ("flat" without one), NUL-terminated.
     * Hosts of 1.8 and before pass a struct_size without them. */
    double top;
    char profile[DLLS_PROFILE_CAPACITY];
} dlls_object_info;

typedef struct dlls_scene_v1 {
    /** [any-thread] Parses and measures the scene. *out is [transfer: release with destroy]. */
    dlls_result(DLLS_ABI *create)(dlls_instance inst, const dlls_scene_desc *desc, dlls_scene *out);
    /** [object-serial] (not concurrently with renders of this scene) NULL and destroyed handles are
     * ignored. */
    void(DLLS_ABI *destroy)(dlls_scene scene);
    /** [reentrant] */
    dlls_result(DLLS_ABI *get_info)(dlls_instance inst, dlls_scene scene, dlls_scene_info *out);
    /** [reentrant] index < object_count, in document order. */
    dlls_result(DLLS_ABI *get_object)(dlls_instance inst, dlls_scene scene, uint32_t index,
                                      dlls_object_info *out);
} dlls_scene_v1;

typedef struct dlls_gel_v1 {
    /** [any-thread] Reads a gel file the host names: PNG, JPEG (8/16-bit: sRGB, linearized),
     * EXR (linear), or SVG (the scene's checks, then librsvg). The format comes from the
     * file's first bytes, never its name; other formats (TIFF, DDS, BMP...) fail with
     * DLLS_ERR_UNSUPPORTED. Headers are checked before decoding: at most 16 Mpx and 16384 per
     * side (DLLS_ERR_LIMIT), 256 MiB per file. Alpha multiplies the transmission. */
    dlls_result(DLLS_ABI *load_file)(dlls_instance inst, const char *path, dlls_gel *out);
    /** [any-thread] A gel from host pixels: DLLS_PIXEL_RGBA_F32 (linear, straight alpha) or
     * DLLS_PIXEL_RGBA8_SRGB. The pixels are copied. */
    dlls_result(DLLS_ABI *create)(dlls_instance inst, const dlls_image_view *pixels, dlls_gel *out);
    /** [object-serial] (not concurrently with renders using this gel) NULL and destroyed
     * handles are ignored. */
    void(DLLS_ABI *destroy)(dlls_gel gel);
} dlls_gel_v1;

/** "dlls.gel/2": dlls.gel/1 plus the gel a document names. */
typedef struct dlls_gel_v2 {
    /** [any-thread] As dlls.gel/1's. */
    dlls_result(DLLS_ABI *load_file)(dlls_instance inst, const char *path, dlls_gel *out);
    /** [any-thread] As dlls.gel/1's. */
    dlls_result(DLLS_ABI *create)(dlls_instance inst, const dlls_image_view *pixels, dlls_gel *out);
    /** [object-serial] As dlls.gel/1's. */
    void(DLLS_ABI *destroy)(dlls_gel gel);
    /** [any-thread] The gel a document names (a stored light's gel): reference is a path
     * relative to document_dir, an absolute path or a file: URL (percent escapes decoded). It
     * must resolve, after every symlink, inside document_dir or one of allowed_dirs (count
     * entries; [optional] when count is 0): otherwise DLLS_ERR_IO, naming where it led, and
     * nothing is read. Then as load_file. */
    dlls_result(DLLS_ABI *load_stored)(dlls_instance inst, const char *document_dir,
                                       const char *reference, const char *const *allowed_dirs,
                                       uint32_t allowed_count, dlls_gel *out);
} dlls_gel_v2;

/** "dlls.gel/3": dlls.gel/2 plus the gel a document embeds. */
typedef struct dlls_gel_v3 {
    /** [any-thread] As dlls.gel/1's. */
    dlls_result(DLLS_ABI *load_file)(dlls_instance inst, const char *path, dlls_gel *out);
    /** [any-thread] As dlls.gel/1's. */
    dlls_result(DLLS_ABI *create)(dlls_instance inst, const dlls_image_view *pixels, dlls_gel *out);
    /** [object-serial] As dlls.gel/1's. */
    void(DLLS_ABI *destroy)(dlls_gel gel);
    /** [any-thread] As dlls.gel/2's. */
    dlls_result(DLLS_ABI *load_stored)(dlls_instance inst, const char *document_dir,
                                       const char *reference, const char *const *allowed_dirs,
                                       uint32_t allowed_count, dlls_gel *out);
    /** [any-thread] The gel a document embeds: a stored light's gel "#id" names the element
     * with that id (an \<image\> in \<defs\>, say) whose href is a data: URL of a PNG, JPEG, EXR or
     * SVG; decoded with load_file's checks. No file is read. DLLS_ERR_PARSE when no element
     * has the id, DLLS_ERR_UNSUPPORTED when its href is not a data: URL. id is without '#'. */
    dlls_result(DLLS_ABI *load_embedded)(dlls_instance inst, const uint8_t *svg, uint64_t svg_size,
                                         const char *id, dlls_gel *out);
} dlls_gel_v3;

DLLS_EXTERN_C_END

#endif /* DLLS_SCENE_H */
