/** @file
 * dlls_result.h: result codes. Values are stable and never reused. */
#ifndef DLLS_RESULT_H
#define DLLS_RESULT_H

#include "dlls_platform.h"

typedef int32_t dlls_result;

enum {
    DLLS_OK = 0,
    DLLS_ERR_INVALID_ARGUMENT = 1, /**< a value is out of its domain (NaN, negative size, ...) */
    DLLS_ERR_NULL_POINTER = 2,     /**< a required pointer argument is NULL */
    DLLS_ERR_INVALID_HANDLE = 3,   /**< NULL, destroyed or foreign handle */
    DLLS_ERR_STRUCT_SIZE = 4,      /**< struct_size below the struct's first (1.0) layout */
    DLLS_ERR_VERSION_MISMATCH = 5, /**< incompatible ABI version */
    DLLS_ERR_NOT_INITIALIZED = 6,  /**< dlls_entry.init was not called (or deinit was) */
    DLLS_ERR_INVALID_STATE = 7,    /**< a call made in the wrong order */
    DLLS_ERR_OUT_OF_MEMORY = 8,
    DLLS_ERR_IO = 9,           /**< a file could not be read or written */
    DLLS_ERR_PARSE = 10,       /**< malformed input data (SVG, image, JSON) */
    DLLS_ERR_LIMIT = 11,       /**< input exceeds a documented budget (pixels, elements, bytes) */
    DLLS_ERR_CANCELLED = 12,   /**< the host cancelled the operation */
    DLLS_ERR_UNSUPPORTED = 13, /**< a feature, format or struct field this plugin does not know */
    DLLS_ERR_INTERNAL = 14,    /**< a bug in the plugin; the message says more */
    DLLS_RESULT_FORCE_32BIT = 0x7FFFFFFF
};

#endif /* DLLS_RESULT_H */
