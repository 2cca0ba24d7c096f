// Through the ABI: per-light masks. An object casts shadows only for the lights its data-casts
// names and its area (or a flat element's: a region) receives only the lights its
// data-receives names; a light's
// no_shadow_ids and no_light_ids add exclusions. Yardstick: an overhead sun on a white canvas,
// where every value is 0 or 1 exactly (shadowed or not, lit or not).
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include "irradiance_request.h"

#include <string>
#include <thread>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 60'>"
    "<rect width='100' height='60' fill='#fff'/>"
    "<rect id='ghost' x='10' y='10' width='15' height='15' data-height='5' data-casts='none'/>"
    "<rect id='keyonly' x='40' y='10' width='15' height='15' data-height='5' data-casts='key'/>"
    "<rect id='plain' x='70' y='10' width='15' height='15' data-height='5'/>"
    "<rect id='panel' x='10' y='35' width='15' height='15' data-height='5' data-casts='none'"
    " data-receives='fill'/>"
    "<rect id='spot' x='40' y='35' width='15' height='15' data-height='5' data-casts='none'/>"
    "<g transform='translate(70 35)'><rect width='15' height='15' fill='#eee'"
    " data-receives='key'/></g>"
    "</svg>";

class LightMasks : public dlls_test::SunOverScene {
  protected:
    LightMasks() : SunOverScene(kScene, 8) {}
};

// Channel 0 carries "key" (red), channel 2 "fill" (blue).
float red(const std::vector<float> &e, int i, int j) {
    return e[(size_t(j) * 100 + i) * 3];
}
float blue(const std::vector<float> &e, int i, int j) {
    return e[(size_t(j) * 100 + i) * 3 + 2];
}

// Four threads render one scene with coloured glass under 300 distinct no_shadow_ids sets,
// more than the scene keeps (256): each image is the one rendered alone for its set. (The
// scene's channel sets had been keyed by their source's address: after the subset cache was
// cleared, a freed subset's address, reused, handed out another subset's channels, up to 1.0
// off.)
TEST(LightMasksThreads, ManyExclusionSetsFromFourThreadsEachRenderTheirOwn) {
    std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
        "<rect width='40' height='30' fill='#fff'/>"
        "<rect id='glass' x='3' y='3' width='30' height='20' fill='#f94' "
        "fill-opacity='0.5' data-height='9' data-transmittance='#ff9040'/>";
    constexpr int kObjects = 9;
    for (int k = 0; k < kObjects; ++k)
        svg += "<rect id='o" + std::to_string(k) + "' x='" + std::to_string(2 + 4 * k) +
               "' y='12' width='3' height='3' data-height='4'/>";
    svg += "</svg>";
    const dlls::Plugin plugin(DLLS_PLUGIN_PATH);
    const dlls::Instance instance(plugin);
    const dlls::RenderApi api(instance);
    const dlls::Scene scene = api.loadScene(svg.data(), svg.size());
    dlls_light_params params = dlls::LightApi(instance).defaults();
    params.texture_rect = {0, 0, 40, 30};
    params.shadow_dir[0] = 1;
    params.shadow_dir[1] = 0.5;
    params.alpha_s = 0.7;
    const char *const names[kObjects] = {"o0", "o1", "o2", "o3", "o4", "o5", "o6", "o7", "o8"};
    constexpr int kSets = 300;
    auto renderSet = [&](int set, const dlls::Instance &inst, const dlls::RenderApi &with) {
        std::vector<const char *> ids;
        for (int k = 0; k < kObjects; ++k)
            if ((set + 1) >> k & 1) ids.push_back(names[k]);
        dlls::LightSet lights;
        dlls_set_light &l = lights.add(params, nullptr, {1, 1, 1}, "key");
        l.no_shadow_ids = ids.data();
        l.no_shadow_count = uint32_t(ids.size());
        std::vector<float> out;
        dlls_image_view view;
        (void)inst;
        with.render(scene, lights,
                    dlls_test::irradianceRequest(out, view, 40, 30, DLLS_QUALITY_DRAFT));
        return out;
    };
    std::vector<std::vector<float>> alone(kSets);
    for (int set = 0; set < kSets; ++set) alone[size_t(set)] = renderSet(set, instance, api);
    std::vector<int> wrong(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            const dlls::Instance mine(plugin);  // (an instance per thread: its error slot)
            const dlls::RenderApi with(mine);
            for (int pass = 0; pass < 2; ++pass)
                for (int set = t; set < kSets; set += 4)
                    wrong[size_t(t)] += renderSet(set, mine, with) != alone[size_t(set)];
        });
    for (std::thread &t : threads) t.join();
    for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[size_t(t)], 0) << "thread " << t;
}

