// dlls.hpp: a header-only C++ wrapper over the DLLS C ABI for hosts: RAII handles and calls
// that throw dlls::Failure (with the plugin's message) on the host side of the boundary.
#pragma once

#include <dlls/cpp/loader.hpp>

#include <string>

namespace dlls {

// A dlls_instance: the plugin's per-host context. Must not outlive its Plugin.
class Instance {
public:
    explicit Instance(const Plugin &plugin, const dlls_host *host = nullptr)
        : plugin_(&plugin) {
        if (const dlls_result r = plugin.core().instance_create(host, &handle_); r != DLLS_OK)
            throw Failure(r, "instance_create failed: " + lastError());
    }
    Instance(const Instance &) = delete;
    Instance &operator=(const Instance &) = delete;
    ~Instance() { plugin_->core().instance_destroy(handle_); }

    dlls_instance get() const { return handle_; }
    const Plugin &plugin() const { return *plugin_; }

    // The message of this thread's last failed call on this instance.
    std::string lastError() const {
        const dlls_core_v1 &core = plugin_->core();
        std::string message(core.last_error(handle_, nullptr, 0), '\0');
        if (!message.empty()) core.last_error(handle_, message.data(), message.size() + 1);
        return message;
    }
    // Throws Failure(r, message) unless r is DLLS_OK.
    void check(dlls_result r) const {
        if (r != DLLS_OK) throw Failure(r, lastError());
    }

private:
    const Plugin *plugin_;
    dlls_instance handle_ = nullptr;
};

// "dlls.light/1" with typed, throwing calls.
class LightApi {
public:
    explicit LightApi(const Instance &instance)
        : instance_(instance), table_(instance.plugin().require<dlls_light_v1>(DLLS_LIGHT_ID)) {}

    dlls_light_params defaults() const {
        dlls_light_params params{};
        params.struct_size = sizeof params;
        instance_.check(table_.params_default(instance_.get(), &params));
        return params;
    }
    void validate(const dlls_light_params &params) const {
        instance_.check(table_.validate(instance_.get(), &params));
    }
    dlls_light_derived derive(const dlls_light_params &params) const {
        dlls_light_derived derived{};
        derived.struct_size = sizeof derived;
        instance_.check(table_.derive(instance_.get(), &params, &derived));
        return derived;
    }
    double alphaSFromShadowLength(double length, double referenceHeight) const {
        double alphaS = 0;
        instance_.check(
            table_.alpha_s_from_shadow_length(instance_.get(), length, referenceHeight, &alphaS));
        return alphaS;
    }
    double shadowLengthFromAlphaS(double alphaS, double referenceHeight) const {
        double length = 0;
        instance_.check(
            table_.shadow_length_from_alpha_s(instance_.get(), alphaS, referenceHeight, &length));
        return length;
    }
    dlls_ray_eval evaluateRay(const dlls_light_params &params, const double p[2],
                              const double kappa[2]) const {
        dlls_ray_eval eval{};
        eval.struct_size = sizeof eval;
        instance_.check(table_.evaluate_ray(instance_.get(), &params, p, kappa, &eval));
        return eval;
    }
    const dlls_light_v1 &table() const { return table_; }

private:
    const Instance &instance_;
    const dlls_light_v1 &table_;
};

}  // namespace dlls
