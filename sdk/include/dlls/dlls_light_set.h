/** @file
 * dlls_light_set.h (since 1.6): several lights in one render.
 *
 *   E = sum_i color_i * E_i
 *
 * Each light has its own gestures, gel and shadows (E_i as dlls.render/1 renders it alone);
 * color_i tints it (linear RGB). An object casts shadows only for the lights its data-casts
 * names ("none": for none; absent: for all) and its area receives only the lights its
 * data-receives names; no_shadow_ids and no_light_ids add exclusions per light. The ambient
 * belongs to the set and is applied once:
 *   lit = backdrop * (ambient + (1 - ambient) * E)   per channel.
 * dlls.render/1 and dlls.progressive/1 are the one-light set {params, gel, color 1,1,1,
 * name NULL} with ambient params.ambient on every channel, and give the same bits.
 */
#ifndef DLLS_LIGHT_SET_H
#define DLLS_LIGHT_SET_H

#include "dlls_light.h"
#include "dlls_scene.h"

DLLS_EXTERN_C_BEGIN

/** The most lights one set holds. */
#define DLLS_MAX_LIGHTS 16
/** A light's name, UTF-8, at most this many bytes before its NUL. */
#define DLLS_MAX_LIGHT_NAME_BYTES 63
/** The most ids in one light's no_shadow_ids or no_light_ids. */
#define DLLS_MAX_MASK_IDS 4096
/** The largest |gel_rotation_deg|. */
#define DLLS_MAX_GEL_ROTATION_DEG 1e6
/** The largest colour component (as intensity: irradiance stays a finite float). */
#define DLLS_MAX_LIGHT_COLOR 1e30

typedef struct dlls_set_light {
    uint32_t struct_size;     /**< sizeof(dlls_set_light) */
    uint32_t reserved;        /**< must be 0 */
    dlls_light_params params; /**< params.struct_size = sizeof params; params.ambient unused */
    dlls_gel gel;             /**< [optional] NULL: white */
    double color[3];          /**< linear RGB factor of this light's irradiance, each in [0,
                               * DLLS_MAX_LIGHT_COLOR]; 1,1,1 leaves it as rendered alone */
    /** [optional] NULL or "": unnamed. Names are unique within a set; an accumulator matches a
     * named light to its cached passes by name (unnamed ones by position), so adding, removing
     * or reordering named lights re-renders none of the others. */
    const char *name;
    /** The gel's rotation about the texture rectangle's centre, degrees from +x toward +y (as
     * SVG's rotate()), |value| <= DLLS_MAX_GEL_ROTATION_DEG; the gel coordinate becomes
     * u = R(-phi)(p - c_t + kappa) / (w, h) + 1/2. Normalization is unchanged. */
    double gel_rotation_deg;
    /** [optional] Per-light masks besides the objects' own data-casts / data-receives: ids of
     * raised objects that cast no shadow under this light, and of raised objects whose area
     * receives none of its light (each id must name a raised object of the scene; at most
     * DLLS_MAX_MASK_IDS each). */
    const char *const *no_shadow_ids;
    const char *const *no_light_ids;
    uint32_t no_shadow_count;
    uint32_t no_light_count;
} dlls_set_light;

typedef struct dlls_light_set {
    uint32_t struct_size; /**< sizeof(dlls_light_set) */
    uint32_t count;       /**< 0..DLLS_MAX_LIGHTS (0: only the ambient lights the art) */
    /** count lights, each lights[0].struct_size bytes apart (they must all have it). */
    const dlls_set_light *lights;
    double ambient[3]; /**< linear RGB fraction of the art's colour kept in full shadow, [0, 1] */
} dlls_light_set;

DLLS_EXTERN_C_END

#endif /* DLLS_LIGHT_SET_H */
