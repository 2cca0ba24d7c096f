// The real module through dlopen: handles, struct sizes, errors, thread-local messages.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace {

class Abi : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { plugin = new dlls::Plugin(DLLS_PLUGIN_PATH); }
    static void TearDownTestSuite() {
        delete plugin;
        plugin = nullptr;
    }
    const dlls_core_v1 &core() const { return plugin->core(); }
    const dlls_light_v1 &light() const { return plugin->require<dlls_light_v1>(DLLS_LIGHT_ID); }
    static std::string message(const dlls_core_v1 &core, dlls_instance inst) {
        char buffer[512];
        core.last_error(inst, buffer, sizeof buffer);
        return buffer;
    }
    static dlls::Plugin *plugin;
};
dlls::Plugin *Abi::plugin = nullptr;

TEST_F(Abi, EntryReportsVersionAndIdentity) {
    const dlls_plugin_entry &entry = plugin->entry();
    EXPECT_EQ(entry.abi_version.major, DLLS_ABI_VERSION_MAJOR);
    EXPECT_STREQ(entry.plugin_id, "org.dlls.reference");
    EXPECT_NE(entry.plugin_version, nullptr);
    EXPECT_EQ(entry.get_interface("dlls.nonexistent/1"), nullptr);
    EXPECT_EQ(entry.get_interface(nullptr), nullptr);
    // Repeated lookups return the same table.
    EXPECT_EQ(entry.get_interface(DLLS_LIGHT_ID), entry.get_interface(DLLS_LIGHT_ID));
}

TEST_F(Abi, NullAndDestroyedHandlesAreRefused) {
    dlls_light_params params{};
    params.struct_size = sizeof params;
    EXPECT_EQ(light().params_default(nullptr, &params), DLLS_ERR_INVALID_HANDLE);
    EXPECT_NE(message(core(), nullptr).find("NULL"), std::string::npos);

    dlls_instance inst = nullptr;
    ASSERT_EQ(core().instance_create(nullptr, &inst), DLLS_OK);
    ASSERT_EQ(light().params_default(inst, &params), DLLS_OK);
    core().instance_destroy(inst);
    EXPECT_EQ(light().validate(inst, &params), DLLS_ERR_INVALID_HANDLE);
    EXPECT_NE(message(core(), nullptr).find("not valid"), std::string::npos);
    core().instance_destroy(inst);  // a second destroy is detected and ignored
    core().instance_destroy(nullptr);

    // A pointer that was never a handle.
    int bogus = 0;
    EXPECT_EQ(light().validate(reinterpret_cast<dlls_instance>(&bogus), &params),
              DLLS_ERR_INVALID_HANDLE);
    EXPECT_EQ(core().instance_create(nullptr, nullptr), DLLS_ERR_NULL_POINTER);
}

TEST_F(Abi, WrongStructSizesAreRefusedAndOutputIsUntouched) {
    const dlls::Instance inst(*plugin);
    dlls_light_params params{};
    params.struct_size = 8;
    EXPECT_EQ(light().params_default(inst.get(), &params), DLLS_ERR_STRUCT_SIZE);
    EXPECT_NE(inst.lastError().find("struct_size is 8"), std::string::npos) << inst.lastError();

    params.struct_size = sizeof params;
    ASSERT_EQ(light().params_default(inst.get(), &params), DLLS_OK);
    dlls_light_derived derived;
    std::memset(&derived, 0xAB, sizeof derived);
    derived.struct_size = 4;
    EXPECT_EQ(light().derive(inst.get(), &params, &derived), DLLS_ERR_STRUCT_SIZE);
    EXPECT_EQ(reinterpret_cast<unsigned char *>(&derived)[8], 0xAB);

    params.struct_size = 0;
    derived.struct_size = sizeof derived;
    EXPECT_EQ(light().derive(inst.get(), &params, &derived), DLLS_ERR_STRUCT_SIZE);
    EXPECT_EQ(light().validate(inst.get(), nullptr), DLLS_ERR_NULL_POINTER);

    // A host with newer headers: a larger struct with a zero tail is fine, a non-zero tail is
    // a field this plugin does not know.
    struct Newer {
        dlls_light_params base;
        double future;
    } newer{};
    newer.base = params;
    newer.base.struct_size = sizeof newer;
    newer.future = 0;
    EXPECT_EQ(light().validate(inst.get(), &newer.base), DLLS_OK);
    newer.future = 1;
    EXPECT_EQ(light().validate(inst.get(), &newer.base), DLLS_ERR_UNSUPPORTED);

    // A host struct that is too small.
    dlls_host host{};
    host.struct_size = 4;
    dlls_instance h = nullptr;
    EXPECT_EQ(core().instance_create(&host, &h), DLLS_ERR_STRUCT_SIZE);
    EXPECT_EQ(h, nullptr);
}

