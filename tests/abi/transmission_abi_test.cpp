// Through the ABI: objects of coloured glass (data-transmittance). Yardstick: the product of
// the objects' transmittances, decoded here from their sRGB colours by the IEC 61966-2-1
// formula, under an overhead sun (every ray vertical: a pixel behind an object sees it whole).
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include "irradiance_request.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 60'>"
    "<rect width='100' height='60' fill='#fff'/>"
    "<rect id='amber' x='20' y='20' width='20' height='20' fill='#ff9040' fill-opacity='0.6'"
    " data-height='10' data-transmittance='#ff9040'/>"
    "<rect id='blue' x='30' y='20' width='20' height='20' fill='#80c0ff' data-height='5'"
    " data-elevation='2' data-transmittance='#8cf'/>"
    "<rect id='grey' x='60' y='20' width='20' height='20' fill='#000' opacity='0.25'"
    " data-height='8'/>"
    "<rect id='white' x='85' y='2' width='12' height='12' fill='#fff' data-height='3'/>"
    "</svg>";

double linear(int byte) {
    const double v = byte / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

class Transmission : public dlls_test::SunOverScene {
  protected:
    Transmission() : SunOverScene(kScene, 16) {}
};

TEST_F(Transmission, LightThroughColouredGlassIsTintedAndOverlapsMultiply) {
    const double amber[3] = {linear(0xff), linear(0x90), linear(0x40)};
    const double blue[3] = {linear(0x88), linear(0xcc), linear(0xff)};
    dlls::LightSet set;
    set.add(params_);
    for (uint32_t q :
         {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL, DLLS_QUALITY_REFERENCE}) {
        const std::vector<float> e = render(q, set);
        auto at = [&](int i, int j, int c) { return double(e[(size_t(j) * 100 + i) * 3 + c]); };
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(at(25, 30, c), amber[c], 1e-5) << "amber, q " << q << " c " << c;
            EXPECT_NEAR(at(45, 30, c), blue[c], 1e-5) << "blue, q " << q;
            EXPECT_NEAR(at(35, 30, c), amber[c] * blue[c], 1e-5) << "both, q " << q;
            EXPECT_NEAR(at(70, 30, c), 0.75, 1e-5) << "grey keeps 1 - opacity, q " << q;
            EXPECT_NEAR(at(90, 50, c), 1.0, 1e-5) << "open canvas, q " << q;
        }
    }
    // A light's colour multiplies the tint; a second light adds its own.
    dlls::LightSet two;
    two.add(params_, nullptr, {0.5, 1, 1}, "a");
    two.add(params_, nullptr, {0.25, 0.25, 0.25}, "b");
    const std::vector<float> e = render(DLLS_QUALITY_PREVIEW, two);
    EXPECT_NEAR(e[(size_t(30) * 100 + 25) * 3], 0.75 * amber[0], 1e-5);
    EXPECT_NEAR(e[(size_t(30) * 100 + 35) * 3 + 2], 1.25 * amber[2] * blue[2], 1e-5);
}

TEST_F(Transmission, ABadColourIsAParseErrorNamingTheObject) {
    const dlls_scene_v1 &scenes = plugin_.require<dlls_scene_v1>(DLLS_SCENE_ID);
    for (const char *bad : {"orange", "#12345", "#gg0000", "", "#ff904"}) {
        const std::string svg =
            std::string(
                "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 9 9'><rect id='g' "
                "width='4' height='4' data-height='2' data-transmittance='") +
            bad + "'/></svg>";
        dlls_scene_desc desc{};
        desc.struct_size = sizeof desc;
        desc.svg_data = reinterpret_cast<const uint8_t *>(svg.data());
        desc.svg_size = svg.size();
        dlls_scene scene = nullptr;
        EXPECT_EQ(scenes.create(instance_.get(), &desc, &scene), DLLS_ERR_PARSE) << bad;
        EXPECT_EQ(scene, nullptr);
        EXPECT_NE(instance_.lastError().find("data-transmittance of"), std::string::npos)
            << instance_.lastError();
    }
}

