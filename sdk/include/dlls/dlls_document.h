/* dlls_document.h: "dlls.document/1": a light as JSON, and stored inside the SVG itself.
 *
 * The JSON form is versioned ({"format": "dlls.light", "version": 1, ...}), validated on
 * reading (every value in its domain, no unknown keys, no duplicates) and round-trips exactly
 * (numbers are written with the shortest representation that reads back to the same double).
 *
 * Inside an SVG the light lives in one element of its own namespace,
 *   <metadata id="dlls-light"><dlls:light
 * xmlns:dlls="urn:dlls:light:1">JSON</dlls:light></metadata> placed first in the root <svg>, so the
 * lit design travels as one file. Writing replaces an earlier one and leaves every other byte of
 * the document as it was.
 */
#ifndef DLLS_DOCUMENT_H
#define DLLS_DOCUMENT_H

#include "dlls_core.h"
#include "dlls_light.h"
#include "dlls_types.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_DOCUMENT_ID "dlls.document/1"
#define DLLS_LIGHT_NAMESPACE "urn:dlls:light:1"
/* The largest light JSON accepted (hostile metadata stays cheap to reject). */
#define DLLS_MAX_LIGHT_JSON_BYTES 65536
#define DLLS_MAX_GEL_PATH_BYTES 1024

/* A light as a document stores it: the gestures and the gel it lands. */
typedef struct dlls_stored_light {
    uint32_t struct_size;     /* sizeof(dlls_stored_light) */
    uint32_t reserved;        /* 0 */
    dlls_light_params params; /* params.struct_size must be set too */
    /* The gel file, UTF-8, as written in the document (usually relative to the SVG's folder);
     * empty for a white gel. NUL-terminated. */
    char gel[DLLS_MAX_GEL_PATH_BYTES];
} dlls_stored_light;

typedef struct dlls_document_v1 {
    /* [any-thread] Writes the light as JSON (UTF-8, NUL-terminated) into buffer. *length
     * receives the JSON's length without the NUL; when capacity <= that length nothing is
     * written and the call fails with DLLS_ERR_LIMIT (call again with a larger buffer; buffer
     * may be NULL with capacity 0 to ask for the length). Invalid parameters fail like
     * light->validate. */
    dlls_result(DLLS_ABI *light_to_json)(dlls_instance inst, const dlls_stored_light *light,
                                         char *buffer, size_t capacity, size_t *length);

    /* [any-thread] Reads JSON written by light_to_json (or by hand). Malformed, unknown or
     * out-of-domain content fails with DLLS_ERR_PARSE or DLLS_ERR_INVALID_ARGUMENT and a
     * message naming the field; a version this plugin does not read (newer than 1) with
     * DLLS_ERR_UNSUPPORTED; *out is then untouched. Absent fields take the defaults. */
    dlls_result(DLLS_ABI *light_from_json)(dlls_instance inst, const char *json, size_t length,
                                           dlls_stored_light *out);

    /* [any-thread] The light stored in an SVG document: *found is 0 (and *out untouched)
     * when it has none. Malformed SVG or metadata fails with DLLS_ERR_PARSE; two lights fail. */
    dlls_result(DLLS_ABI *svg_read_light)(dlls_instance inst, const uint8_t *svg, size_t length,
                                          dlls_stored_light *out, dlls_bool *found);

    /* [any-thread] The SVG with `light` stored in it (NULL: with any stored light removed).
     * Two-call pattern as in light_to_json (*written receives the size; no NUL is added).
     * The result is checked by reading it back before it is returned. */
    dlls_result(DLLS_ABI *svg_write_light)(dlls_instance inst, const uint8_t *svg, size_t length,
                                           const dlls_stored_light *light, uint8_t *buffer,
                                           size_t capacity, size_t *written);
} dlls_document_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_DOCUMENT_H */