TEST_F(Abi, InvalidValuesAreNamedInTheMessage) {
    const dlls::Instance inst(*plugin);
    const dlls::LightApi api(inst);
    dlls_light_params params = api.defaults();
    params.alpha_s = std::numeric_limits<double>::quiet_NaN();
    dlls_light_derived derived{};
    derived.struct_size = sizeof derived;
    EXPECT_EQ(light().derive(inst.get(), &params, &derived), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(inst.lastError(), "alpha_s must be a finite number, got nan");
    EXPECT_EQ(derived.flags, 0u);  // nothing written on failure

    params = api.defaults();
    params.blur_a = -2;
    try {
        api.derive(params);
        FAIL() << "negative blur accepted";
    } catch (const dlls::Failure &e) {
        EXPECT_EQ(e.code(), DLLS_ERR_INVALID_ARGUMENT);
        EXPECT_STREQ(e.what(), "blur_a must be >= 0, got -2");
    }
    // A successful call clears the message.
    api.derive(api.defaults());
    EXPECT_EQ(inst.lastError(), "");
    EXPECT_STREQ(core().result_name(DLLS_ERR_STRUCT_SIZE), "DLLS_ERR_STRUCT_SIZE");
    EXPECT_STREQ(core().result_name(12345), "DLLS_ERR_UNKNOWN");
}

TEST_F(Abi, ErrorMessagesArePerThread) {
    const dlls::Instance inst(*plugin);
    const dlls::LightApi api(inst);
    dlls_light_params bad = api.defaults();
    bad.alpha_e = 2;
    EXPECT_EQ(light().validate(inst.get(), &bad), DLLS_ERR_INVALID_ARGUMENT);
    std::string other;
    std::thread([&] {
        dlls_light_params ok = api.defaults();
        EXPECT_EQ(light().validate(inst.get(), &ok), DLLS_OK);
        other = inst.lastError();
    }).join();
    EXPECT_EQ(other, "");
    EXPECT_EQ(inst.lastError(), "alpha_e must be in [0, 1), got 2");
    // Truncation and the length query.
    char small[6];
    EXPECT_EQ(core().last_error(inst.get(), small, sizeof small), inst.lastError().size());
    EXPECT_STREQ(small, "alpha");
    EXPECT_EQ(core().last_error(inst.get(), nullptr, 0), inst.lastError().size());
}

TEST_F(Abi, DeriveAndEvaluateRayThroughTheAbi) {
    const dlls::Instance inst(*plugin);
    const dlls::LightApi api(inst);
    dlls_light_params params = api.defaults();
    params.texture_rect = {10, 20, 200, 100};
    params.shadow_dir[0] = 3;
    params.shadow_dir[1] = 4;
    params.alpha_s = 0.6;
    params.blur_a = 8;
    params.blur_b = 3;
    params.blur_angle_deg = 90;
    params.alpha_e = 0.25;
    params.gel_height = 80;
    const dlls_light_derived d = api.derive(params);
    EXPECT_EQ(d.flags, 0u);
    EXPECT_NEAR(d.tan_theta, 0.8 / 0.6, 1e-15);
    EXPECT_NEAR(d.shadow_dir[0], 0.6, 1e-15);
    EXPECT_NEAR(d.gel_center[0], 110 - 0.6 * (0.8 / 0.6) * 80, 1e-12);
    EXPECT_NEAR(d.gel_center[1], 70 - 0.8 * (0.8 / 0.6) * 80, 1e-12);
    EXPECT_DOUBLE_EQ(d.gel_size[0], 150);
    EXPECT_DOUBLE_EQ(d.z_e, 320);
    EXPECT_DOUBLE_EQ(d.emitter_semi_axes[0], 24);
    EXPECT_NEAR(d.L_e_exact * d.center_irradiance_paper, d.L_e_paper, 1e-9 * d.L_e_paper);

    // The centre ray: slope -s tau, gel centre, ratio 1.
    const double p[2] = {110, 70}, zero[2] = {0, 0};
    const dlls_ray_eval centre = api.evaluateRay(params, p, zero);
    EXPECT_NEAR(centre.slope[0], -0.6 * 0.8 / 0.6, 1e-15);
    EXPECT_NEAR(centre.gel_uv[0], 0.5, 1e-15);
    EXPECT_DOUBLE_EQ(centre.geometry_ratio, 1);
    EXPECT_EQ(centre.inside_gel, 1u);
    const double outside[2] = {500, 70};
    EXPECT_EQ(api.evaluateRay(params, outside, zero).inside_gel, 0u);

    params.alpha_e = 0;
    params.blur_a = 0;
    params.blur_b = 0;
    const dlls_light_derived infinite = api.derive(params);
    EXPECT_EQ(infinite.flags, uint32_t{DLLS_EMITTER_AT_INFINITY | DLLS_EMITTER_ZERO_AREA});
    EXPECT_EQ(infinite.z_e, 0);
    EXPECT_EQ(infinite.L_e_paper, 0);
    EXPECT_EQ(infinite.center_irradiance_paper, 1);
}

TEST_F(Abi, ShadowHandleThroughTheAbi) {
    const dlls::Instance inst(*plugin);
    const dlls::LightApi api(inst);
    EXPECT_DOUBLE_EQ(api.alphaSFromShadowLength(30, 40), 0.8);
    EXPECT_NEAR(api.shadowLengthFromAlphaS(0.8, 40), 30, 1e-12);
    double out = 0;
    EXPECT_EQ(light().alpha_s_from_shadow_length(inst.get(), -1, 40, &out),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(light().alpha_s_from_shadow_length(inst.get(), 1, 40, nullptr),
              DLLS_ERR_NULL_POINTER);
}

}  // namespace
