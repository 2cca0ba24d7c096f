/** @file
 * dlls_document.h: "dlls.document/1": a light as JSON, and stored inside the SVG itself.
 *
 * The JSON form is versioned ({"format": "dlls.light", "version": 1, ...}), validated on
 * reading (every value in its domain, no unknown keys, no duplicates) and round-trips exactly
 * (numbers are written with the shortest representation that reads back to the same double).
 *
 * Inside an SVG the light lives in one element of its own namespace,
 *   \<metadata id="dlls-light"\>\<dlls:light
 * xmlns:dlls="urn:dlls:light:1"\>JSON\</dlls:light\>\</metadata\> placed first in the root \<svg\>,
 * so the lit design travels as one file. Writing replaces an earlier one and leaves every other
 * byte of the document as it was.
 */
#ifndef DLLS_DOCUMENT_H
#define DLLS_DOCUMENT_H

#include "dlls_core.h"
#include "dlls_light.h"
#include "dlls_light_set.h"
#include "dlls_scene.h"
#include "dlls_types.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_DOCUMENT_ID "dlls.document/1"
#define DLLS_LIGHT_NAMESPACE "urn:dlls:light:1"
/** The largest light JSON accepted (hostile metadata stays cheap to reject). */
#define DLLS_MAX_LIGHT_JSON_BYTES 65536
#define DLLS_MAX_GEL_PATH_BYTES 1024

/** A light as a document stores it: the gestures and the gel it lands. */
typedef struct dlls_stored_light {
    uint32_t struct_size;     /**< sizeof(dlls_stored_light) */
    uint32_t reserved;        /**< 0 */
    dlls_light_params params; /**< params.struct_size must be sizeof params (embedded) */
    /** The gel file, UTF-8, as written in the document (usually relative to the SVG's folder);
     * empty for a white gel. NUL-terminated. */
    char gel[DLLS_MAX_GEL_PATH_BYTES];
} dlls_stored_light;

typedef struct dlls_document_v1 {
    /** [any-thread] Writes the light as JSON (UTF-8, NUL-terminated) into buffer. *length
     * receives the JSON's length without the NUL; when capacity <= that length nothing is
     * written and the call fails with DLLS_ERR_LIMIT (call again with a larger buffer; buffer
     * may be NULL with capacity 0 to ask for the length). Invalid parameters fail like
     * light->validate. */
    dlls_result(DLLS_ABI *light_to_json)(dlls_instance inst, const dlls_stored_light *light,
                                         char *buffer, size_t capacity, size_t *length);

    /** [any-thread] Reads JSON written by light_to_json (or by hand). Malformed, unknown or
     * out-of-domain content fails with DLLS_ERR_PARSE or DLLS_ERR_INVALID_ARGUMENT and a
     * message naming the field; a version this plugin does not read (newer than 1) with
     * DLLS_ERR_UNSUPPORTED; *out is then untouched. Absent fields take the defaults. */
    dlls_result(DLLS_ABI *light_from_json)(dlls_instance inst, const char *json, size_t length,
                                           dlls_stored_light *out);

    /** [any-thread] The light stored in an SVG document: *found is 0 (and *out untouched)
     * when it has none. Malformed SVG or metadata fails with DLLS_ERR_PARSE; two lights fail. */
    dlls_result(DLLS_ABI *svg_read_light)(dlls_instance inst, const uint8_t *svg, size_t length,
                                          dlls_stored_light *out, dlls_bool *found);

    /** [any-thread] The SVG with `light` stored in it (NULL: with any stored light removed).
     * Two-call pattern as in light_to_json (*written receives the size; no NUL is added).
     * The result is checked by reading it back before it is returned. */
    dlls_result(DLLS_ABI *svg_write_light)(dlls_instance inst, const uint8_t *svg, size_t length,
                                           const dlls_stored_light *light, uint8_t *buffer,
                                           size_t capacity, size_t *written);
} dlls_document_v1;

/** "dlls.document/2" (since 1.6): a set of lights as JSON and in the SVG.
 *
 * The set's JSON is {"format": "dlls.lights", "version": 1, "ambient": [r, g, b],
 * "lights": [{"name": ..., "color": [r, g, b], "gel": ..., "texture_rect": ..., ...}]}, each
 * light with the one-light keys but "ambient". It is stored in the same SVG element as one
 * light; reading accepts either form (a one-light document is a set of one, its ambient
 * grey), and dlls.document/1 reads a set only when it is one white light with a grey ambient
 * (else DLLS_ERR_UNSUPPORTED). */
