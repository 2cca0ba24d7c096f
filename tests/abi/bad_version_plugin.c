/* A module that claims an incompatible ABI. Its functions must never be called. */
#include <dlls/dlls.h>
#include <stdlib.h>

static dlls_result DLLS_ABI bad_init(void) {
    abort(); /* a host that calls init before checking the version fails the test */
}
static void DLLS_ABI bad_deinit(void) {
    abort();
}
static const void *DLLS_ABI bad_get_interface(const char *id) {
    (void)id;
    abort();
}

const dlls_plugin_entry dlls_entry = {
    {99u, 0u, 0u}, "org.dlls.test.bad-version", "0", bad_init, bad_deinit, bad_get_interface};