TEST_F(Transmission, AProgressiveGestureKeepsTheChannelsCached) {
    // Three renders per light, each with its channel's objects; the objects' sets are kept
    // by the scene, so a pass that changes nothing builds nothing.
    dlls::LightSet set;
    params_.alpha_s = 0.7;
    params_.blur_a = 2;
    params_.blur_b = 1;
    set.add(params_, nullptr, {1, 1, 1}, "key");
    std::vector<float> out;
    dlls_image_view view;
    const dlls_render_request r =
        dlls_test::irradianceRequest(out, view, 100, 60, DLLS_QUALITY_FINAL);
    const dlls::Accumulator acc(instance_);
    const dlls_render_stats s = dlls_test::passAfterConvergence(acc, scene_, set, r);
    EXPECT_EQ(s.work.hard_passes, 0u);
    EXPECT_EQ(s.work.gel_filterings, 0u);
    EXPECT_EQ(s.work.penumbra_samples, 0u);
}

// A tinted scene renders each light once, its hard-shadow passes per channel: the gel
// filter, geometry and E0 are the light's, filtered once per light at every level.
TEST_F(Transmission, TheChannelsOfALightFilterItsGelOnce) {
    dlls::LightSet set;
    params_.alpha_s = 0.7;
    params_.blur_a = 2;
    params_.blur_b = 1;
    set.add(params_, nullptr, {1, 1, 1}, "key");
    dlls_light_params fill = params_;
    fill.shadow_dir[0] = -1;
    set.add(fill, nullptr, {0.3, 0.5, 1}, "fill");
    for (uint32_t q : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        std::vector<float> out;
        dlls_image_view view;
        const dlls_render_stats s =
            api_.render(scene_, set, dlls_test::irradianceRequest(out, view, 100, 60, q));
        EXPECT_EQ(s.work.gel_filterings, 2u) << "q " << q;
        EXPECT_EQ(s.work.blur_filterings, 2u) << "q " << q;
        EXPECT_GT(s.work.hard_passes, 0u);
        // Final: sixteen passes per channel and light.
        if (q == DLLS_QUALITY_FINAL) {
            EXPECT_EQ(s.work.hard_passes, 2u * 3 * 16);
        }
        // An accumulator's too: one filter per light at draft and preview (its pass is the
        // level); at final the first pass filters a first look and, as its time allows, the
        // full filter (three states per light would filter three times as often).
        const dlls::Accumulator acc(instance_);
        const dlls_render_stats first =
            acc.renderPass(scene_, set, dlls_test::irradianceRequest(out, view, 100, 60, q));
        if (q == DLLS_QUALITY_FINAL) {
            EXPECT_GE(first.work.gel_filterings, 2u);
            EXPECT_LE(first.work.gel_filterings, 4u);
        } else {
            EXPECT_EQ(first.work.gel_filterings, 2u) << "q " << q;
        }
    }
}

TEST_F(Transmission, LitArtTopsSumEachChannelOnce) {
    // With the art lit at its own tops, a white top in full light is white: each channel's
    // render adds its own channel only.
    dlls::LightSet set;
    set.add(params_);
    set.ambient = {0, 0, 0};
    const std::vector<float> lit =
        dlls_test::litArt(api_, scene_, set, 100, 60, DLLS_QUALITY_PREVIEW);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(lit[(size_t(8) * 100 + 91) * 4 + c], 1.0f, 1e-3) << c;
}

// A raised top under coloured glass, lit at its own top: the light reaching it is tinted by
// the pane above, and a pane that casts no shadow for this light does not shade it. The sun
// falls at tan(theta) = 2 along +x, so each pane's shadow on the top (4 to 5 units below it)
// lands 8 to 10 units to its right, beside where the pane itself is drawn.
TEST_F(Transmission, LitArtTopsUnderGlassAreTintedAndMasked) {
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 40 30'>"
        "<rect width='40' height='30' fill='#fff'/>"
        "<rect id='box' x='5' y='5' width='30' height='20' fill='#fff' data-height='4'/>"
        "<rect id='pane' x='8' y='8' width='10' height='8' fill='#ff9040' fill-opacity='0.3'"
        " data-height='1' data-elevation='8' data-transmittance='#ff9040'/>"
        "<rect id='ghost' x='8' y='19' width='10' height='4' fill='#000' fill-opacity='0.3'"
        " data-height='1' data-elevation='8' data-casts='none'/></svg>";
    const dlls::Scene scene = api_.loadScene(svg.data(), svg.size());
    const double amber[3] = {linear(0xff), linear(0x90), linear(0x40)};
    dlls::LightSet set;
    dlls_light_params p = params_;
    p.texture_rect = {0, 0, 40, 30};
    p.alpha_s = 1 / std::sqrt(5.0);
    p.shadow_dir[0] = 1;
    p.shadow_dir[1] = 0;
    p.gel_height = 40;
    set.add(p, nullptr, {1, 1, 1}, "sun");
    set.ambient = {0, 0, 0};
    for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        const std::vector<float> lit = dlls_test::litArt(api_, scene, set, 40, 30, q);
        const auto at = [&](int i, int j, int c) { return lit[(size_t(j) * 40 + i) * 4 + c]; };
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(at(30, 12, c), 1.0, 2e-3) << "the open top, q " << q;
            EXPECT_NEAR(at(22, 12, c), amber[c], 2e-3) << "the top under the pane, q " << q;
            EXPECT_NEAR(at(22, 21, c), 1.0, 2e-3) << "under a pane casting nothing, q " << q;
        }
    }
}

