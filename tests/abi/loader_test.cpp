// Loading: version refusal before anything is called, reference-counted init/deinit.
#include <dlfcn.h>

#include <gtest/gtest.h>
#include <cstring>
#include <dlls/cpp/dlls.hpp>

namespace {

// The search order: an explicit path, $DLLS_PLUGIN, then $DLLS_PLUGIN_PATH's folders in
// order (the first holding libdlls.so), then the executable's folder.
TEST(Loader, FindsThePluginAlongItsSearchPath) {
    const std::string module = DLLS_PLUGIN_PATH;
    const std::string folder = module.substr(0, module.find_last_of('/'));
    unsetenv("DLLS_PLUGIN");
    setenv("DLLS_PLUGIN_PATH", ("/nonexistent/a::" + folder + ":/nonexistent/b").c_str(), 1);
    EXPECT_EQ(dlls::findPluginModule(), folder + "/libdlls.so");
    EXPECT_EQ(dlls::findPluginModule("/given/libdlls.so"), "/given/libdlls.so");
    setenv("DLLS_PLUGIN", "/named/libdlls.so", 1);
    EXPECT_EQ(dlls::findPluginModule(), "/named/libdlls.so");
    unsetenv("DLLS_PLUGIN");
    // None of the path's folders has it: beside the executable (the build tree's bin/) does.
    // (A search that finds nothing is tested on an installed tree: sdk.installed_tree_*.)
    setenv("DLLS_PLUGIN_PATH", "/nonexistent/a", 1);
    char self[4096] = {};
    ASSERT_GT(readlink("/proc/self/exe", self, sizeof self - 1), 0);
    const std::string exe = self;
    EXPECT_EQ(dlls::findPluginModule(), exe.substr(0, exe.find_last_of('/')) + "/libdlls.so");
    unsetenv("DLLS_PLUGIN_PATH");
}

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

TEST(Loader, UnloadAndReloadManyTimesInOneProcess) {
    // dlopen, a scene that fails to parse and one that loads, dlclose; twenty times. librsvg's
    // GObject types outlive an unload: without the plugin staying mapped (-z nodelete) the
    // second load re-registers them and aborts the process.
    for (int cycle = 0; cycle < 20; ++cycle) {
        void *module = dlopen(DLLS_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
        ASSERT_NE(module, nullptr) << dlerror();
        const auto *entry = static_cast<const dlls_plugin_entry *>(dlsym(module, "dlls_entry"));
        ASSERT_NE(entry, nullptr);
        ASSERT_EQ(entry->init(), DLLS_OK);
        const auto *core = static_cast<const dlls_core_v1 *>(entry->get_interface(DLLS_CORE_ID));
        const auto *scenes =
            static_cast<const dlls_scene_v1 *>(entry->get_interface(DLLS_SCENE_ID));
        dlls_instance inst = nullptr;
        ASSERT_EQ(core->instance_create(nullptr, &inst), DLLS_OK);
        for (const char *svg : {"<svg xmlns='http://www.w3.org/2000/svg'><rect data-height='x'/>"
                                "</svg>",
                                "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'>"
                                "<rect width='4' height='4' data-height='2'/></svg>"}) {
            dlls_scene_desc desc{};
            desc.struct_size = sizeof desc;
            desc.svg_data = reinterpret_cast<const uint8_t *>(svg);
            desc.svg_size = std::strlen(svg);
            dlls_scene scene = nullptr;
            const dlls_result r = scenes->create(inst, &desc, &scene);
            EXPECT_TRUE(r == DLLS_OK || r == DLLS_ERR_PARSE) << r;
            scenes->destroy(scene);
        }
        core->instance_destroy(inst);
        entry->deinit();
        dlclose(module);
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
