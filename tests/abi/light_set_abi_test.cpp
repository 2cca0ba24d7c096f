// Through the ABI: several lights in one render (dlls.render/2, dlls.progressive/2).
// The yardstick is the plugin's own one-light render: a set must be its lights' renders,
// tinted and summed, at every level; the one-light set must be dlls.render/1 bit for bit.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 200 150'>"
    "<rect width='200' height='150' fill='#ffffff'/>"
    "<rect id='card' x='60' y='40' width='30' height='40' fill='#405070' data-height='12'/>"
    "<circle id='disc' cx='140' cy='90' r='15' fill='#a03020' data-height='6'/>"
    "</svg>";

class LightSetAbi : public ::testing::Test {
  protected:
    LightSetAbi()
        : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_), light_(instance_), api_(instance_) {
        scene_ = api_.loadScene(kScene.data(), kScene.size());
        a_ = light_.defaults();
        a_.texture_rect = {0, 0, 200, 150};
        a_.shadow_dir[0] = 1;
        a_.shadow_dir[1] = 0.5;
        a_.alpha_s = 0.7;
        a_.blur_a = 3;
        a_.blur_b = 2;
        b_ = a_;
        b_.texture_rect = {40, 20, 120, 100};
        b_.shadow_dir[0] = -1;
        b_.shadow_dir[1] = 0.2;
        b_.alpha_s = 0.85;
        b_.blur_a = 0;
        b_.blur_b = 0;
        b_.alpha_e = 0.3;
    }

    dlls_render_request request(uint32_t quality, std::vector<float> &out, dlls_image_view &view,
                                std::vector<float> *composite = nullptr,
                                dlls_image_view *compositeView = nullptr) const {
        out.assign(size_t(w_) * h_ * 3, -1.0f);
        view = {out.data(), int64_t(w_) * 12, w_, h_, DLLS_PIXEL_RGB_F32, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = quality;
        r.scale = scale_;
        r.window = {0, 0, w_, h_};
        r.seed = 5;
        r.samples = quality >= DLLS_QUALITY_FINAL ? 16 : 0;
        r.irradiance = &view;
        if (composite) {
            composite->assign(size_t(w_) * h_ * 4, -1.0f);
            *compositeView = {composite->data(), int64_t(w_) * 16, w_, h_, DLLS_PIXEL_RGBA_F32, 0};
            r.composite = compositeView;
        }
        return r;
    }

    // The bytes written by one dlls.render/1 call of `params`.
    std::vector<float> alone(const dlls_light_params &params, uint32_t quality) const {
        std::vector<float> out;
        dlls_image_view view;
        api_.render(scene_, params, nullptr, request(quality, out, view));
        return out;
    }

    int w_ = 200, h_ = 150;
    double scale_ = 1;
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    dlls::RenderApi api_;
    dlls::Scene scene_;
    dlls_light_params a_{}, b_{};
};

TEST_F(LightSetAbi, AOneLightSetIsTheOneLightRenderBitForBit) {
    for (uint32_t q :
         {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL, DLLS_QUALITY_REFERENCE}) {
        std::vector<float> e1, c1, e2, c2;
        dlls_image_view v1, cv1, v2, cv2;
        api_.render(scene_, a_, nullptr, request(q, e1, v1, &c1, &cv1));
        dlls::LightSet set;
        set.add(a_);
        set.ambient = {a_.ambient, a_.ambient, a_.ambient};
        const dlls_render_stats s = api_.render(scene_, set, request(q, e2, v2, &c2, &cv2));
        EXPECT_EQ(0, std::memcmp(e1.data(), e2.data(), e1.size() * 4)) << "quality " << q;
        EXPECT_EQ(0, std::memcmp(c1.data(), c2.data(), c1.size() * 4)) << "quality " << q;
        EXPECT_GT(s.gel_height, 0);
    }
}

TEST_F(LightSetAbi, TheSetIsItsLightsTintedAndSummed) {
    const std::array<double, 3> ca{1.0, 0.55, 0.2}, cb{0.25, 0.5, 1.0};
    for (uint32_t q :
         {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL, DLLS_QUALITY_REFERENCE}) {
        const std::vector<float> ea = alone(a_, q), eb = alone(b_, q);
        dlls::LightSet set;
        set.add(a_, nullptr, ca, "warm");
        set.add(b_, nullptr, cb, "cool");
        std::vector<float> e;
        dlls_image_view v;
        const dlls_render_stats s = api_.render(scene_, set, request(q, e, v));
        size_t mismatches = 0;
        double total = 0;
        for (size_t p = 0; p < e.size(); ++p) {
            const int c = int(p % 3);
            const float expected = ea[p] * float(ca[size_t(c)]) + float(cb[size_t(c)]) * eb[p];
            mismatches += e[p] != expected;
            total += e[p];
        }
        EXPECT_EQ(mismatches, 0u) << "quality " << q;
        EXPECT_GT(total, 0.1 * double(e.size()));
        if (q < DLLS_QUALITY_REFERENCE)
            EXPECT_GT(s.work.tiles_shaded, 0u);  // both lights'
        else
            EXPECT_GT(s.work.shadow_rays, 0u);
    }
}