// A light that no tinted object shadows (the pane casts for "key" only) is rendered once, not
// per channel: its passes are those of the same light in the document with a grey pane, and
// its image is unchanged.
TEST_F(Transmission, ALightNoTintedObjectShadowsIsRenderedOnce) {
    const auto document = [](const char *pane) {
        return std::string(
                   "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 60'>"
                   "<rect width='100' height='60' fill='#fff'/>"
                   "<rect id='pane' x='20' y='20' width='20' height='20' fill='#f94'"
                   " data-height='10' data-casts='key' ") +
               pane +
               "/><rect id='post' x='60' y='20' width='10' height='10' data-height='6'/></svg>";
    };
    const std::string tinted = document("data-transmittance='#ff9040'"), grey = document("");
    const dlls::Scene tintedScene = api_.loadScene(tinted.data(), tinted.size());
    const dlls::Scene greyScene = api_.loadScene(grey.data(), grey.size());
    params_.alpha_s = 0.8;
    dlls::LightSet fill;
    fill.add(params_, nullptr, {0.3, 0.5, 1}, "fill");
    dlls::LightSet key;
    key.add(params_, nullptr, {1, 1, 1}, "key");
    for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        std::vector<float> a, b, c, d;
        dlls_image_view va, vb, vc, vd;
        const dlls_render_stats tintedFill =
            api_.render(tintedScene, fill, dlls_test::irradianceRequest(a, va, 100, 60, q));
        const dlls_render_stats greyFill =
            api_.render(greyScene, fill, dlls_test::irradianceRequest(b, vb, 100, 60, q));
        EXPECT_EQ(tintedFill.work.hard_passes, greyFill.work.hard_passes) << "q " << q;
        EXPECT_EQ(a, b) << "q " << q;
        // The key, which the pane does shadow, takes its hard-shadow passes per channel.
        const dlls_render_stats tintedKey =
            api_.render(tintedScene, key, dlls_test::irradianceRequest(c, vc, 100, 60, q));
        const dlls_render_stats greyKey =
            api_.render(greyScene, key, dlls_test::irradianceRequest(d, vd, 100, 60, q));
        EXPECT_EQ(tintedKey.work.hard_passes, 3 * greyKey.work.hard_passes) << "q " << q;
    }
}

// An accumulator keeps one state per light: a light named "a/1" is not light "a"'s channel 1
// (when tinted lights were split into a state per channel, their keys had been the same
// string). After the lights swap places, the converged image is a fresh accumulator's.
TEST_F(Transmission, ALightNamedLikeAnotherLightsChannelKeepsItsOwnState) {
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 60'>"
        "<rect width='100' height='60' fill='#fff'/>"
        "<rect id='pane' x='20' y='20' width='20' height='20' fill='#f94' data-height='10'"
        " data-casts='a' data-transmittance='#ff9040'/>"
        "<rect id='post' x='60' y='20' width='10' height='10' data-height='6'/></svg>";
    const dlls::Scene scene = api_.loadScene(svg.data(), svg.size());
    dlls_light_params key = params_, fill = params_;
    key.alpha_s = 0.8;
    key.blur_a = key.blur_b = 2;
    fill.alpha_s = 0.6;
    fill.shadow_dir[0] = -1;
    dlls::LightSet forward, swapped;
    forward.add(key, nullptr, {1, 1, 1}, "a");
    forward.add(fill, nullptr, {0.3, 0.5, 1}, "a/1");
    swapped.add(fill, nullptr, {0.3, 0.5, 1}, "a/1");
    swapped.add(key, nullptr, {1, 1, 1}, "a");
    std::vector<float> kept, fresh;
    dlls_image_view keptView, freshView;
    const dlls_render_request keptRequest =
        dlls_test::irradianceRequest(kept, keptView, 100, 60, DLLS_QUALITY_FINAL);
    const dlls_render_request freshRequest =
        dlls_test::irradianceRequest(fresh, freshView, 100, 60, DLLS_QUALITY_FINAL);
    const dlls::Accumulator reused(instance_), first(instance_);
    dlls_test::passAfterConvergence(reused, scene, forward, keptRequest);
    dlls_test::passAfterConvergence(reused, scene, swapped, keptRequest);
    dlls_test::passAfterConvergence(first, scene, swapped, freshRequest);
    EXPECT_EQ(kept, fresh);
}

