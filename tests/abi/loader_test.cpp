// Loading: version refusal before anything is called, reference-counted init/deinit.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

namespace {

TEST(Loader, RefusesAnIncompatibleAbiBeforeCallingIt) {
    // The module aborts if init or get_interface is called.
    try {
        dlls::Plugin plugin(DLLS_BAD_VERSION_PLUGIN_PATH);
        FAIL() << "an ABI 99 plugin was accepted";
    } catch (const dlls::Failure &e) {
        EXPECT_EQ(e.code(), DLLS_ERR_VERSION_MISMATCH);
        EXPECT_NE(std::string(e.what()).find("ABI 99.0.0"), std::string::npos) << e.what();
    }
}

TEST(Loader, ReportsMissingFilesAndNonPlugins) {
    try {
        dlls::Plugin plugin("/nonexistent/libdlls.so");
        FAIL();
    } catch (const dlls::Failure &e) {
        EXPECT_EQ(e.code(), DLLS_ERR_IO);
    }
    try {
        dlls::Plugin plugin("libm.so.6");
        FAIL();
    } catch (const dlls::Failure &e) {
        EXPECT_EQ(e.code(), DLLS_ERR_UNSUPPORTED);
    }
}

TEST(Loader, InitAndDeinitAreReferenceCounted) {
    void *module = dlopen(DLLS_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(module, nullptr);
    const auto *entry = static_cast<const dlls_plugin_entry *>(dlsym(module, "dlls_entry"));
    ASSERT_NE(entry, nullptr);
    ASSERT_TRUE(dlls_version_is_compatible(entry->abi_version));
    // Before init: no interfaces.
    EXPECT_EQ(entry->get_interface(DLLS_CORE_ID), nullptr);
    ASSERT_EQ(entry->init(), DLLS_OK);
    ASSERT_EQ(entry->init(), DLLS_OK);
    const auto *core = static_cast<const dlls_core_v1 *>(entry->get_interface(DLLS_CORE_ID));
    ASSERT_NE(core, nullptr);
    entry->deinit();
    // Still initialized once: calls work.
    dlls_instance inst = nullptr;
    ASSERT_EQ(core->instance_create(nullptr, &inst), DLLS_OK);
    core->instance_destroy(inst);
    entry->deinit();
    // Fully deinitialized: calls through a kept table fail cleanly.
    EXPECT_EQ(entry->get_interface(DLLS_CORE_ID), nullptr);
    EXPECT_EQ(core->instance_create(nullptr, &inst), DLLS_ERR_NOT_INITIALIZED);
    entry->deinit();  // an extra deinit is harmless
    dlclose(module);
}

}  // namespace
