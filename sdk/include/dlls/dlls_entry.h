/** @file
 * dlls_entry.h: the one symbol a DLLS plugin module exports.
 *
 * A host does:
 *   1. dlopen(path, RTLD_NOW | RTLD_LOCAL); dlsym(module, "dlls_entry");
 *   2. check dlls_version_is_compatible(entry->abi_version) BEFORE touching anything else;
 *   3. entry->init(); then entry->get_interface(DLLS_CORE_ID) etc.;
 *   4. entry->deinit() once per successful init, before dlclose.
 * init and deinit are reference-counted: a module loaded by a host and by a wrapper inside it
 * can be initialized twice and deinitialized twice. They must not be called concurrently with
 * each other. get_interface is [any-thread] between init and the matching deinit.
 */
#ifndef DLLS_ENTRY_H
#define DLLS_ENTRY_H

#include "dlls_result.h"
#include "dlls_version.h"

DLLS_EXTERN_C_BEGIN

typedef struct dlls_plugin_entry {
    dlls_version abi_version;   /**< first member, never moves */
    const char *plugin_id;      /**< reverse-DNS identity, e.g. "org.dlls.reference" */
    const char *plugin_version; /**< the plugin's own version string, e.g. "0.1.0" */
    dlls_result(DLLS_ABI *init)(void);
    void(DLLS_ABI *deinit)(void);
    /** Returns the plugin's function table for `id` ("dlls.core/1", ...) or NULL when the id is
     * unknown or the module is not initialized. The table is [borrowed: valid until the last
     * deinit] and the same pointer is returned every time. */
    const void *(DLLS_ABI *get_interface)(const char *id);
} dlls_plugin_entry;

#define DLLS_ENTRY_SYMBOL "dlls_entry"

#ifdef DLLS_BUILDING_PLUGIN
DLLS_EXPORT extern const dlls_plugin_entry dlls_entry;
#endif

DLLS_EXTERN_C_END

#endif /* DLLS_ENTRY_H */
