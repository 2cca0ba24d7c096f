/// @file
/// dlls.hpp: a header-only C++ wrapper over the DLLS C ABI for hosts: RAII handles and calls
/// that throw dlls::Failure (with the plugin's message) on the host side of the boundary.
#pragma once

#include <dlls/cpp/loader.hpp>

#include <array>
#include <string>
#include <vector>

namespace dlls {

/// A dlls_instance: the plugin's per-host context. Must not outlive its Plugin.
class Instance {
  public:
    explicit Instance(const Plugin &plugin, const dlls_host *host = nullptr) : plugin_(&plugin) {
        if (const dlls_result r = plugin.core().instance_create(host, &handle_); r != DLLS_OK)
            throw Failure(r, "instance_create failed: " + lastError());
    }
    Instance(const Instance &) = delete;
    Instance &operator=(const Instance &) = delete;
    ~Instance() { plugin_->core().instance_destroy(handle_); }

    dlls_instance get() const { return handle_; }
    const Plugin &plugin() const { return *plugin_; }

    /// The message of this thread's last failed call on this instance.
    std::string lastError() const {
        const dlls_core_v1 &core = plugin_->core();
        std::string message(core.last_error(handle_, nullptr, 0), '\0');
        if (!message.empty()) core.last_error(handle_, message.data(), message.size() + 1);
        return message;
    }
    /// Throws Failure(r, message) unless r is DLLS_OK.
    void check(dlls_result r) const {
        if (r != DLLS_OK) throw Failure(r, lastError());
    }

  private:
    const Plugin *plugin_;
    dlls_instance handle_ = nullptr;
};

/// "dlls.light/1" with typed, throwing calls.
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

/// "dlls.light_fields/1": the light's parameters described (ABI 1.7).
class LightFieldsApi {
  public:
    explicit LightFieldsApi(const Instance &instance)
        : instance_(instance),
          table_(instance.plugin().require<dlls_light_fields_v1>(DLLS_LIGHT_FIELDS_ID)) {}

    std::vector<dlls_light_field_info> fields() const {
        uint32_t count = 0;
        instance_.check(table_.count(instance_.get(), &count));
        std::vector<dlls_light_field_info> out(count);
        for (uint32_t k = 0; k < count; ++k) {
            out[k].struct_size = sizeof out[k];
            instance_.check(table_.info(instance_.get(), k, &out[k]));
        }
        return out;
    }
    const dlls_light_fields_v1 &table() const { return table_; }

  private:
    const Instance &instance_;
    const dlls_light_fields_v1 &table_;
};

/// An owned dlls_scene / dlls_gel (move-only).
template <class Handle, class Table>
class Owned {
  public:
    Owned() = default;
    Owned(const Table *table, Handle handle) : table_(table), handle_(handle) {}
    Owned(Owned &&o) noexcept : table_(o.table_), handle_(o.handle_) { o.handle_ = nullptr; }
    Owned &operator=(Owned &&o) noexcept {
        std::swap(table_, o.table_);
        std::swap(handle_, o.handle_);
        return *this;
    }
    Owned(const Owned &) = delete;
    Owned &operator=(const Owned &) = delete;
    ~Owned() {
        if (handle_) table_->destroy(handle_);
    }
    Handle get() const { return handle_; }

  private:
    const Table *table_ = nullptr;
    Handle handle_ = nullptr;
};
using Scene = Owned<dlls_scene, dlls_scene_v1>;
using Gel = Owned<dlls_gel, dlls_gel_v1>;

/// "dlls.scene/1", "dlls.gel/1", "dlls.render/1", "dlls.image-io/1" with typed, throwing calls.
/// The lights of one render for dlls.render/2 and dlls.progressive/2 (ABI 1.6). Holds the
/// names the C structs point to; the gels must outlive the renders that use them.
class LightSet {
  public:
    std::array<double, 3> ambient{0.2, 0.2, 0.2};

    dlls_set_light &add(const dlls_light_params &params, dlls_gel gel = nullptr,
                        std::array<double, 3> color = {1, 1, 1}, std::string name = {}) {
        dlls_set_light light{};
        light.struct_size = sizeof light;
        light.params = params;
        light.gel = gel;
        for (int k = 0; k < 3; ++k) light.color[k] = color[size_t(k)];
        lights_.push_back(light);
        names_.push_back(std::move(name));
        return lights_.back();
    }
    void remove(size_t index) {
        lights_.erase(lights_.begin() + long(index));
        names_.erase(names_.begin() + long(index));
    }
    size_t size() const { return lights_.size(); }
    dlls_set_light &operator[](size_t index) { return lights_[index]; }
    const dlls_set_light &operator[](size_t index) const { return lights_[index]; }
    std::string &name(size_t index) { return names_[index]; }
    /// The C view (valid until the set changes).
    dlls_light_set view() const {
        for (size_t k = 0; k < lights_.size(); ++k)
            lights_[k].name = names_[k].empty() ? nullptr : names_[k].c_str();
        dlls_light_set set{};
        set.struct_size = sizeof set;
        set.count = uint32_t(lights_.size());
        set.lights = lights_.empty() ? nullptr : lights_.data();
        for (int k = 0; k < 3; ++k) set.ambient[k] = ambient[size_t(k)];
        return set;
    }

