// The documented result codes from every entry point, table-driven: a NULL or foreign instance
// gives DLLS_ERR_INVALID_HANDLE, each required pointer left NULL gives DLLS_ERR_NULL_POINTER,
// a NULL, destroyed or foreign object handle gives DLLS_ERR_INVALID_HANDLE, a non-zero
// reserved field gives DLLS_ERR_INVALID_ARGUMENT; with every argument valid the call succeeds.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>
#include <dlls/cpp/edit.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
    "<rect x='10' y='10' width='8' height='8' data-height='5'/></svg>";

// Everything a call may need, valid.
struct Arguments {
    dlls_instance inst = nullptr;
    dlls_scene scene = nullptr;
    dlls_accumulator accumulator = nullptr;
    dlls_light_params params{};
    dlls_light_derived derived{};
    dlls_ray_eval ray{};
    dlls_scene_desc desc{};
    dlls_scene_info info{};
    dlls_object_info object{};
    dlls_edit_options options{};
    dlls_affine view{1, 0, 0, 1, 0, 0};
    dlls_overlay overlay{};
    dlls_drag drag{};
    dlls_stored_light stored{};
    // The 1.6 forms: a one-light set, its stored form, the light with its gel's turn.
    dlls_set_light setLight{};
    dlls_light_set set{};
    dlls_stored_light_set storedSet{};
    dlls_edit_light editLight{};
    dlls_overlay_v2 overlay2{};
    dlls_drag_v2 drag2{};
    std::string setJson;
    dlls_light_field_info field{};
    uint32_t count = 0;
    dlls_render_request request{};
    dlls_render_stats stats{};
    std::vector<float> pixels = std::vector<float>(40 * 30 * 4, 0.0f);
    dlls_image_view image{};
    double point[2] = {20, 15}, kappa[2] = {0, 0}, number = 0;
    uint32_t handle = 0;
    dlls_bool found = 0;
    size_t length = 0;
    char buffer[1 << 16] = {};
    std::string json, svg = kScene, dir = std::filesystem::temp_directory_path().string();
    std::string png = dir + "/dlls-codes-" + std::to_string(::getpid()) + ".png";
};

struct Call {
    const char *name;
    // Runs the call; `nulled` is the index of the pointer argument to pass NULL (-1: none).
    std::function<dlls_result(Arguments &, int nulled)> run;
    int pointers;  // how many required pointer arguments it has
};

template <class T>
T *orNull(T *p, int nulled, int index) {
    return nulled == index ? nullptr : p;
}

