/** @file
 * dlls_core.h: "dlls.core/1": instances and error reporting.
 *
 * An instance is the plugin's per-host context: it owns the error messages of the calls made
 * with it, and every object created with it. Destroy objects before their instance.
 */
#ifndef DLLS_CORE_H
#define DLLS_CORE_H

#include "dlls_host.h"
#include "dlls_result.h"

DLLS_EXTERN_C_BEGIN

#define DLLS_CORE_ID "dlls.core/1"

typedef struct dlls_instance_t *dlls_instance;

typedef struct dlls_core_v1 {
    /** [any-thread] Creates an instance. host is [optional] and [borrowed: must outlive the
     * instance]. *out is [transfer: release with instance_destroy]. */
    dlls_result(DLLS_ABI *instance_create)(const dlls_host *host, dlls_instance *out);

    /** [object-serial] (not concurrently with other calls on inst) NULL is ignored; a handle that
     * was already destroyed is detected and ignored. */
    void(DLLS_ABI *instance_destroy)(dlls_instance inst);

    /** [any-thread] Copies the message of the last failed call made *on this thread* with inst
     * (or, when inst is NULL or invalid, the last failure on this thread that had no valid
     * instance) into buf as NUL-terminated UTF-8, truncated to capacity. buf may be NULL when
     * capacity is 0. Returns the full message length in bytes, without the NUL (0: no error). */
    uint64_t(DLLS_ABI *last_error)(dlls_instance inst, char *buf, uint64_t capacity);

    /** [any-thread] A static name for a result code, e.g. "DLLS_ERR_INVALID_ARGUMENT"; never
     * NULL. [borrowed: valid until the module is unloaded] */
    const char *(DLLS_ABI *result_name)(dlls_result result);
} dlls_core_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_CORE_H */
