/// @file
/// edit.hpp: "dlls.edit/1" and "dlls.document/1" with typed, throwing calls (header-only).
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dlls {

/// On-canvas handles: overlay, hit-testing and drags. Every call is pure.
class EditApi {
  public:
    explicit EditApi(const Instance &instance)
        : instance_(instance),
          table_(instance.plugin().require<dlls_edit_v1>(DLLS_EDIT_ID)),
          table2_(instance.plugin().interface<dlls_edit_v2>(DLLS_EDIT_V2_ID)) {}

    dlls_edit_options defaults() const {
        dlls_edit_options o{};
        o.struct_size = sizeof o;
        instance_.check(table_.options_default(instance_.get(), &o));
        return o;
    }
    /// Defaults sized for a scene: the reference height is its tallest object (20 without
    /// one), the gel may not sink to the objects' tops.
    dlls_edit_options defaultsFor(const dlls_scene_info &scene) const {
        dlls_edit_options o = defaults();
        if (scene.tallest_top > 0) {
            o.reference_height = scene.tallest_top;
            o.min_gel_height = scene.tallest_top;
        }
        if (scene.auto_gel_height > 0) o.automatic_gel_height = scene.auto_gel_height;
        return o;
    }
    dlls_overlay overlay(const dlls_light_params &params, const dlls_edit_options &options,
                         const dlls_affine &view) const {
        dlls_overlay out{};
        out.struct_size = sizeof out;
        instance_.check(table_.overlay(instance_.get(), &params, &options, &view, &out));
        return out;
    }
    uint32_t hitTest(const dlls_light_params &params, const dlls_edit_options &options,
                     const dlls_affine &view, double x, double y, double tolerancePx) const {
        const double p[2] = {x, y};
        uint32_t handle = DLLS_HANDLE_NONE;
        instance_.check(
            table_.hit_test(instance_.get(), &params, &options, &view, p, tolerancePx, &handle));
        return handle;
    }
    dlls_drag begin(const dlls_light_params &params, const dlls_edit_options &options,
                    const dlls_affine &view, uint32_t handle, double x, double y) const {
        const double p[2] = {x, y};
        dlls_drag drag{};
        drag.struct_size = sizeof drag;
        instance_.check(
            table_.drag_begin(instance_.get(), &params, &options, &view, handle, p, &drag));
        return drag;
    }
    dlls_light_params update(const dlls_drag &drag, double x, double y, uint32_t modifiers) const {
        return call(table_.drag_update, drag, x, y, modifiers);
    }
    dlls_light_params end(const dlls_drag &drag, double x, double y, uint32_t modifiers) const {
        return call(table_.drag_end, drag, x, y, modifiers);
    }

    /// A light with a turned gel (dlls.edit/2, ABI 1.6).
    bool hasRotation() const { return table2_ != nullptr; }
    static dlls_edit_light light(const dlls_light_params &params, double gelRotationDeg) {
        dlls_edit_light l{};
        l.struct_size = sizeof l;
        l.params = params;
        l.gel_rotation_deg = gelRotationDeg;
        return l;
    }
    dlls_overlay_v2 overlay(const dlls_edit_light &light, const dlls_edit_options &options,
                            const dlls_affine &view) const {
        dlls_overlay_v2 out{};
        out.struct_size = sizeof out;
        instance_.check(require2().overlay(instance_.get(), &light, &options, &view, &out));
        return out;
    }
    uint32_t hitTest(const dlls_edit_light &light, const dlls_edit_options &options,
                     const dlls_affine &view, double x, double y, double tolerancePx) const {
        const double p[2] = {x, y};
        uint32_t handle = DLLS_HANDLE_NONE;
        instance_.check(
            require2().hit_test(instance_.get(), &light, &options, &view, p, tolerancePx, &handle));
        return handle;
    }
    dlls_drag_v2 begin(const dlls_edit_light &light, const dlls_edit_options &options,
                       const dlls_affine &view, uint32_t handle, double x, double y) const {
        const double p[2] = {x, y};
        dlls_drag_v2 drag{};
        drag.struct_size = sizeof drag;
        instance_.check(
            require2().drag_begin(instance_.get(), &light, &options, &view, handle, p, &drag));
        return drag;
    }
    dlls_edit_light update(const dlls_drag_v2 &drag, double x, double y, uint32_t modifiers) const {
        return call2(require2().drag_update, drag, x, y, modifiers);
    }
    dlls_edit_light end(const dlls_drag_v2 &drag, double x, double y, uint32_t modifiers) const {
        return call2(require2().drag_end, drag, x, y, modifiers);
    }

  private:
    const dlls_edit_v2 &require2() const {
        if (!table2_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_EDIT_V2_ID);
        return *table2_;
    }
    template <class Fn>
    dlls_edit_light call2(Fn fn, const dlls_drag_v2 &drag, double x, double y,
                          uint32_t modifiers) const {
        const double p[2] = {x, y};
        dlls_edit_light out{};
        out.struct_size = sizeof out;
        instance_.check(fn(instance_.get(), &drag, p, modifiers, &out));
        return out;
    }
    template <class Fn>
    dlls_light_params call(Fn fn, const dlls_drag &drag, double x, double y,
                           uint32_t modifiers) const {
        const double p[2] = {x, y};
        dlls_light_params out{};
        out.struct_size = sizeof out;
        instance_.check(fn(instance_.get(), &drag, p, modifiers, &out));
        return out;
    }

    const Instance &instance_;
    const dlls_edit_v1 &table_;
    const dlls_edit_v2 *table2_;
};

/// The light as JSON and stored in an SVG.
class DocumentApi {
  public:
    explicit DocumentApi(const Instance &instance)
        : instance_(instance),
          table_(instance.plugin().require<dlls_document_v1>(DLLS_DOCUMENT_ID)),
          table2_(instance.plugin().interface<dlls_document_v2>(DLLS_DOCUMENT_V2_ID)),
          table3_(instance.plugin().interface<dlls_document_v3>(DLLS_DOCUMENT_V3_ID)) {}

    static dlls_stored_light stored(const dlls_light_params &params, const std::string &gel) {
        dlls_stored_light s{};
        s.struct_size = sizeof s;
        s.params = params;
        if (gel.size() >= sizeof s.gel)
            throw Failure(DLLS_ERR_LIMIT,
                          "gel path longer than " + std::to_string(sizeof s.gel - 1) + " bytes");
        gel.copy(s.gel, gel.size());
        return s;
    }
    std::string toJson(const dlls_stored_light &light) const {
        size_t length = 0;
        const dlls_result r = table_.light_to_json(instance_.get(), &light, nullptr, 0, &length);
        if (r != DLLS_ERR_LIMIT) instance_.check(r);
        std::string json(length, '\0');
        instance_.check(
            table_.light_to_json(instance_.get(), &light, json.data(), length + 1, &length));
        return json;
    }
    dlls_stored_light fromJson(const std::string &json) const {
        dlls_stored_light out{};
        out.struct_size = sizeof out;
        instance_.check(table_.light_from_json(instance_.get(), json.data(), json.size(), &out));
        return out;
    }
    std::optional<dlls_stored_light> readSvg(const std::vector<char> &svg) const {
        dlls_stored_light out{};
        out.struct_size = sizeof out;
        dlls_bool found = 0;
        instance_.check(table_.svg_read_light(instance_.get(),
                                              reinterpret_cast<const uint8_t *>(svg.data()),
                                              svg.size(), &out, &found));
        if (!found) return std::nullopt;
        return out;
    }
    /// The SVG with `light` stored (nullptr: removed).
    std::vector<char> writeSvg(const std::vector<char> &svg, const dlls_stored_light *light) const {
        const auto *bytes = reinterpret_cast<const uint8_t *>(svg.data());
        size_t size = 0;
        const dlls_result r =
            table_.svg_write_light(instance_.get(), bytes, svg.size(), light, nullptr, 0, &size);
        if (r != DLLS_ERR_LIMIT) instance_.check(r);
        std::vector<char> out(size);
        instance_.check(table_.svg_write_light(instance_.get(), bytes, svg.size(), light,
                                               reinterpret_cast<uint8_t *>(out.data()), out.size(),
                                               &size));
        return out;
    }

    /// Sets of lights (dlls.document/2, ABI 1.6).
    bool hasLightSets() const { return table2_ != nullptr; }
    static dlls_stored_light_set emptySet() {
        dlls_stored_light_set s{};
        s.struct_size = sizeof s;
        s.ambient[0] = s.ambient[1] = s.ambient[2] = 0.2;
        return s;
    }
    /// Appends a light (Failure(LIMIT) when the set is full or a string too long).
    static dlls_stored_set_light &add(dlls_stored_light_set &set, const dlls_light_params &params,
                                      const std::string &gel, const std::string &name = {}) {
        if (set.count >= DLLS_MAX_LIGHTS)
            throw Failure(DLLS_ERR_LIMIT, "a light set holds at most 16 lights");
        dlls_stored_set_light &l = set.lights[set.count];
        l = dlls_stored_set_light{};
        l.struct_size = sizeof l;
        l.params = params;
        l.color[0] = l.color[1] = l.color[2] = 1;
        if (gel.size() >= sizeof l.gel || name.size() >= sizeof l.name)
            throw Failure(DLLS_ERR_LIMIT, "gel path or light name too long");
        gel.copy(l.gel, gel.size());
        name.copy(l.name, name.size());
        ++set.count;
        return l;
    }
    std::string toJson(const dlls_stored_light_set &set) const {
        const dlls_document_v2 &t = require2();
        size_t length = 0;
        const dlls_result r = t.light_set_to_json(instance_.get(), &set, nullptr, 0, &length);
        if (r != DLLS_ERR_LIMIT) instance_.check(r);
        std::string json(length, '\0');
        instance_.check(
            t.light_set_to_json(instance_.get(), &set, json.data(), length + 1, &length));
        return json;
    }
    dlls_stored_light_set setFromJson(const std::string &json) const {
        dlls_stored_light_set out = emptySet();
        instance_.check(
            require2().light_set_from_json(instance_.get(), json.data(), json.size(), &out));
        return out;
    }
    std::optional<dlls_stored_light_set> readSvgLights(const std::vector<char> &svg) const {
        dlls_stored_light_set out = emptySet();
        dlls_bool found = 0;
        instance_.check(require2().svg_read_lights(instance_.get(),
                                                   reinterpret_cast<const uint8_t *>(svg.data()),
                                                   svg.size(), &out, &found));
        if (!found) return std::nullopt;
        return out;
    }
    /// The SVG with `set` stored (nullptr: removed); unchanged when it stores this set.
    std::vector<char> writeSvgLights(const std::vector<char> &svg,
                                     const dlls_stored_light_set *set) const {
        const dlls_document_v2 &t = require2();
        const auto *bytes = reinterpret_cast<const uint8_t *>(svg.data());
        size_t size = 0;
        const dlls_result r =
            t.svg_write_lights(instance_.get(), bytes, svg.size(), set, nullptr, 0, &size);
        if (r != DLLS_ERR_LIMIT) instance_.check(r);
        std::vector<char> out(size);
        instance_.check(t.svg_write_lights(instance_.get(), bytes, svg.size(), set,
                                           reinterpret_cast<uint8_t *>(out.data()), out.size(),
                                           &size));
        return out;
    }

    /// The SVG with the named raised elements' data-profile set (ABI 1.9).
    std::vector<char> writeSvgProfiles(const std::vector<char> &svg,
                                       const std::vector<dlls_profile_override> &profiles) const {
        if (!table3_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_DOCUMENT_V3_ID);
        const auto *bytes = reinterpret_cast<const uint8_t *>(svg.data());
        size_t size = 0;
        const dlls_result r =
            table3_->svg_write_profiles(instance_.get(), bytes, svg.size(), profiles.data(),
                                        uint32_t(profiles.size()), nullptr, 0, &size);
        if (r != DLLS_ERR_LIMIT) instance_.check(r);
        std::vector<char> out(size);
        instance_.check(table3_->svg_write_profiles(
            instance_.get(), bytes, svg.size(), profiles.data(), uint32_t(profiles.size()),
            reinterpret_cast<uint8_t *>(out.data()), out.size(), &size));
        return out;
    }

  private:
    const dlls_document_v2 &require2() const {
        if (!table2_) throw Failure(DLLS_ERR_UNSUPPORTED, "the plugin lacks " DLLS_DOCUMENT_V2_ID);
        return *table2_;
    }
    const Instance &instance_;
    const dlls_document_v1 &table_;
    const dlls_document_v2 *table2_;
    const dlls_document_v3 *table3_;
};

}  // namespace dlls
