// Through the ABI: handles, drags and the stored light, as a host uses them, and the errors a
// host gets for bad input.
#include <gtest/gtest.h>
#include <dlls/cpp/edit.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

class EditAbi : public ::testing::Test {
  protected:
    EditAbi()
        : plugin_(DLLS_PLUGIN_PATH),
          instance_(plugin_),
          light_(instance_),
          edit_(instance_),
          document_(instance_),
          table_(plugin_.require<dlls_edit_v1>(DLLS_EDIT_ID)),
          documents_(plugin_.require<dlls_document_v1>(DLLS_DOCUMENT_ID)) {
        params_ = light_.defaults();
        params_.texture_rect = {10, 20, 100, 60};
        params_.shadow_dir[0] = 1;
        params_.shadow_dir[1] = 0;
        params_.alpha_s = 0.6;
        options_ = edit_.defaults();
    }
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    dlls::EditApi edit_;
    dlls::DocumentApi document_;
    const dlls_edit_v1 &table_;
    const dlls_document_v1 &documents_;
    dlls_light_params params_;
    dlls_edit_options options_;
    dlls_affine view_{3, 0, 0, 3, -5, 7};  // zoom 3 and a pan
};

TEST_F(EditAbi, EveryHandleHitsWhereTheOverlayDrawsIt) {
    const dlls_overlay o = edit_.overlay(params_, options_, view_);
    for (uint32_t h = DLLS_HANDLE_RECT_TOP_LEFT; h < DLLS_HANDLE_COUNT; ++h) {
        ASSERT_TRUE(o.handles[h].visible) << h;
        EXPECT_EQ(o.handles[h].kind, h);
        EXPECT_EQ(o.handles[h].screen[0], 3 * o.handles[h].canvas[0] - 5);
        EXPECT_EQ(edit_.hitTest(params_, options_, view_, o.handles[h].screen[0] + 1,
                                o.handles[h].screen[1], 5),
                  h);
    }
    EXPECT_NEAR(o.shadow_length, options_.reference_height * 0.8 / 0.6, 1e-12);
    EXPECT_EQ(o.reference_height, options_.reference_height);
}

TEST_F(EditAbi, ADragIsAPureFunctionOfItsStartAndThePointer) {
    const dlls_overlay o = edit_.overlay(params_, options_, view_);
    const double *at = o.handles[DLLS_HANDLE_SHADOW].screen;
    const dlls_drag d = edit_.begin(params_, options_, view_, DLLS_HANDLE_SHADOW, at[0], at[1]);
    EXPECT_EQ(std::memcmp(&d.start, &params_, sizeof params_), 0);
    // Intermediate positions do not matter: update(A) then update(B) equals update(B).
    const dlls_light_params b = edit_.update(d, at[0] + 30, at[1] + 60, 0);
    edit_.update(d, at[0] - 300, at[1], DLLS_MODIFIER_SHIFT);
    const dlls_light_params again = edit_.update(d, at[0] + 30, at[1] + 60, 0);
    EXPECT_EQ(std::memcmp(&b, &again, sizeof b), 0);
    const dlls_light_params end = edit_.end(d, at[0] + 30, at[1] + 60, 0);
    EXPECT_EQ(std::memcmp(&b, &end, sizeof b), 0);
    light_.validate(end);
    EXPECT_GT(end.shadow_dir[1], 0);          // the pointer went down: shadows turn toward +y
    EXPECT_LT(end.alpha_s, params_.alpha_s);  // and further out: longer shadows
}