class ResultCodes : public ::testing::Test {
  protected:
    ResultCodes() : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_) {
        a_.inst = instance_.get();
        core_ = &plugin_.core();
        light_ = &plugin_.require<dlls_light_v1>(DLLS_LIGHT_ID);
        scene_ = &plugin_.require<dlls_scene_v1>(DLLS_SCENE_ID);
        gel_ = &plugin_.require<dlls_gel_v2>(DLLS_GEL_V2_ID);
        render_ = &plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
        progressive_ = &plugin_.require<dlls_progressive_v1>(DLLS_PROGRESSIVE_ID);
        io_ = &plugin_.require<dlls_image_io_v1>(DLLS_IMAGE_IO_ID);
        io2_ = &plugin_.require<dlls_image_io_v2>(DLLS_IMAGE_IO_V2_ID);
        gel3_ = &plugin_.require<dlls_gel_v3>(DLLS_GEL_V3_ID);
        edit_ = &plugin_.require<dlls_edit_v1>(DLLS_EDIT_ID);
        document_ = &plugin_.require<dlls_document_v1>(DLLS_DOCUMENT_ID);
        render2_ = &plugin_.require<dlls_render_v2>(DLLS_RENDER_V2_ID);
        progressive2_ = &plugin_.require<dlls_progressive_v2>(DLLS_PROGRESSIVE_V2_ID);
        edit2_ = &plugin_.require<dlls_edit_v2>(DLLS_EDIT_V2_ID);
        document2_ = &plugin_.require<dlls_document_v2>(DLLS_DOCUMENT_V2_ID);
        fields_ = &plugin_.require<dlls_light_fields_v1>(DLLS_LIGHT_FIELDS_ID);
        for (auto *s : {&a_.params.struct_size}) *s = sizeof a_.params;
        light_->params_default(a_.inst, &a_.params);
        a_.params.texture_rect = {0, 0, 40, 30};
        a_.derived.struct_size = sizeof a_.derived;
        a_.ray.struct_size = sizeof a_.ray;
        a_.desc.struct_size = sizeof a_.desc;
        a_.desc.svg_data = reinterpret_cast<const uint8_t *>(kScene.data());
        a_.desc.svg_size = kScene.size();
        a_.info.struct_size = sizeof a_.info;
        a_.object.struct_size = sizeof a_.object;
        a_.options.struct_size = sizeof a_.options;
        edit_->options_default(a_.inst, &a_.options);
        a_.overlay.struct_size = sizeof a_.overlay;
        a_.stored.struct_size = sizeof a_.stored;
        a_.stored.params = a_.params;
        a_.image = {a_.pixels.data(), 40 * 16, 40, 30, DLLS_PIXEL_RGBA_F32, 0};
        a_.request.struct_size = sizeof a_.request;
        a_.request.scale = 1;
        a_.request.window = {0, 0, 40, 30};
        a_.request.irradiance = &a_.image;
        a_.stats.struct_size = sizeof a_.stats;
        EXPECT_EQ(scene_->create(a_.inst, &a_.desc, &a_.scene), DLLS_OK);
        EXPECT_EQ(progressive_->accumulator_create(a_.inst, &a_.accumulator), DLLS_OK);
        a_.drag.struct_size = sizeof a_.drag;
        EXPECT_EQ(edit_->drag_begin(a_.inst, &a_.params, &a_.options, &a_.view, DLLS_HANDLE_SHADOW,
                                    a_.point, &a_.drag),
                  DLLS_OK);
        a_.drag.struct_size = sizeof a_.drag;
        size_t n = 0;
        EXPECT_EQ(document_->light_to_json(a_.inst, &a_.stored, a_.buffer, sizeof a_.buffer, &n),
                  DLLS_OK);
        a_.json.assign(a_.buffer, n);
        a_.setLight.struct_size = sizeof a_.setLight;
        a_.setLight.params = a_.params;
        a_.setLight.color[0] = a_.setLight.color[1] = a_.setLight.color[2] = 1;
        a_.set.struct_size = sizeof a_.set;
        a_.set.count = 1;
        a_.set.lights = &a_.setLight;
        a_.storedSet.struct_size = sizeof a_.storedSet;
        a_.storedSet.count = 1;
        a_.storedSet.ambient[0] = a_.storedSet.ambient[1] = a_.storedSet.ambient[2] = 0.2;
        a_.storedSet.lights[0].struct_size = sizeof a_.storedSet.lights[0];
        a_.storedSet.lights[0].params = a_.params;
        for (double &c : a_.storedSet.lights[0].color) c = 1;
        EXPECT_EQ(
            document2_->light_set_to_json(a_.inst, &a_.storedSet, a_.buffer, sizeof a_.buffer, &n),
            DLLS_OK);
        a_.setJson.assign(a_.buffer, n);
        a_.editLight.struct_size = sizeof a_.editLight;
        a_.editLight.params = a_.params;
        a_.editLight.gel_rotation_deg = 30;
        a_.overlay2.struct_size = sizeof a_.overlay2;
        a_.drag2.struct_size = sizeof a_.drag2;
        EXPECT_EQ(edit2_->drag_begin(a_.inst, &a_.editLight, &a_.options, &a_.view,
                                     DLLS_HANDLE_GEL_ROTATE, a_.point, &a_.drag2),
                  DLLS_OK);
        a_.field.struct_size = sizeof a_.field;
    }
    ~ResultCodes() override {
        progressive_->accumulator_destroy(a_.accumulator);
        scene_->destroy(a_.scene);
        std::filesystem::remove(a_.png);
    }

    std::vector<Call> calls() {
        std::vector<Call> c;
        auto add = [&](const char *name, int pointers, auto run) {
            c.push_back({name, run, pointers});
        };
        add("light.params_default", 1, [this](Arguments &a, int k) {
            return light_->params_default(a.inst, orNull(&a.params, k, 0));
        });
        add("light.validate", 1, [this](Arguments &a, int k) {
            return light_->validate(a.inst, orNull(&a.params, k, 0));
        });
        add("light.derive", 2, [this](Arguments &a, int k) {
            return light_->derive(a.inst, orNull(&a.params, k, 0), orNull(&a.derived, k, 1));
        });
        add("light.alpha_s_from_shadow_length", 1, [this](Arguments &a, int k) {
            return light_->alpha_s_from_shadow_length(a.inst, 3, 20, orNull(&a.number, k, 0));
        });
        add("light.shadow_length_from_alpha_s", 1, [this](Arguments &a, int k) {
            return light_->shadow_length_from_alpha_s(a.inst, 0.5, 20, orNull(&a.number, k, 0));
        });
        add("light.evaluate_ray", 4, [this](Arguments &a, int k) {
            return light_->evaluate_ray(a.inst, orNull(&a.params, k, 0), orNull(a.point, k, 1),
                                        orNull(a.kappa, k, 2), orNull(&a.ray, k, 3));
        });
        add("scene.create", 2, [this](Arguments &a, int k) {
            dlls_scene s = nullptr;
            const dlls_result r = scene_->create(a.inst, orNull(&a.desc, k, 0), orNull(&s, k, 1));
            scene_->destroy(s);
            return r;
        });
        add("scene.get_info", 1, [this](Arguments &a, int k) {
            return scene_->get_info(a.inst, a.scene, orNull(&a.info, k, 0));
        });
        add("scene.get_object", 1, [this](Arguments &a, int k) {
            return scene_->get_object(a.inst, a.scene, 0, orNull(&a.object, k, 0));
        });
        add("gel.create", 2, [this](Arguments &a, int k) {
            dlls_gel g = nullptr;
            const dlls_result r = gel_->create(a.inst, orNull(&a.image, k, 0), orNull(&g, k, 1));
            gel_->destroy(g);
            return r;
        });
        add("render.render", 2, [this](Arguments &a, int k) {
            return render_->render(a.inst, a.scene, orNull(&a.params, k, 0), nullptr,
                                   orNull(&a.request, k, 1), &a.stats);
        });
        add("progressive.accumulator_create", 1, [this](Arguments &a, int k) {
            dlls_accumulator acc = nullptr;
            const dlls_result r = progressive_->accumulator_create(a.inst, orNull(&acc, k, 0));
            progressive_->accumulator_destroy(acc);
            return r;
        });
        add("progressive.render_pass", 2, [this](Arguments &a, int k) {
            return progressive_->render_pass(a.inst, a.accumulator, a.scene,
                                             orNull(&a.params, k, 0), nullptr,
                                             orNull(&a.request, k, 1), nullptr);
        });
        add("image_io.write", 2, [this](Arguments &a, int k) {
            return io_->write(a.inst, orNull(a.png.c_str(), k, 0), orNull(&a.image, k, 1));
        });
        add("image_io2.write_with", 2, [this](Arguments &a, int k) {
            dlls_image_write_options options{};
            options.struct_size = sizeof options;
            options.bits_per_channel = 16;
            return io2_->write_with(a.inst, orNull(a.png.c_str(), k, 0), orNull(&a.image, k, 1),
                                    &options);
        });
        add("gel3.load_embedded", 3, [this](Arguments &a, int k) {
            static const std::string svg =
                "<svg xmlns='http://www.w3.org/2000/svg'><image id='g' href=\"data:image/svg+xml,"
                "%3Csvg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 1 1'/%3E\"/></svg>";
            dlls_gel g = nullptr;
            const dlls_result r = gel3_->load_embedded(
                a.inst, orNull(reinterpret_cast<const uint8_t *>(svg.data()), k, 0), svg.size(),
                orNull("g", k, 1), orNull(&g, k, 2));
            gel3_->destroy(g);
            return r;
        });
        add("edit.options_default", 1, [this](Arguments &a, int k) {
            return edit_->options_default(a.inst, orNull(&a.options, k, 0));
        });
        add("edit.overlay", 4, [this](Arguments &a, int k) {
            return edit_->overlay(a.inst, orNull(&a.params, k, 0), orNull(&a.options, k, 1),
                                  orNull(&a.view, k, 2), orNull(&a.overlay, k, 3));
        });
        add("edit.hit_test", 5, [this](Arguments &a, int k) {
            return edit_->hit_test(a.inst, orNull(&a.params, k, 0), orNull(&a.options, k, 1),
                                   orNull(&a.view, k, 2), orNull(a.point, k, 3), 4,
                                   orNull(&a.handle, k, 4));
        });
        add("edit.drag_begin", 5, [this](Arguments &a, int k) {
            dlls_drag d{};
            d.struct_size = sizeof d;
            return edit_->drag_begin(a.inst, orNull(&a.params, k, 0), orNull(&a.options, k, 1),
                                     orNull(&a.view, k, 2), DLLS_HANDLE_SHADOW,
                                     orNull(a.point, k, 3), orNull(&d, k, 4));
        });
        add("edit.drag_update", 3, [this](Arguments &a, int k) {
            dlls_light_params out{};
            out.struct_size = sizeof out;
            return edit_->drag_update(a.inst, orNull(&a.drag, k, 0), orNull(a.point, k, 1), 0,
                                      orNull(&out, k, 2));
        });
        add("edit.drag_end", 3, [this](Arguments &a, int k) {
            dlls_light_params out{};
            out.struct_size = sizeof out;
            return edit_->drag_end(a.inst, orNull(&a.drag, k, 0), orNull(a.point, k, 1), 0,
                                   orNull(&out, k, 2));
        });
        add("document.light_to_json", 2, [this](Arguments &a, int k) {
            return document_->light_to_json(a.inst, orNull(&a.stored, k, 0), a.buffer,
                                            sizeof a.buffer, orNull(&a.length, k, 1));
        });
        add("document.light_from_json", 2, [this](Arguments &a, int k) {
            dlls_stored_light out{};
            out.struct_size = sizeof out;
            out.params.struct_size = sizeof out.params;
            return document_->light_from_json(a.inst, orNull(a.json.c_str(), k, 0), a.json.size(),
                                              orNull(&out, k, 1));
        });
        add("document.svg_read_light", 3, [this](Arguments &a, int k) {
            dlls_stored_light out{};
            out.struct_size = sizeof out;
            return document_->svg_read_light(
                a.inst, orNull(reinterpret_cast<const uint8_t *>(a.svg.data()), k, 0), a.svg.size(),
                orNull(&out, k, 1), orNull(&a.found, k, 2));
        });
        add("document.svg_write_light", 2, [this](Arguments &a, int k) {
            return document_->svg_write_light(
                a.inst, orNull(reinterpret_cast<const uint8_t *>(a.svg.data()), k, 0), a.svg.size(),
                &a.stored, reinterpret_cast<uint8_t *>(a.buffer), sizeof a.buffer,
                orNull(&a.length, k, 1));
        });
        // 1.6: light sets, the turned gel's handles, stored sets; 1.7: the light's fields.
        add("render2.render", 2, [this](Arguments &a, int k) {
            return render2_->render(a.inst, a.scene, orNull(&a.set, k, 0), orNull(&a.request, k, 1),
                                    nullptr);
        });
        add("progressive2.render_pass", 2, [this](Arguments &a, int k) {
            return progressive2_->render_pass(a.inst, a.accumulator, a.scene, orNull(&a.set, k, 0),
                                              orNull(&a.request, k, 1), nullptr);
        });
        add("edit2.overlay", 4, [this](Arguments &a, int k) {
            return edit2_->overlay(a.inst, orNull(&a.editLight, k, 0), orNull(&a.options, k, 1),
                                   orNull(&a.view, k, 2), orNull(&a.overlay2, k, 3));
        });
        add("edit2.hit_test", 5, [this](Arguments &a, int k) {
            return edit2_->hit_test(a.inst, orNull(&a.editLight, k, 0), orNull(&a.options, k, 1),
                                    orNull(&a.view, k, 2), orNull(a.point, k, 3), 4,
                                    orNull(&a.handle, k, 4));
        });
        add("edit2.drag_begin", 5, [this](Arguments &a, int k) {
            dlls_drag_v2 d{};
            d.struct_size = sizeof d;
            return edit2_->drag_begin(a.inst, orNull(&a.editLight, k, 0), orNull(&a.options, k, 1),
                                      orNull(&a.view, k, 2), DLLS_HANDLE_SHADOW,
                                      orNull(a.point, k, 3), orNull(&d, k, 4));
        });
        add("edit2.drag_update", 3, [this](Arguments &a, int k) {
            dlls_edit_light out{};
            out.struct_size = sizeof out;
            return edit2_->drag_update(a.inst, orNull(&a.drag2, k, 0), orNull(a.point, k, 1), 0,
                                       orNull(&out, k, 2));
        });
        add("edit2.drag_end", 3, [this](Arguments &a, int k) {
            dlls_edit_light out{};
            out.struct_size = sizeof out;
            return edit2_->drag_end(a.inst, orNull(&a.drag2, k, 0), orNull(a.point, k, 1), 0,
                                    orNull(&out, k, 2));
        });
        add("document2.light_set_to_json", 2, [this](Arguments &a, int k) {
            return document2_->light_set_to_json(a.inst, orNull(&a.storedSet, k, 0), a.buffer,
                                                 sizeof a.buffer, orNull(&a.length, k, 1));
        });
        add("document2.light_set_from_json", 2, [this](Arguments &a, int k) {
            auto out = std::make_unique<dlls_stored_light_set>();
            out->struct_size = sizeof *out;
            return document2_->light_set_from_json(a.inst, orNull(a.setJson.c_str(), k, 0),
                                                   a.setJson.size(), orNull(out.get(), k, 1));
        });
        add("document2.svg_read_lights", 3, [this](Arguments &a, int k) {
            auto out = std::make_unique<dlls_stored_light_set>();
            out->struct_size = sizeof *out;
            return document2_->svg_read_lights(
                a.inst, orNull(reinterpret_cast<const uint8_t *>(a.svg.data()), k, 0), a.svg.size(),
                orNull(out.get(), k, 1), orNull(&a.found, k, 2));
        });
        add("document2.svg_write_lights", 2, [this](Arguments &a, int k) {
            return document2_->svg_write_lights(
                a.inst, orNull(reinterpret_cast<const uint8_t *>(a.svg.data()), k, 0), a.svg.size(),
                &a.storedSet, reinterpret_cast<uint8_t *>(a.buffer), sizeof a.buffer,
                orNull(&a.length, k, 1));
        });
        add("light_fields.count", 1,
            [this](Arguments &a, int k) { return fields_->count(a.inst, orNull(&a.count, k, 0)); });
        add("light_fields.info", 1, [this](Arguments &a, int k) {
            return fields_->info(a.inst, 3, orNull(&a.field, k, 0));
        });
        return c;
    }

    dlls::Plugin plugin_;
    dlls::Instance instance_;
    Arguments a_;
    const dlls_core_v1 *core_;
    const dlls_light_v1 *light_;
    const dlls_scene_v1 *scene_;
    const dlls_gel_v2 *gel_;
    const dlls_render_v1 *render_;
    const dlls_progressive_v1 *progressive_;
    const dlls_image_io_v1 *io_;
    const dlls_image_io_v2 *io2_;
    const dlls_gel_v3 *gel3_;
    const dlls_edit_v1 *edit_;
    const dlls_document_v1 *document_;
    const dlls_render_v2 *render2_;
    const dlls_progressive_v2 *progressive2_;
    const dlls_edit_v2 *edit2_;
    const dlls_document_v2 *document2_;
    const dlls_light_fields_v1 *fields_;
};