TEST_F(LightSetAbi, TheAmbientIsAppliedOncePerChannel) {
    // On the white canvas (linear 1) away from the objects: lit = a + (1 - a) E per channel.
    dlls::LightSet set;
    set.add(a_, nullptr, {0.9, 0.8, 0.7}, "one");
    set.add(b_, nullptr, {0.1, 0.3, 0.5}, "two");
    set.ambient = {0.05, 0.15, 0.3};
    std::vector<float> e, lit;
    dlls_image_view v, cv;
    api_.render(scene_, set, request(DLLS_QUALITY_PREVIEW, e, v, &lit, &cv));
    int checked = 0;
    for (int j = 0; j < h_; j += 7)
        for (int i = 0; i < 50; i += 7) {  // left of every object and its shadows
            const size_t p = size_t(j) * w_ + i;
            for (int c = 0; c < 3; ++c) {
                const double a = set.ambient[size_t(c)];
                EXPECT_NEAR(lit[p * 4 + c], a + (1 - a) * e[p * 3 + c], 1e-5);
            }
            ++checked;
        }
    EXPECT_GT(checked, 100);

    dlls::LightSet none;  // no lights: the ambient alone
    none.ambient = {0.1, 0.2, 0.4};
    api_.render(scene_, none, request(DLLS_QUALITY_DRAFT, e, v, &lit, &cv));
    for (size_t p = 0; p < size_t(w_) * h_; ++p) ASSERT_EQ(e[p * 3 + 1], 0.0f);
    EXPECT_NEAR(lit[1], 0.2, 1e-6);  // the white canvas's top-left pixel
    EXPECT_NEAR(lit[2], 0.4, 1e-6);
}

TEST_F(LightSetAbi, BadSetsAreClearErrors) {
    const dlls_render_v2 *table = plugin_.interface<dlls_render_v2>(DLLS_RENDER_V2_ID);
    ASSERT_NE(table, nullptr);
    std::vector<float> e;
    dlls_image_view v;
    const dlls_render_request r = request(DLLS_QUALITY_DRAFT, e, v);
    auto call = [&](const dlls_light_set *set) {
        return table->render(instance_.get(), scene_.get(), set, &r, nullptr);
    };
    auto message = [&] { return instance_.lastError(); };
    dlls::LightSet set;
    set.add(a_, nullptr, {1, 1, 1}, "key");
    set.add(b_, nullptr, {1, 1, 1}, "key");
    dlls_light_set c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(message().find("lights[1]: the name \"key\""), std::string::npos) << message();

    set.name(1) = "fill";
    set[1].color[1] = NAN;
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(message().find("lights[1]: color[1]"), std::string::npos) << message();
    set[1].color[1] = 1;

    set[0].params.alpha_s = 0;
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(message().find("lights[0]: alpha_s"), std::string::npos) << message();
    set[0].params.alpha_s = 0.7;

    set[1].struct_size = sizeof(dlls_set_light) + 8;  // differs from lights[0]'s
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_STRUCT_SIZE);
    EXPECT_NE(message().find("lights[1]"), std::string::npos) << message();
    set[1].struct_size = sizeof(dlls_set_light);

    // An embedded params' struct_size is its frozen size: a larger one would name the bytes
    // after it (the plugin had read past its own copy of the set light).
    set[1].params.struct_size = sizeof(dlls_light_params) + 64;
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_STRUCT_SIZE);
    EXPECT_NE(message().find("lights[1]"), std::string::npos) << message();
    EXPECT_NE(message().find("embedded by value"), std::string::npos) << message();
    set[1].params.struct_size = sizeof(dlls_light_params);

    set[1].reserved = 1;
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_INVALID_ARGUMENT);
    set[1].reserved = 0;

    set.ambient = {0.2, 1.5, 0.2};
    c = set.view();
    EXPECT_EQ(call(&c), DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(message().find("ambient[1]"), std::string::npos) << message();
    set.ambient = {0.2, 0.2, 0.2};

    dlls::LightSet many;
    for (int k = 0; k <= DLLS_MAX_LIGHTS; ++k) many.add(a_);
    c = many.view();
    EXPECT_EQ(call(&c), DLLS_ERR_LIMIT);

    c = set.view();
    c.lights = nullptr;
    EXPECT_EQ(call(&c), DLLS_ERR_NULL_POINTER);
    EXPECT_EQ(call(nullptr), DLLS_ERR_NULL_POINTER);

    c = set.view();
    EXPECT_EQ(call(&c), DLLS_OK);  // and the set is fine again
}