#define DLLS_DOCUMENT_V2_ID "dlls.document/2"

typedef struct dlls_stored_set_light {
    uint32_t struct_size;     /**< sizeof(dlls_stored_set_light) */
    uint32_t reserved;        /**< 0 */
    dlls_light_params params; /**< params.struct_size = sizeof params; params.ambient unused */
    double color[3];          /**< linear RGB factor, as dlls_set_light's */
    double gel_rotation_deg;  /**< as dlls_set_light's */
    char name[DLLS_MAX_LIGHT_NAME_BYTES + 1]; /**< UTF-8, NUL-terminated; "" unnamed */
    char gel[DLLS_MAX_GEL_PATH_BYTES];        /**< as dlls_stored_light's */
} dlls_stored_set_light;

/** Embedded by value, its lights are frozen: each lights[k].struct_size must be
 * sizeof(dlls_stored_set_light); only this outer struct grows. */
typedef struct dlls_stored_light_set {
    uint32_t struct_size; /**< sizeof(dlls_stored_light_set) */
    uint32_t count;       /**< 0..DLLS_MAX_LIGHTS */
    double ambient[3];    /**< linear RGB, each [0, 1] */
    dlls_stored_set_light lights[DLLS_MAX_LIGHTS];
} dlls_stored_light_set;

typedef struct dlls_document_v2 {
    /** [any-thread] The set as JSON; the two-call pattern of light_to_json. */
    dlls_result(DLLS_ABI *light_set_to_json)(dlls_instance inst, const dlls_stored_light_set *set,
                                             char *buffer, size_t capacity, size_t *length);
    /** [any-thread] Reads either form; failures as light_from_json's (*out untouched). */
    dlls_result(DLLS_ABI *light_set_from_json)(dlls_instance inst, const char *json,
                                               size_t length, dlls_stored_light_set *out);
    /** [any-thread] The lights an SVG stores (either form); *found 0 when it stores none. */
    dlls_result(DLLS_ABI *svg_read_lights)(dlls_instance inst, const uint8_t *svg, size_t length,
                                           dlls_stored_light_set *out, dlls_bool *found);
    /** [any-thread] The SVG with `set` stored (NULL: with any stored light removed), as
     * svg_write_light; when the document already stores exactly this set it is returned
     * byte for byte (an older one-light form stays until the lights change). */
    dlls_result(DLLS_ABI *svg_write_lights)(dlls_instance inst, const uint8_t *svg, size_t length,
                                            const dlls_stored_light_set *set, uint8_t *buffer,
                                            size_t capacity, size_t *written);
} dlls_document_v2;

#define DLLS_DOCUMENT_V3_ID "dlls.document/3" /* since ABI 1.9 */

/** "dlls.document/3": dlls.document/2 plus raised elements' profiles written into the SVG. */
typedef struct dlls_document_v3 {
    /** [any-thread] As dlls.document/2's. */
    dlls_result(DLLS_ABI *light_set_to_json)(dlls_instance inst, const dlls_stored_light_set *set,
                                             char *buffer, size_t capacity, size_t *length);
    /** [any-thread] As dlls.document/2's. */
    dlls_result(DLLS_ABI *light_set_from_json)(dlls_instance inst, const char *json, size_t length,
                                               dlls_stored_light_set *out);
    /** [any-thread] As dlls.document/2's. */
    dlls_result(DLLS_ABI *svg_read_lights)(dlls_instance inst, const uint8_t *svg, size_t length,
                                           dlls_stored_light_set *out, dlls_bool *found);
    /** [any-thread] As dlls.document/2's. */
    dlls_result(DLLS_ABI *svg_write_lights)(dlls_instance inst, const uint8_t *svg, size_t length,
                                            const dlls_stored_light_set *set, uint8_t *buffer,
                                            size_t capacity, size_t *written);
    /** [any-thread] The SVG with each named element's data-profile set to its profile
     * (data-profile's grammar; "flat" removes the attribute). Each element must exist and
     * carry data-height, else DLLS_ERR_INVALID_ARGUMENT naming it and nothing is written. The
     * document is parsed and serialized again (its content kept, its bytes not). The
     * two-call pattern of svg_write_lights. */
    dlls_result(DLLS_ABI *svg_write_profiles)(dlls_instance inst, const uint8_t *svg, size_t length,
                                              const dlls_profile_override *profiles, uint32_t count,
                                              uint8_t *buffer, size_t capacity, size_t *written);
} dlls_document_v3;

DLLS_EXTERN_C_END

#endif /* DLLS_DOCUMENT_H */