TEST_F(EditAbi, BadInputFailsWithACodeAndAMessage) {
    const double p[2] = {1, 1};
    uint32_t handle = 0;
    dlls_affine singular{0, 0, 0, 0, 0, 0};
    EXPECT_EQ(table_.hit_test(instance_.get(), &params_, &options_, &singular, p, 4, &handle),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("screen_from_canvas"), std::string::npos);
    const double nan[2] = {NAN, 0};
    EXPECT_EQ(table_.hit_test(instance_.get(), &params_, &options_, &view_, nan, 4, &handle),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(table_.hit_test(instance_.get(), &params_, &options_, &view_, p, 4, nullptr),
              DLLS_ERR_NULL_POINTER);
    dlls_edit_options small = options_;
    small.struct_size = 8;
    EXPECT_EQ(table_.hit_test(instance_.get(), &params_, &small, &view_, p, 4, &handle),
              DLLS_ERR_STRUCT_SIZE);
    dlls_drag drag{};
    drag.struct_size = sizeof drag;
    EXPECT_EQ(table_.drag_begin(instance_.get(), &params_, &options_, &view_, 99, p, &drag),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("handle 99"), std::string::npos);
    EXPECT_EQ(table_.drag_begin(nullptr, &params_, &options_, &view_, 1, p, &drag),
              DLLS_ERR_INVALID_HANDLE);
    EXPECT_EQ(table_.drag_begin(instance_.get(), &params_, &options_, nullptr, 1, p, &drag),
              DLLS_ERR_NULL_POINTER);
    EXPECT_NE(instance_.lastError().find("screen_from_canvas"), std::string::npos);
    dlls_light_params bad = params_;
    bad.texture_rect.width = -1;
    EXPECT_EQ(table_.drag_begin(instance_.get(), &bad, &options_, &view_, 1, p, &drag),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("texture_rect.width"), std::string::npos);
}

TEST_F(EditAbi, TheLightRoundTripsThroughJsonAndTheSvg) {
    params_.blur_a = 0.1 + 0.2;
    params_.alpha_e = 1.0 / 3;
    const dlls_stored_light s = dlls::DocumentApi::stored(params_, "gels/warm.png");
    const std::string json = document_.toJson(s);
    const dlls_stored_light back = document_.fromJson(json);
    EXPECT_EQ(std::memcmp(&back.params, &s.params, sizeof s.params), 0);
    EXPECT_STREQ(back.gel, "gels/warm.png");

    const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'/>";
    const std::vector<char> svg(text.begin(), text.end());
    EXPECT_FALSE(document_.readSvg(svg));
    const std::vector<char> stored = document_.writeSvg(svg, &s);
    const auto read = document_.readSvg(stored);
    ASSERT_TRUE(read);
    EXPECT_EQ(std::memcmp(&read->params, &s.params, sizeof s.params), 0);
    EXPECT_FALSE(document_.readSvg(document_.writeSvg(stored, nullptr)));

    // Too small a buffer: DLLS_ERR_LIMIT with the size needed, nothing written.
    std::vector<char> small(4, 'x');
    size_t length = 0;
    EXPECT_EQ(documents_.light_to_json(instance_.get(), &s, small.data(), small.size(), &length),
              DLLS_ERR_LIMIT);
    EXPECT_EQ(length, json.size());
    EXPECT_EQ(std::string(small.begin(), small.end()), "xxxx");
    // Hostile metadata: a clear parse error, the output untouched.
    const std::string hostile =
        "<svg xmlns='http://www.w3.org/2000/svg'><metadata>"
        "<l:light xmlns:l='urn:dlls:light:1'>{\"format\":\"dlls.light\","
        "\"version\":1,\"alpha_s\":[1]}</l:light></metadata></svg>";
    dlls_stored_light out{};
    out.struct_size = sizeof out;
    dlls_bool found = 7;
    EXPECT_EQ(documents_.svg_read_light(instance_.get(),
                                        reinterpret_cast<const uint8_t *>(hostile.data()),
                                        hostile.size(), &out, &found),
              DLLS_ERR_PARSE);
    EXPECT_NE(instance_.lastError().find("alpha_s"), std::string::npos);
    EXPECT_EQ(found, 7u);
    EXPECT_EQ(out.params.struct_size, 0u);
}

}  // namespace

namespace {

class LightSetDocument : public EditAbi {};

TEST_F(LightSetDocument, ASetRoundTripsThroughJsonAndTheSvg) {
    dlls_stored_light_set set = dlls::DocumentApi::emptySet();
    set.ambient[0] = 0.05;
    set.ambient[1] = 0.1;
    set.ambient[2] = 0.3;
    dlls_stored_set_light &warm = dlls::DocumentApi::add(set, params_, "gels/warm.png", "warm");
    warm.color[1] = 0.55;
    warm.color[2] = 1.0 / 3;
    warm.gel_rotation_deg = 33.5;
    params_.alpha_e = 0.25;
    params_.shadow_dir[1] = -2;
    dlls::DocumentApi::add(set, params_, "", "cool").color[0] = 0.2;
    const std::string json = document_.toJson(set);
    EXPECT_NE(json.find("\"format\":\"dlls.lights\""), std::string::npos) << json;
    const dlls_stored_light_set back = document_.setFromJson(json);
    ASSERT_EQ(back.count, 2u);
    for (uint32_t k = 0; k < 2; ++k) {
        EXPECT_EQ(std::memcmp(&back.lights[k].params, &set.lights[k].params,
                              offsetof(dlls_light_params, ambient)),
                  0);
        EXPECT_STREQ(back.lights[k].name, set.lights[k].name);
        EXPECT_STREQ(back.lights[k].gel, set.lights[k].gel);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(back.lights[k].color[c], set.lights[k].color[c]);
        EXPECT_EQ(back.lights[k].gel_rotation_deg, set.lights[k].gel_rotation_deg);
    }
    // A turned gel cannot be said by dlls.document/1.
    {
        dlls_stored_light_set one = dlls::DocumentApi::emptySet();
        dlls::DocumentApi::add(one, params_, "").gel_rotation_deg = 10;
        const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'/>";
        const std::vector<char> turned = document_.writeSvgLights({text.begin(), text.end()}, &one);
        dlls_stored_light single{};
        single.struct_size = sizeof single;
        dlls_bool found = 0;
        EXPECT_EQ(documents_.svg_read_light(instance_.get(),
                                            reinterpret_cast<const uint8_t *>(turned.data()),
                                            turned.size(), &single, &found),
                  DLLS_ERR_UNSUPPORTED);
        EXPECT_EQ(document_.readSvgLights(turned)->lights[0].gel_rotation_deg, 10);
    }
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.ambient[c], set.ambient[c]);

