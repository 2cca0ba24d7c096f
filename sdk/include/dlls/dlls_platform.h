/** @file
 * dlls_platform.h: calling convention, export and linkage macros for the DLLS C ABI.
 *
 * Every function pointer in the ABI carries DLLS_ABI so that the calling convention is fixed on
 * every platform (it is __cdecl on 32-bit Windows and empty elsewhere).
 */
#ifndef DLLS_PLATFORM_H
#define DLLS_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define DLLS_ABI __cdecl
#define DLLS_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define DLLS_ABI
#define DLLS_EXPORT __attribute__((visibility("default")))
#else
#define DLLS_ABI
#define DLLS_EXPORT
#endif

#ifdef __cplusplus
#define DLLS_EXTERN_C_BEGIN extern "C" {
#define DLLS_EXTERN_C_END }
#else
#define DLLS_EXTERN_C_BEGIN
#define DLLS_EXTERN_C_END
#endif

/** Booleans cross the ABI as uint32_t: 0 is false, anything else is true. */
typedef uint32_t dlls_bool;
#define DLLS_FALSE 0u
#define DLLS_TRUE 1u

/* Thread-safety vocabulary used in every function comment:
 *   [any-thread]      may be called from any thread, concurrently with anything.
 *   [instance-serial] calls on one instance (or on objects created from it) must not overlap
 *                     each other; different instances are independent.
 *   [reentrant]       may be called concurrently from several threads, also on one object
 *                     (the object is an immutable snapshot).
 *   [object-serial]   may be called concurrently on different objects; calls on one object
 *                     (the handle argument) must not overlap.
 * Ownership vocabulary: [in], [out], [optional] (may be NULL), [borrowed: valid until X],
 * [transfer: release with Y]. Memory the plugin allocates is only released by plugin functions. */

#endif /* DLLS_PLATFORM_H */