  private:
    mutable std::vector<dlls_set_light> lights_;
    std::vector<std::string> names_;
};

class RenderApi {
  public:
    explicit RenderApi(const Instance &instance)
        : instance_(instance),
          scene_(instance.plugin().require<dlls_scene_v1>(DLLS_SCENE_ID)),
          gel_(instance.plugin().require<dlls_gel_v1>(DLLS_GEL_ID)),
          gel2_(instance.plugin().interface<dlls_gel_v2>(DLLS_GEL_V2_ID)),
          gel3_(instance.plugin().interface<dlls_gel_v3>(DLLS_GEL_V3_ID)),
          render_(instance.plugin().require<dlls_render_v1>(DLLS_RENDER_ID)),
          render2_(instance.plugin().interface<dlls_render_v2>(DLLS_RENDER_V2_ID)),
          io_(instance.plugin().require<dlls_image_io_v1>(DLLS_IMAGE_IO_ID)),
          io2_(instance.plugin().interface<dlls_image_io_v2>(DLLS_IMAGE_IO_V2_ID)) {}

    /// allowedDirs: folders the document's files may come from besides baseDir (ABI 1.5);
    /// profiles: top shapes replacing the data-profile of the raised elements they name (1.9).
    Scene loadScene(const void *svg, size_t size, const char *baseDir = nullptr,
                    const dlls_height_override *overrides = nullptr, uint32_t count = 0,
                    const std::vector<std::string> &allowedDirs = {},
                    const std::vector<dlls_profile_override> &profiles = {}) const {
        const std::vector<const char *> dirs = cStrings(allowedDirs);
        dlls_scene_desc desc{};
        desc.struct_size = sizeof desc;
        desc.svg_data = static_cast<const uint8_t *>(svg);
        desc.svg_size = size;
        desc.base_dir = baseDir;
        desc.overrides = overrides;
        desc.override_count = count;
        desc.allowed_dirs = dirs.empty() ? nullptr : dirs.data();
        desc.allowed_count = uint32_t(dirs.size());
        desc.profiles = profiles.empty() ? nullptr : profiles.data();
        desc.profile_count = uint32_t(profiles.size());
        dlls_scene scene = nullptr;
        instance_.check(scene_.create(instance_.get(), &desc, &scene));
        return Scene(&scene_, scene);
    }
    /// Raised object `index` (< info(scene).object_count), in document order.
    dlls_object_info object(const Scene &scene, uint32_t index) const {
        dlls_object_info info{};
        info.struct_size = sizeof info;
        instance_.check(scene_.get_object(instance_.get(), scene.get(), index, &info));
        return info;
    }
    dlls_scene_info info(const Scene &scene) const {
        dlls_scene_info info{};
        info.struct_size = sizeof info;
        instance_.check(scene_.get_info(instance_.get(), scene.get(), &info));
        return info;
    }
    Gel loadGel(const std::string &path) const {
        dlls_gel gel = nullptr;
        instance_.check(gel_.load_file(instance_.get(), path.c_str(), &gel));
        return Gel(&gel_, gel);
    }
    /// The gel a document in documentDir names (dlls.gel/2: confined to that folder and
    /// allowedDirs).
    Gel loadStoredGel(const std::string &documentDir, const std::string &reference,
                      const std::vector<std::string> &allowedDirs = {}) const {
        if (!gel2_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_GEL_V2_ID);
        const std::vector<const char *> dirs = cStrings(allowedDirs);
        dlls_gel gel = nullptr;
        instance_.check(gel2_->load_stored(instance_.get(), documentDir.c_str(), reference.c_str(),
                                           dirs.empty() ? nullptr : dirs.data(),
                                           uint32_t(dirs.size()), &gel));
        return Gel(&gel_, gel);
    }
    /// The gel a document embeds (a stored light's gel "#id"; dlls.gel/3).
    Gel loadEmbeddedGel(const void *svg, size_t size, const std::string &id) const {
        if (!gel3_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_GEL_V3_ID);
        dlls_gel gel = nullptr;
        instance_.check(gel3_->load_embedded(instance_.get(), static_cast<const uint8_t *>(svg),
                                             size, id.c_str(), &gel));
        return Gel(&gel_, gel);
    }
    dlls_render_stats render(const Scene &scene, const dlls_light_params &light, const Gel *gel,
                             const dlls_render_request &request) const {
        dlls_render_stats stats{};
        stats.struct_size = sizeof stats;
        instance_.check(render_.render(instance_.get(), scene.get(), &light,
                                       gel ? gel->get() : nullptr, &request, &stats));
        return stats;
    }
    /// Several lights (dlls.render/2, ABI 1.6).
    dlls_render_stats render(const Scene &scene, const LightSet &lights,
                             const dlls_render_request &request) const {
        if (!render2_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_RENDER_V2_ID);
        const dlls_light_set set = lights.view();
        dlls_render_stats stats{};
        stats.struct_size = sizeof stats;
        instance_.check(render2_->render(instance_.get(), scene.get(), &set, &request, &stats));
        return stats;
    }
    bool hasLightSets() const { return render2_ != nullptr; }
    void writeImage(const std::string &path, const dlls_image_view &view) const {
        instance_.check(io_.write(instance_.get(), path.c_str(), &view));
    }
    /// With a bit depth (PNG 8 or 16; 0: the format's) and a recorded resolution (0: none);
    /// needs dlls.image-io/2 (ABI 1.5) unless both are 0.
    void writeImage(const std::string &path, const dlls_image_view &view, uint32_t bits,
                    double dotsPerInch) const {
        if (!io2_) {
            if (bits == 0 && dotsPerInch == 0) return writeImage(path, view);
            throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_IMAGE_IO_V2_ID);
        }
        dlls_image_write_options options{};
        options.struct_size = sizeof options;
        options.bits_per_channel = bits;
        options.dots_per_inch = dotsPerInch;
        instance_.check(io2_->write_with(instance_.get(), path.c_str(), &view, &options));
    }