    const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'>\n</svg>";
    const std::vector<char> svg(text.begin(), text.end());
    const std::vector<char> stored = document_.writeSvgLights(svg, &set);
    const auto read = document_.readSvgLights(stored);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->count, 2u);
    EXPECT_STREQ(read->lights[1].name, "cool");
    // Unchanged lights leave the document byte for byte; a changed one rewrites it.
    EXPECT_EQ(document_.writeSvgLights(stored, &*read), stored);
    dlls_stored_light_set changed = *read;
    changed.lights[1].params.alpha_s = 0.5;
    EXPECT_NE(document_.writeSvgLights(stored, &changed), stored);
    // dlls.document/1 cannot say two lights: a clear UNSUPPORTED, not the first one.
    dlls_stored_light one{};
    one.struct_size = sizeof one;
    dlls_bool found = 0;
    EXPECT_EQ(
        documents_.svg_read_light(instance_.get(), reinterpret_cast<const uint8_t *>(stored.data()),
                                  stored.size(), &one, &found),
        DLLS_ERR_UNSUPPORTED);
    EXPECT_NE(instance_.lastError().find("2 lights"), std::string::npos);
    // Removing them all.
    EXPECT_FALSE(document_.readSvgLights(document_.writeSvgLights(stored, nullptr)));
}

TEST_F(LightSetDocument, AOneLightDocumentReadsAsASetAndStaysAsItIsUntilChanged) {
    const dlls_stored_light s = dlls::DocumentApi::stored(params_, "gel.png");
    const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'>\n</svg>";
    const std::vector<char> old = document_.writeSvg({text.begin(), text.end()}, &s);
    const auto set = document_.readSvgLights(old);
    ASSERT_TRUE(set);
    ASSERT_EQ(set->count, 1u);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(set->ambient[c], params_.ambient);
        EXPECT_EQ(set->lights[0].color[c], 1.0);
    }
    EXPECT_STREQ(set->lights[0].gel, "gel.png");
    EXPECT_STREQ(set->lights[0].name, "");
    EXPECT_EQ(document_.writeSvgLights(old, &*set), old);  // the old form stays
    dlls_stored_light_set two = *set;
    dlls::DocumentApi::add(two, params_, "", "fill");
    const std::vector<char> written = document_.writeSvgLights(old, &two);
    const std::string now(written.begin(), written.end());
    EXPECT_NE(now.find("dlls.lights"), std::string::npos);
    EXPECT_EQ(now.find("\"format\":\"dlls.light\""), std::string::npos);  // one element, replaced
    EXPECT_EQ(document_.readSvgLights(written)->count, 2u);
}

