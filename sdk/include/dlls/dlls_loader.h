/** @file
 * dlls_loader.h: finding and loading the plugin module from C (header-only; link -ldl).
 *
 * The search is dlls/cpp/loader.hpp's: $DLLS_PLUGIN (a file); each folder of $DLLS_PLUGIN_PATH
 * (colon-separated); DLLS_PLUGIN_DIR, the installed SDK's plugin folder (find_package(dlls)
 * defines it; a pkg-config build gets it from dlls_plugin_dir.h, which installing the SDK
 * writes); beside the executable; ../lib/dlls from the executable's folder.
 *
 *   char path[4096], why[512];
 *   void *module;
 *   const dlls_plugin_entry *entry;
 *   if (!dlls_find_plugin(path, sizeof path, why, sizeof why) ||
 *       !(entry = dlls_load_plugin(path, &module, why, sizeof why))) { puts(why); return 1; }
 *   ...
 *   dlls_unload_plugin(entry, module);
 */
#ifndef DLLS_LOADER_H
#define DLLS_LOADER_H

/** (readlink is POSIX: a strict C99 or C11 host without feature macros gets it from here when
 * this header comes first; otherwise define _POSIX_C_SOURCE 200809L yourself.) */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE) && !defined(_DEFAULT_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "dlls.h"

#if defined(DLLS_HAVE_PLUGIN_DIR_H) && !defined(DLLS_PLUGIN_DIR)
#include "dlls_plugin_dir.h"
#endif

DLLS_EXTERN_C_BEGIN

/** Appends "folder/libdlls.so" to the search's log and tries it: 1 when readable (then path). */
static inline int dlls_loader_try_folder_(const char *folder, size_t length, char *path,
                                          size_t size, char *looked, size_t looked_size) {
    if (length == 0) return 0;
    if (looked && looked_size > 0) {
        const size_t used = strlen(looked);
        if (used + length + 3 < looked_size) {
            if (used > 0) strcat(looked, ", ");
            strncat(looked, folder, length);
        }
    }
    if (length + sizeof "/libdlls.so" > size) return 0;
    memcpy(path, folder, length);
    memcpy(path + length, "/libdlls.so", sizeof "/libdlls.so");
    return access(path, R_OK) == 0;
}

/** Finds the plugin module: 1 with its path in `path`; 0 with a message naming every folder
 * looked in, in `why` ([optional]). */
static inline int dlls_find_plugin(char *path, size_t size, char *why, size_t why_size) {
    char looked[2048] = "";
    const char *file = getenv("DLLS_PLUGIN");
    const char *list = getenv("DLLS_PLUGIN_PATH");
    char exe[4096];
    ssize_t n;
    if (file && *file) {
        if (strlen(file) + 1 > size) return 0;
        memcpy(path, file, strlen(file) + 1);
        return 1;
    }
    while (list && *list) {
        const char *end = strchr(list, ':');
        const size_t length = end ? (size_t)(end - list) : strlen(list);
        if (dlls_loader_try_folder_(list, length, path, size, looked, sizeof looked)) return 1;
        list = end ? end + 1 : NULL;
    }
#ifdef DLLS_PLUGIN_DIR
    if (dlls_loader_try_folder_(DLLS_PLUGIN_DIR, strlen(DLLS_PLUGIN_DIR), path, size, looked,
                                sizeof looked))
        return 1;
#endif
    n = readlink("/proc/self/exe", exe, sizeof exe - 16);
    if (n > 0) {
        char *slash;
        exe[n] = '\0';
        slash = strrchr(exe, '/');
        if (slash) {
            *slash = '\0';
            if (dlls_loader_try_folder_(exe, strlen(exe), path, size, looked, sizeof looked))
                return 1;
            strcat(exe, "/../lib/dlls");
            if (dlls_loader_try_folder_(exe, strlen(exe), path, size, looked, sizeof looked))
                return 1;
        }
    }
    if (why && why_size > 0)
        snprintf(why, why_size, "no libdlls.so in %s (set DLLS_PLUGIN_PATH or DLLS_PLUGIN)",
                 looked[0] ? looked : "any folder");
    return 0;
}

/** Loads the module at `path` (RTLD_NOW | RTLD_LOCAL: its dependencies stay out of the host's
 * namespace), checks its ABI and initializes it. NULL with a message in `why` ([optional]). */
static inline const dlls_plugin_entry *dlls_load_plugin(const char *path, void **module,
                                                        char *why, size_t why_size) {
    const dlls_plugin_entry *entry;
    *module = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!*module) {
        const char *error = dlerror();
        if (why && why_size > 0)
            snprintf(why, why_size, "cannot load plugin %s: %s", path, error ? error : "?");
        return NULL;
    }
    entry = (const dlls_plugin_entry *)dlsym(*module, DLLS_ENTRY_SYMBOL);
    if (!entry || !dlls_version_is_compatible(entry->abi_version) || entry->init() != DLLS_OK) {
        if (why && why_size > 0)
            snprintf(why, why_size, "%s is not a usable DLLS %u plugin", path,
                     (unsigned)DLLS_ABI_VERSION_MAJOR);
        dlclose(*module);
        *module = NULL;
        return NULL;
    }
    return entry;
}

static inline void dlls_unload_plugin(const dlls_plugin_entry *entry, void *module) {
    if (entry) entry->deinit();
    if (module) dlclose(module);
}

DLLS_EXTERN_C_END

#endif /* DLLS_LOADER_H */