  private:
    static std::vector<const char *> cStrings(const std::vector<std::string> &strings) {
        std::vector<const char *> out;
        for (const std::string &s : strings) out.push_back(s.c_str());
        return out;
    }
    const Instance &instance_;
    const dlls_scene_v1 &scene_;
    const dlls_gel_v1 &gel_;
    const dlls_gel_v2 *gel2_;
    const dlls_gel_v3 *gel3_;
    const dlls_render_v1 &render_;
    const dlls_render_v2 *render2_;
    const dlls_image_io_v1 &io_;
    const dlls_image_io_v2 *io2_;
};

/// "dlls.progressive/1": an owned accumulator and its passes.
class Accumulator {
  public:
    explicit Accumulator(const Instance &instance)
        : instance_(instance),
          table_(instance.plugin().require<dlls_progressive_v1>(DLLS_PROGRESSIVE_ID)),
          table2_(instance.plugin().interface<dlls_progressive_v2>(DLLS_PROGRESSIVE_V2_ID)) {
        instance_.check(table_.accumulator_create(instance_.get(), &handle_));
    }
    ~Accumulator() { table_.accumulator_destroy(handle_); }
    Accumulator(const Accumulator &) = delete;
    Accumulator &operator=(const Accumulator &) = delete;

    dlls_render_stats renderPass(const Scene &scene, const dlls_light_params &light, const Gel *gel,
                                 const dlls_render_request &request) const {
        dlls_render_stats stats{};
        stats.struct_size = sizeof stats;
        instance_.check(table_.render_pass(instance_.get(), handle_, scene.get(), &light,
                                           gel ? gel->get() : nullptr, &request, &stats));
        return stats;
    }
    /// Several lights (dlls.progressive/2, ABI 1.6).
    dlls_render_stats renderPass(const Scene &scene, const LightSet &lights,
                                 const dlls_render_request &request) const {
        if (!table2_)
            throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_PROGRESSIVE_V2_ID);
        const dlls_light_set set = lights.view();
        dlls_render_stats stats{};
        stats.struct_size = sizeof stats;
        instance_.check(
            table2_->render_pass(instance_.get(), handle_, scene.get(), &set, &request, &stats));
        return stats;
    }
    dlls_accumulator get() const { return handle_; }

  private:
    const Instance &instance_;
    const dlls_progressive_v1 &table_;
    const dlls_progressive_v2 *table2_;
    dlls_accumulator handle_ = nullptr;
};

/// "dlls.image-stream/1": a tiled image file; discarded unless commit() succeeds.
class ImageStream {
  public:
    ImageStream(const Instance &instance, const std::string &path, int32_t width, int32_t height,
                int32_t tileSize, uint32_t format)
        : instance_(instance),
          table_(instance.plugin().require<dlls_image_stream_v1>(DLLS_IMAGE_STREAM_ID)) {
        instance_.check(
            table_.open(instance_.get(), path.c_str(), width, height, tileSize, format, &handle_));
    }
    ~ImageStream() {
        if (handle_) table_.close(instance_.get(), handle_, DLLS_FALSE);
    }
    ImageStream(const ImageStream &) = delete;
    ImageStream &operator=(const ImageStream &) = delete;

    void writeTile(int32_t x, int32_t y, const dlls_image_view &tile) const {
        instance_.check(table_.write_tile(instance_.get(), handle_, x, y, &tile));
    }
    void commit() {
        dlls_image_stream h = handle_;
        handle_ = nullptr;
        instance_.check(table_.close(instance_.get(), h, DLLS_TRUE));
    }

  private:
    const Instance &instance_;
    const dlls_image_stream_v1 &table_;
    dlls_image_stream handle_ = nullptr;
};

}  // namespace dlls