// Many small panes of coloured glass under a soft lamp, the scene drawn with its glass tinted,
// or grey with one channel's transmittance: "#rrggbb" per pane, or "#rrrrrr" for channel 0.
std::string glassDocument(int channel) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> x(0, 60), y(0, 44), h(1, 5);
    std::uniform_int_distribution<int> byte(0, 255);
    std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 64 48'>"
        "<rect width='64' height='48' fill='#fff'/>";
    char pane[160];
    for (int k = 0; k < 150; ++k) {
        const double px = x(random), py = y(random), height = h(random);
        int rgb[3];
        for (int &c : rgb) c = byte(random);
        if (channel >= 0) rgb[0] = rgb[1] = rgb[2] = rgb[channel];
        std::snprintf(pane, sizeof pane,
                      "<rect x='%.2f' y='%.2f' width='3' height='3' data-height='%.2f'"
                      " data-transmittance='#%02x%02x%02x'/>",
                      px, py, height, rgb[0], rgb[1], rgb[2]);
        svg += pane;
    }
    return svg + "</svg>";
}

// A tinted light traces each sample's ray once for the three channels, and its penumbra
// pixels are sampled once for all three: each channel of the tinted scene is, at the
// reference (the same samples), the grey scene of that channel's transmittances bit for bit;
// final samples no pixel more than once (a light split into three channel renders sampled
// almost every pixel three times here) and stays within its error of the reference.
TEST(TintedLight, OneTraversalServesTheThreeChannels) {
    const dlls::Plugin plugin(DLLS_PLUGIN_PATH);
    const dlls::Instance instance(plugin);
    const dlls::RenderApi api(instance);
    dlls_light_params lamp = dlls::LightApi(instance).defaults();
    lamp.texture_rect = {0, 0, 64, 48};
    lamp.shadow_dir[0] = 1;
    lamp.shadow_dir[1] = 0.5;
    lamp.alpha_s = 0.7;
    lamp.blur_a = 2;
    lamp.blur_b = 1;
    lamp.alpha_e = 0.2;
    dlls::LightSet set;
    set.add(lamp);
    const std::string tintedSvg = glassDocument(-1);
    const dlls::Scene tinted = api.loadScene(tintedSvg.data(), tintedSvg.size());
    auto render = [&](const dlls::Scene &scene, uint32_t q, uint32_t samples,
                      dlls_render_stats *stats = nullptr) {
        std::vector<float> out;
        dlls_image_view view;
        const dlls_render_stats s =
            api.render(scene, set, dlls_test::irradianceRequest(out, view, 64, 48, q, samples));
        if (stats) *stats = s;
        return out;
    };
    const std::vector<float> reference = render(tinted, DLLS_QUALITY_REFERENCE, 256);
    for (int c = 0; c < 3; ++c) {
        const std::string greySvg = glassDocument(c);
        const dlls::Scene grey = api.loadScene(greySvg.data(), greySvg.size());
        const std::vector<float> one = render(grey, DLLS_QUALITY_REFERENCE, 256);
        size_t differ = 0;
        for (size_t k = size_t(c); k < one.size(); k += 3) differ += one[k] != reference[k];
        EXPECT_EQ(differ, 0u) << "channel " << c;
    }
    dlls_render_stats stats;
    const std::vector<float> final = render(tinted, DLLS_QUALITY_FINAL, 0, &stats);
    EXPECT_EQ(stats.work.hard_passes, 3u * 16);
    EXPECT_GT(stats.work.penumbra_pixels, 64u * 48 / 2);
    EXPECT_LE(stats.work.penumbra_pixels, 64u * 48);
    double squares = 0, sum = 0;
    for (size_t k = 0; k < final.size(); ++k) {
        squares += (final[k] - reference[k]) * (final[k] - reference[k]);
        sum += reference[k];
    }
    const double rms = std::sqrt(squares / double(final.size()));
    EXPECT_LT(rms / (sum / double(final.size())), 0.03);
}

}  // namespace