// Runs passes until the set converges; returns the work they did, summed.
dlls_work_counters converge(const dlls::Accumulator &acc, const dlls::Scene &scene,
                            const dlls::LightSet &set, const dlls_render_request &r) {
    dlls_work_counters sum{};
    for (int pass = 0; pass < 2000; ++pass) {
        const dlls_render_stats s = acc.renderPass(scene, set, r);
        sum.hard_passes += s.work.hard_passes;
        sum.gel_filterings += s.work.gel_filterings;
        sum.shadow_sweeps += s.work.shadow_sweeps;
        sum.penumbra_samples += s.work.penumbra_samples;
        if (s.converged) return sum;
    }
    ADD_FAILURE() << "no convergence";
    return sum;
}

TEST_F(LightSetAbi, AGestureOnOneLightReRendersOnlyThatLight) {
    std::vector<float> e;
    dlls_image_view v;
    const dlls_render_request r = request(DLLS_QUALITY_FINAL, e, v);
    dlls_light_params moved = b_;
    moved.shadow_dir[1] = 0.6;

    // Yardstick: the work of b's gesture in an accumulator that holds b alone.
    const dlls::Accumulator single(instance_);
    dlls::LightSet onlyB;
    onlyB.add(b_, nullptr, {1, 1, 1}, "b");
    converge(single, scene_, onlyB, r);
    onlyB[0].params = moved;
    const dlls_work_counters expected = converge(single, scene_, onlyB, r);
    ASSERT_GT(expected.hard_passes, 0u);
    ASSERT_GT(expected.penumbra_samples, 0u);

    const dlls::Accumulator acc(instance_);
    dlls::LightSet set;
    set.add(a_, nullptr, {1, 0.5, 0.2}, "a");
    set.add(b_, nullptr, {0.2, 0.5, 1}, "b");
    const dlls_work_counters first = converge(acc, scene_, set, r);
    EXPECT_GT(first.hard_passes, expected.hard_passes);  // both lights' passes
    set[1].params = moved;
    const dlls_work_counters gesture = converge(acc, scene_, set, r);
    EXPECT_EQ(gesture.hard_passes, expected.hard_passes);
    EXPECT_EQ(gesture.gel_filterings, expected.gel_filterings);
    EXPECT_EQ(gesture.shadow_sweeps, expected.shadow_sweeps);
    EXPECT_EQ(gesture.penumbra_samples, expected.penumbra_samples);

    // Named lights are matched by name: reordering them re-renders neither; the image is the
    // same sum (the same lights, added in the new order).
    std::vector<float> before = e;
    dlls::LightSet swapped;
    swapped.add(moved, nullptr, {0.2, 0.5, 1}, "b");
    swapped.add(a_, nullptr, {1, 0.5, 0.2}, "a");
    const dlls_render_stats s = acc.renderPass(scene_, swapped, r);
    EXPECT_TRUE(s.converged);
    EXPECT_EQ(s.work.hard_passes, 0u);
    EXPECT_EQ(s.work.gel_filterings, 0u);
    EXPECT_EQ(s.work.penumbra_samples, 0u);
    for (size_t p = 0; p < e.size(); p += 97) EXPECT_NEAR(e[p], before[p], 1e-5f * (1 + before[p]));
}

TEST_F(LightSetAbi, AfterAGestureTheConvergedImageIsAFreshAccumulatorsBitForBit) {
    // While the moved light refines, the resting lights' sum is kept (not re-rendered); once it
    // converges the image is summed in the lights' order again: with three lights the order
    // changes the bits, so this fails if the kept sum is what converges.
    std::vector<float> e;
    dlls_image_view v;
    const dlls_render_request r = request(DLLS_QUALITY_FINAL, e, v);
    dlls_light_params c = a_;
    c.shadow_dir[0] = 0.2;
    c.shadow_dir[1] = -1;
    c.texture_rect = {20, 10, 150, 120};
    dlls::LightSet set;
    set.add(a_, nullptr, {1, 0.5, 0.2}, "a");
    set.add(b_, nullptr, {0.2, 0.5, 1}, "b");
    set.add(c, nullptr, {0.3, 0.9, 0.4}, "c");
    const dlls::Accumulator acc(instance_);
    converge(acc, scene_, set, r);
    set[0].params.shadow_dir[1] = 0.8;  // a gesture on the first light
    const dlls_work_counters gesture = converge(acc, scene_, set, r);
    EXPECT_GT(gesture.hard_passes, 0u);
    const std::vector<float> after = e;
    const dlls::Accumulator fresh(instance_);
    converge(fresh, scene_, set, r);
    EXPECT_EQ(0, std::memcmp(after.data(), e.data(), e.size() * 4));
}

}  // namespace
