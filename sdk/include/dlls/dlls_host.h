/** @file
 * dlls_host.h: what the host tells the plugin about itself.
 *
 * Every service is optional: a host may pass NULL for get_interface, and get_interface may
 * return NULL for any id. An interface that is offered is complete (no NULL members).
 */
#ifndef DLLS_HOST_H
#define DLLS_HOST_H

#include "dlls_platform.h"

DLLS_EXTERN_C_BEGIN

typedef struct dlls_host dlls_host;

struct dlls_host {
    uint32_t struct_size; /**< sizeof(dlls_host) */
    uint32_t reserved;    /**< must be 0 */
    void *host_data;      /**< [optional] opaque to the plugin */
    const char *name;     /**< [optional] UTF-8, e.g. "MyDraw" */
    const char *version;  /**< [optional] UTF-8, e.g. "3.2.1" */
    /** [optional] [any-thread] Returns the host's implementation of interface `id`, or NULL.
     * The pointer must stay valid while any instance created with this host lives, and
     * repeated calls with one id return the same pointer. */
    const void *(DLLS_ABI *get_interface)(const dlls_host *host, const char *id);
};

/** "dlls.host-log/1": the plugin reports diagnostics here (otherwise it stays silent). */
#define DLLS_HOST_LOG_ID "dlls.host-log/1"
enum {
    DLLS_LOG_DEBUG = 0,
    DLLS_LOG_INFO = 1,
    DLLS_LOG_WARNING = 2,
    DLLS_LOG_ERROR = 3,
    DLLS_LOG_HOST_MISBEHAVING = 4 /**< the host broke a contract (wrong struct size, ...) */
};
typedef struct dlls_host_log_v1 {
    /** [any-thread] message is UTF-8, [borrowed: valid during the call]. */
    void(DLLS_ABI *log)(const dlls_host *host, int32_t severity, const char *message);
} dlls_host_log_v1;

DLLS_EXTERN_C_END

#endif /* DLLS_HOST_H */