TEST_F(ResultCodes, EveryEntryPointAnswersWithTheDocumentedCodes) {
    int foreign = 0;
    for (const Call &call : calls()) {
        EXPECT_EQ(call.run(a_, -1), DLLS_OK) << call.name << " with valid arguments";
        for (int k = 0; k < call.pointers; ++k)
            EXPECT_EQ(call.run(a_, k), DLLS_ERR_NULL_POINTER) << call.name << " pointer " << k;
        for (dlls_instance bad :
             {static_cast<dlls_instance>(nullptr), reinterpret_cast<dlls_instance>(&foreign)}) {
            Arguments copy = a_;
            copy.inst = bad;
            EXPECT_EQ(call.run(copy, -1), DLLS_ERR_INVALID_HANDLE) << call.name << " instance";
        }
    }
}

TEST_F(ResultCodes, NullDestroyedAndForeignObjectHandlesAreInvalidHandles) {
    dlls_scene destroyed = nullptr;
    ASSERT_EQ(scene_->create(a_.inst, &a_.desc, &destroyed), DLLS_OK);
    scene_->destroy(destroyed);
    int foreign = 0;
    for (dlls_scene bad :
         {static_cast<dlls_scene>(nullptr), destroyed, reinterpret_cast<dlls_scene>(&foreign)}) {
        EXPECT_EQ(scene_->get_info(a_.inst, bad, &a_.info), DLLS_ERR_INVALID_HANDLE);
        EXPECT_EQ(scene_->get_object(a_.inst, bad, 0, &a_.object), DLLS_ERR_INVALID_HANDLE);
        EXPECT_EQ(render_->render(a_.inst, bad, &a_.params, nullptr, &a_.request, nullptr),
                  DLLS_ERR_INVALID_HANDLE);
        EXPECT_EQ(progressive_->render_pass(a_.inst, a_.accumulator, bad, &a_.params, nullptr,
                                            &a_.request, nullptr),
                  DLLS_ERR_INVALID_HANDLE);
    }
    EXPECT_EQ(render_->render(a_.inst, a_.scene, &a_.params, reinterpret_cast<dlls_gel>(&foreign),
                              &a_.request, nullptr),
              DLLS_ERR_INVALID_HANDLE);
    for (dlls_accumulator bad :
         {static_cast<dlls_accumulator>(nullptr), reinterpret_cast<dlls_accumulator>(&foreign)})
        EXPECT_EQ(progressive_->render_pass(a_.inst, bad, a_.scene, &a_.params, nullptr,
                                            &a_.request, nullptr),
                  DLLS_ERR_INVALID_HANDLE);
    // Destroying NULL, destroyed and foreign handles is ignored (no crash).
    scene_->destroy(nullptr);
    scene_->destroy(reinterpret_cast<dlls_scene>(&foreign));
    gel_->destroy(reinterpret_cast<dlls_gel>(&foreign));
    progressive_->accumulator_destroy(reinterpret_cast<dlls_accumulator>(&foreign));
}