TEST_F(LightSetDocument, BadSetsAreClearErrors) {
    auto fails = [&](const std::string &json, dlls_result code, const std::string &words) {
        dlls_stored_light_set out = dlls::DocumentApi::emptySet();
        out.count = 7;
        const dlls_document_v2 &t = plugin_.require<dlls_document_v2>(DLLS_DOCUMENT_V2_ID);
        EXPECT_EQ(t.light_set_from_json(instance_.get(), json.data(), json.size(), &out), code)
            << json;
        EXPECT_NE(instance_.lastError().find(words), std::string::npos) << instance_.lastError();
        EXPECT_EQ(out.count, 7u);  // untouched
    };
    const std::string head = "{\"format\":\"dlls.lights\",\"version\":1,";
    fails(head + "\"lights\":[{\"name\":\"a\"},{\"name\":\"a\"}]}", DLLS_ERR_INVALID_ARGUMENT,
          "lights[1]: the name \"a\"");
    fails(head + "\"lights\":[{\"alpha_s\":1,\"alpha_s\":1}]}", DLLS_ERR_PARSE, "appears twice");
    fails(head + "\"lights\":[{\"ambient\":0.3}]}", DLLS_ERR_PARSE, "\"ambient\"");
    fails(head + "\"lights\":[{\"color\":[1,-1,1]}]}", DLLS_ERR_INVALID_ARGUMENT, "color[1]");
    fails(head + "\"ambient\":[0,0,2],\"lights\":[]}", DLLS_ERR_INVALID_ARGUMENT, "ambient[2]");
    fails(head + "\"lights\":[{\"alpha_s\":0}]}", DLLS_ERR_INVALID_ARGUMENT, "lights[0]: alpha_s");
    fails(head + "\"lights\":{}}", DLLS_ERR_PARSE, "\"lights\"");
    fails("{\"format\":\"dlls.lights\",\"version\":2,\"lights\":[]}", DLLS_ERR_UNSUPPORTED,
          "version 2");
    std::string many = head + "\"lights\":[";
    for (int k = 0; k <= DLLS_MAX_LIGHTS; ++k) many += std::string(k ? "," : "") + "{}";
    fails(many + "]}", DLLS_ERR_LIMIT, "at most 16");
    fails(head + "\"lights\":[{\"blur\":[[[1]]]}]}", DLLS_ERR_PARSE, "nested too deeply");

    dlls_stored_light_set set = dlls::DocumentApi::emptySet();
    dlls::DocumentApi::add(set, params_, "", "x");
    set.lights[0].struct_size = 8;
    const dlls_document_v2 &t = plugin_.require<dlls_document_v2>(DLLS_DOCUMENT_V2_ID);
    size_t length = 0;
    EXPECT_EQ(t.light_set_to_json(instance_.get(), &set, nullptr, 0, &length),
              DLLS_ERR_STRUCT_SIZE);
    set.lights[0].struct_size = sizeof set.lights[0];
    set.count = DLLS_MAX_LIGHTS + 1;
    EXPECT_EQ(t.light_set_to_json(instance_.get(), &set, nullptr, 0, &length), DLLS_ERR_LIMIT);
}

}  // namespace

