/** @file
 * dlls_version.h: ABI version and compatibility policy.
 *
 * Policy: the ABI version is major.minor.patch.
 *   major: a breaking change. A host refuses a plugin whose major differs from its own.
 *   minor: additive only: new interfaces (new ids), new trailing struct fields, new result codes,
 *          new enum values. A host built for 1.M works with any plugin 1.N, N >= M, and with
 *          an older plugin (N < M) as long as it only asks for interfaces that plugin has.
 *   patch: no ABI change at all.
 * A published struct layout or function table never changes; a changed interface is published
 * under a new id ("dlls.light/2") and the old one stays.
 *
 * History:
 *   1.0.0  dlls.core/1, dlls.light/1 (gestures -> derived light, slope-form helpers),
 *          dlls.scene/1, dlls.gel/1, dlls.render/1, dlls.image-io/1.
 *   1.1.0  dlls.progressive/1 (accumulators), dlls.image-stream/1 (tiled EXR/TIFF output);
 *          dlls_render_stats gains pass, hard_passes,
 *          penumbra_samples, converged, estimated_error and work counters (trailing fields);
 *          draft, preview and final become the analytic/hard-shadow split paths.
 *   1.2.0  dlls.edit/1 (on-canvas handles, hit-testing, drag gestures) and dlls.document/1
 *          (light JSON, the light stored in the SVG's metadata).
 *   1.3.0  dlls_scene_info gains px_per_unit (trailing field: physical document sizes, for
 *          renders at a DPI); occluder outlines kept to a sub-pixel at every level.
 *   1.4.0  dlls.gel/2 (load_stored: a document's gel, confined to its folder); gels are PNG,
 *          JPEG, EXR or SVG by their bytes (TIFF gels no longer read); scenes never let
 *          librsvg open a file (docs/scenes.md, "Limits and confinement").
 *   1.5.0  dlls_scene_desc gains allowed_dirs, allowed_count (trailing fields: folders a
 *          document's files may come from besides base_dir); dlls.image-io/2 (write_with:
 *          16-bit PNG, the resolution recorded); dlls.gel/3 (load_embedded: a stored light's
 *          gel "#id" in the document itself); renders bit-identical under window splits with
 *          blur too.
 *   1.6.0  dlls.render/2 and dlls.progressive/2: a set of up to 16 lights (dlls_light_set.h),
 *          each with its own gel and colour, the ambient as an RGB fraction of the set;
 *          dlls.document/2 (several stored lights).
 *   1.7.0  dlls.light_fields/1: the light's parameters described (name, unit, domain,
 *          default, JSON key), the table the plugin itself validates and converts by.
 *   1.8.0  dlls.render/2's light map and brighten composites (DLLS_COMPOSITE_LIGHT_MAP,
 *          DLLS_COMPOSITE_BRIGHTEN).
 *   1.9.0  height profiles: data-profile (bevel, round, dome, plane) shades, self-shadows and
 *          casts its shape; dlls_scene_desc gains profiles, profile_count (trailing fields:
 *          overrides by id), dlls_object_info gains top and profile.
 */
#ifndef DLLS_VERSION_H
#define DLLS_VERSION_H

#include "dlls_platform.h"

#define DLLS_ABI_VERSION_MAJOR 1u
#define DLLS_ABI_VERSION_MINOR 9u
#define DLLS_ABI_VERSION_PATCH 0u

typedef struct dlls_version {
    uint32_t major;
    uint32_t minor;
    uint32_t patch;
} dlls_version;

/** True when a plugin reporting `plugin` can be used by a host built against these headers.
 * Minor mismatches are allowed in both directions (see the policy above); interfaces the
 * plugin lacks are reported as NULL by get_interface. */
static inline dlls_bool dlls_version_is_compatible(dlls_version plugin) {
    return plugin.major == DLLS_ABI_VERSION_MAJOR ? DLLS_TRUE : DLLS_FALSE;
}

#endif /* DLLS_VERSION_H */