TEST_F(ResultCodes, ReservedFieldsMustBeZero) {
    dlls_image_view view = a_.image;
    view.reserved = 7;
    dlls_render_request r = a_.request;
    r.irradiance = &view;
    EXPECT_EQ(render_->render(a_.inst, a_.scene, &a_.params, nullptr, &r, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(io_->write(a_.inst, a_.png.c_str(), &view), DLLS_ERR_INVALID_ARGUMENT);
    dlls_gel g = nullptr;
    EXPECT_EQ(gel_->create(a_.inst, &view, &g), DLLS_ERR_INVALID_ARGUMENT);
    dlls_edit_options options = a_.options;
    options.reserved = 1;
    EXPECT_EQ(edit_->overlay(a_.inst, &a_.params, &options, &a_.view, &a_.overlay),
              DLLS_ERR_INVALID_ARGUMENT);
    dlls_stored_light stored = a_.stored;
    stored.reserved = 1;
    size_t n = 0;
    EXPECT_EQ(document_->light_to_json(a_.inst, &stored, a_.buffer, sizeof a_.buffer, &n),
              DLLS_ERR_INVALID_ARGUMENT);
    dlls_scene_desc desc = a_.desc;
    desc.reserved = 1;
    dlls_scene scene = nullptr;
    EXPECT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(scene, nullptr);
    dlls_host host{};
    host.struct_size = sizeof host;
    host.reserved = 1;
    dlls_instance other = nullptr;
    EXPECT_EQ(core_->instance_create(&host, &other), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(other, nullptr);
}

// dlls_scene_desc grew in 1.5 (allowed_dirs): a 1.4 host's smaller struct still loads, a
// count without its array is a NULL pointer, and neither leaves a handle behind.
TEST_F(ResultCodes, SceneDescriptionsOfEarlierLayoutsAndTheirAllowedFolders) {
    dlls_scene_desc desc = a_.desc;
    desc.struct_size = offsetof(dlls_scene_desc, allowed_dirs);
    dlls_scene scene = nullptr;
    ASSERT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_OK);
    scene_->destroy(scene);
    scene = nullptr;
    desc.struct_size = offsetof(dlls_scene_desc, base_dir);  // below the 1.0 layout
    EXPECT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_ERR_STRUCT_SIZE);
    desc = a_.desc;
    desc.allowed_count = 1;
    EXPECT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_ERR_NULL_POINTER);
    const char *dirs[2] = {a_.dir.c_str(), nullptr};
    desc.allowed_dirs = dirs;
    desc.allowed_count = 2;
    EXPECT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_ERR_NULL_POINTER);
    EXPECT_EQ(scene, nullptr);
    desc.allowed_count = 1;
    ASSERT_EQ(scene_->create(a_.inst, &desc, &scene), DLLS_OK);
    scene_->destroy(scene);
}

}  // namespace