TEST_F(LightMasks, ObjectsCastAndReceiveOnlyForTheLightsTheyName) {
    dlls::LightSet set;
    set.add(params_, nullptr, {1, 0, 0}, "key");
    set.add(params_, nullptr, {0, 0, 1}, "fill");
    for (uint32_t q :
         {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL, DLLS_QUALITY_REFERENCE}) {
        const std::vector<float> e = render(q, set);
        EXPECT_EQ(red(e, 17, 17), 1.0f) << "ghost casts for no light, q " << q;
        EXPECT_EQ(blue(e, 17, 17), 1.0f);
        EXPECT_EQ(red(e, 47, 17), 0.0f) << "keyonly shadows the key, q " << q;
        EXPECT_EQ(blue(e, 47, 17), 1.0f) << "and not the fill, q " << q;
        EXPECT_EQ(red(e, 77, 17), 0.0f) << "plain shadows both, q " << q;
        EXPECT_EQ(blue(e, 77, 17), 0.0f);
        EXPECT_EQ(red(e, 17, 42), 0.0f) << "panel receives the fill only, q " << q;
        EXPECT_EQ(blue(e, 17, 42), 1.0f);
        EXPECT_EQ(red(e, 77, 42), 1.0f) << "a flat region receives the key, q " << q;
        EXPECT_EQ(blue(e, 77, 42), 0.0f) << "and not the fill, q " << q;
        EXPECT_EQ(red(e, 90, 50), 1.0f) << "open canvas, q " << q;
        EXPECT_EQ(blue(e, 90, 50), 1.0f);
    }
}

TEST_F(LightMasks, TheHostExcludesObjectsPerLight) {
    dlls::LightSet set;
    set.add(params_, nullptr, {1, 0, 0}, "key");
    set.add(params_, nullptr, {0, 0, 1}, "fill");
    const char *noShadow[] = {"plain"};
    const char *noLight[] = {"spot"};
    set[1].no_shadow_ids = noShadow;
    set[1].no_shadow_count = 1;
    set[0].no_light_ids = noLight;
    set[0].no_light_count = 1;
    const std::vector<float> e = render(DLLS_QUALITY_PREVIEW, set);
    EXPECT_EQ(red(e, 77, 17), 0.0f);   // plain still shadows the key
    EXPECT_EQ(blue(e, 77, 17), 1.0f);  // not the fill any more
    EXPECT_EQ(red(e, 47, 42), 0.0f);   // spot's area receives no key light
    EXPECT_EQ(blue(e, 47, 42), 1.0f);

    const dlls_render_v2 &table = plugin_.require<dlls_render_v2>(DLLS_RENDER_V2_ID);
    const char *unknown[] = {"nope"};
    set[1].no_shadow_ids = unknown;
    const dlls_light_set c = set.view();
    std::vector<float> out;
    dlls_image_view view;
    const dlls_render_request r = dlls_test::irradianceRequest(out, view, 100, 60, 0);
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &c, &r, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("lights[1]: no_shadow_ids[0]: no raised object has the "
                                         "id \"nope\""),
              std::string::npos)
        << instance_.lastError();
    // A host's bytes quoted in a message come back valid UTF-8, with no control character (a
    // terminal escape, a forged line), and a small buffer ends on a character's boundary.
    const char *hostile[] = {"\xff\x1b[2J\nforged: \xe2\x82\xac"};
    set[1].no_shadow_ids = hostile;
    const dlls_light_set h = set.view();
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &h, &r, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    const std::string message = instance_.lastError();
    EXPECT_NE(message.find("\"\\xff\\x1b[2J\\x0aforged: \xe2\x82\xac\""), std::string::npos)
        << message;
    for (unsigned char byte : message) EXPECT_TRUE(byte >= 0x20 && byte != 0x7f) << message;
    const auto &core = plugin_.require<dlls_core_v1>(DLLS_CORE_ID);
    const size_t euro = message.find("\xe2\x82\xac");
    std::vector<char> small(euro + 2);  // room for the euro sign's first byte only
    core.last_error(instance_.get(), small.data(), small.size());
    EXPECT_EQ(std::string(small.data()), message.substr(0, euro));
}