namespace {

class EditRotation : public EditAbi {
  protected:
    // The canvas point at (x, y) of the rectangle's own frame, turned by `degrees` (computed
    // here, not by the plugin).
    static std::array<double, 2> at(const dlls_rect_d &r, double degrees, double x, double y) {
        const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
        const double cx = r.x + r.width / 2, cy = r.y + r.height / 2;
        return {cx + c * x - s * y, cy + s * x + c * y};
    }
};

TEST_F(EditRotation, HandlesTurnWithTheGelAndTheRotationHandleTurnsIt) {
    ASSERT_TRUE(edit_.hasRotation());
    const dlls_edit_light light = dlls::EditApi::light(params_, 30);
    const dlls_overlay_v2 o = edit_.overlay(light, options_, view_);
    const dlls_rect_d &r = params_.texture_rect;
    const double hw = r.width / 2, hh = r.height / 2;
    const double corners[4][2] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
    for (int k = 0; k < 4; ++k) {
        const auto p = at(r, 30, corners[k][0], corners[k][1]);
        EXPECT_NEAR(o.overlay.rect_screen[k][0], 3 * p[0] - 5, 1e-9) << k;
        EXPECT_NEAR(o.overlay.rect_screen[k][1], 3 * p[1] + 7, 1e-9) << k;
    }
    const auto top = at(r, 30, 0, -hh);
    EXPECT_NEAR(o.overlay.handles[DLLS_HANDLE_RECT_TOP].canvas[0], top[0], 1e-9);
    // The rotation handle: 26 px beyond the top edge's middle, along the gel's -y.
    ASSERT_TRUE(o.rotate.visible);
    const auto rot = at(r, 30, 0, -hh - 26.0 / 3);
    EXPECT_NEAR(o.rotate.canvas[0], rot[0], 1e-9);
    EXPECT_NEAR(o.rotate.canvas[1], rot[1], 1e-9);
    EXPECT_EQ(o.gel_rotation_deg, 30);
    // Every handle hits where it is drawn; inside the turned rectangle moves it; a corner of
    // the upright rectangle outside the turned one hits nothing.
    EXPECT_EQ(edit_.hitTest(light, options_, view_, o.rotate.screen[0] + 1, o.rotate.screen[1], 5),
              uint32_t(DLLS_HANDLE_GEL_ROTATE));
    for (uint32_t h = DLLS_HANDLE_RECT_TOP_LEFT; h <= DLLS_HANDLE_RECT_LEFT; ++h)
        EXPECT_EQ(edit_.hitTest(light, options_, view_, o.overlay.handles[h].screen[0],
                                o.overlay.handles[h].screen[1], 5),
                  h);
    const auto inside = at(r, 30, hw - 3, 0);
    EXPECT_EQ(edit_.hitTest(light, options_, view_, 3 * inside[0] - 5, 3 * inside[1] + 7, 1),
              uint32_t(DLLS_HANDLE_RECT_MOVE));
    EXPECT_EQ(edit_.hitTest(light, options_, view_, 3 * (r.x + 1) - 5, 3 * (r.y + 1) + 7, 1),
              uint32_t(DLLS_HANDLE_NONE));

    // Dragging the rotation handle 40 degrees about the centre turns the gel by 40 (Shift: to
    // 15-degree steps); the rest of the light is as it was.
    const dlls_drag_v2 d = edit_.begin(light, options_, view_, DLLS_HANDLE_GEL_ROTATE,
                                       o.rotate.screen[0], o.rotate.screen[1]);
    const auto turned = at(r, 70, 0, -hh - 26.0 / 3);
    const dlls_edit_light after = edit_.update(d, 3 * turned[0] - 5, 3 * turned[1] + 7, 0);
    EXPECT_NEAR(after.gel_rotation_deg, 70, 1e-9);
    EXPECT_EQ(std::memcmp(&after.params, &params_, sizeof params_), 0);
    EXPECT_NEAR(
        edit_.end(d, 3 * turned[0] - 5, 3 * turned[1] + 7, DLLS_MODIFIER_SHIFT).gel_rotation_deg,
        75, 1e-9);
}

TEST_F(EditRotation, ACornerDragWorksInTheTurnedRectanglesFrame) {
    const dlls_edit_light light = dlls::EditApi::light(params_, 30);
    const dlls_overlay_v2 o = edit_.overlay(light, options_, view_);
    const double *corner = o.overlay.handles[DLLS_HANDLE_RECT_BOTTOM_RIGHT].screen;
    const dlls_drag_v2 d =
        edit_.begin(light, options_, view_, DLLS_HANDLE_RECT_BOTTOM_RIGHT, corner[0], corner[1]);
    // 12 screen px along the gel's own x: the width grows by 4 canvas units, the height stays,
    // the rotation stays and the opposite (top-left) corner stays where it was.
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
    const dlls_edit_light after = edit_.update(d, corner[0] + 12 * c, corner[1] + 12 * s, 0);
    EXPECT_NEAR(after.params.texture_rect.width, params_.texture_rect.width + 4, 1e-9);
    EXPECT_NEAR(after.params.texture_rect.height, params_.texture_rect.height, 1e-9);
    EXPECT_EQ(after.gel_rotation_deg, 30);
    const dlls_overlay_v2 moved = edit_.overlay(after, options_, view_);
    EXPECT_NEAR(moved.overlay.rect_screen[0][0], o.overlay.rect_screen[0][0], 1e-9);
    EXPECT_NEAR(moved.overlay.rect_screen[0][1], o.overlay.rect_screen[0][1], 1e-9);
}

TEST_F(EditRotation, UnturnedItIsEditOneAndEditOneNeverSeesTheRotationHandle) {
    const dlls_overlay one = edit_.overlay(params_, options_, view_);
    const dlls_overlay_v2 two = edit_.overlay(dlls::EditApi::light(params_, 0), options_, view_);
    EXPECT_EQ(std::memcmp(&one, &two.overlay, sizeof one), 0);
    // dlls.edit/1 refuses the rotation handle; its hit test never answers it.
    const double p[2] = {two.rotate.screen[0], two.rotate.screen[1]};
    dlls_drag drag{};
    drag.struct_size = sizeof drag;
    EXPECT_EQ(table_.drag_begin(instance_.get(), &params_, &options_, &view_,
                                DLLS_HANDLE_GEL_ROTATE, p, &drag),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(edit_.hitTest(params_, options_, view_, p[0], p[1], 3),
              uint32_t(DLLS_HANDLE_GEL_ROTATE));
    EXPECT_EQ(edit_.hitTest(dlls::EditApi::light(params_, 0), options_, view_, p[0], p[1], 3),
              uint32_t(DLLS_HANDLE_GEL_ROTATE));
}

}  // namespace