TEST_F(LightMasks, AConvergedAccumulatorBuildsNothingMore) {
    dlls::LightSet set;
    params_.alpha_s = 0.8;
    set.add(params_, nullptr, {1, 0, 0}, "key");
    set.add(params_, nullptr, {0, 0, 1}, "fill");
    std::vector<float> out;
    dlls_image_view view;
    const dlls_render_request r =
        dlls_test::irradianceRequest(out, view, 100, 60, DLLS_QUALITY_FINAL);
    const dlls::Accumulator acc(instance_);
    const dlls_render_stats s = dlls_test::passAfterConvergence(acc, scene_, set, r);
    EXPECT_EQ(s.work.hard_passes, 0u);
    EXPECT_EQ(s.work.penumbra_samples, 0u);
    EXPECT_EQ(s.work.rasterizations, 0u);
}

TEST_F(LightMasks, ALitTopReceivesOnlyItsLights) {
    // A white raised panel that receives the fill only: lit at its own top, it is blue.
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
        "<rect width='40' height='30' fill='#fff'/>"
        "<rect id='panel' x='10' y='10' width='20' height='10' fill='#fff' data-height='4'"
        " data-receives='fill'/></svg>";
    const dlls::Scene scene = api_.loadScene(svg.data(), svg.size());
    dlls::LightSet set;
    dlls_light_params p = params_;
    p.texture_rect = {0, 0, 40, 30};
    set.add(p, nullptr, {1, 0, 0}, "key");
    set.add(p, nullptr, {0, 0, 1}, "fill");
    set.ambient = {0, 0, 0};
    const std::vector<float> lit =
        dlls_test::litArt(api_, scene, set, 40, 30, DLLS_QUALITY_PREVIEW);
    const float *top = &lit[(size_t(15) * 40 + 20) * 4];
    EXPECT_NEAR(top[0], 0.0f, 1e-4);
    EXPECT_NEAR(top[2], 1.0f, 1e-3);
    const float *canvas = &lit[(size_t(25) * 40 + 35) * 4];  // the open canvas: both
    EXPECT_NEAR(canvas[0], 1.0f, 1e-3);
    EXPECT_NEAR(canvas[2], 1.0f, 1e-3);
}

TEST_F(LightMasks, RegionsMaskedFromDifferentLightsKeepTheirOwnCoverage) {
    // Two flat regions and no object masks: the lights differ only in the regions they skip,
    // so a coverage kept by the scene for one light must not serve the other.
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 20'>"
        "<rect width='40' height='20' fill='#fff'/>"
        "<rect x='0' y='0' width='20' height='20' fill='#eee' data-receives='fill'/>"
        "<rect x='20' y='0' width='20' height='20' fill='#eee' data-receives='key'/></svg>";
    const dlls::Scene scene = api_.loadScene(svg.data(), svg.size());
    dlls::LightSet set;
    dlls_light_params p = params_;
    p.texture_rect = {0, 0, 40, 20};
    set.add(p, nullptr, {1, 0, 0}, "key");
    set.add(p, nullptr, {0, 0, 1}, "fill");
    for (uint32_t q : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        std::vector<float> e;
        dlls_image_view view;
        api_.render(scene, set, dlls_test::irradianceRequest(e, view, 40, 20, q));
        const auto at = [&](int i, int c) { return e[(size_t(10) * 40 + i) * 3 + c]; };
        EXPECT_EQ(at(10, 0), 0.0f) << "the left region receives no key, q " << q;
        EXPECT_EQ(at(10, 2), 1.0f) << "the left region receives the fill, q " << q;
        EXPECT_EQ(at(30, 0), 1.0f) << "the right region receives the key, q " << q;
        EXPECT_EQ(at(30, 2), 0.0f) << "the right region receives no fill, q " << q;
    }
}

}  // namespace
