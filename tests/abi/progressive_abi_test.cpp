// Through the ABI: work counters (what a render did, never how long it took), accumulators
// and progressive refinement, gestures that invalidate only what they change.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 200 150'>"
    "<rect width='200' height='150' fill='#d0c8b0'/>"
    "<rect id='card' x='20' y='20' width='24' height='30' fill='#405070' data-height='12'/>"
    "</svg>";
const std::string kFlatScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 200 150'>"
    "<rect width='200' height='150' fill='#d0c8b0'/><circle cx='90' cy='70' r='20' fill='#a03020'/>"
    "</svg>";

class ProgressiveAbi : public ::testing::Test {
  protected:
    ProgressiveAbi()
        : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_), light_(instance_), api_(instance_) {
        scene_ = api_.loadScene(kScene.data(), kScene.size());
        params_ = light_.defaults();
        params_.texture_rect = {0, 0, 200, 150};
        params_.shadow_dir[0] = 1;
        params_.shadow_dir[1] = 0.5;
        params_.alpha_s = 0.7;
        params_.blur_a = 3;
        params_.blur_b = 2;
    }

    dlls_render_request request(uint32_t quality, std::vector<float> &out, dlls_image_view &view,
                                std::vector<uint8_t> *composite = nullptr,
                                dlls_image_view *compositeView = nullptr) const {
        out.assign(size_t(w_) * h_ * 3, -1.0f);
        view = {out.data(), int64_t(w_) * 12, w_, h_, DLLS_PIXEL_RGB_F32, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = quality;
        r.scale = scale_;
        r.window = {0, 0, w_, h_};
        r.seed = 3;
        r.irradiance = &view;
        if (composite) {
            composite->assign(size_t(w_) * h_ * 4, 0);
            *compositeView = {composite->data(), int64_t(w_) * 4, w_, h_, DLLS_PIXEL_RGBA8_SRGB, 0};
            r.composite = compositeView;
        }
        return r;
    }

    int w_ = 400, h_ = 300;  // the canvas at scale_ output pixels per unit
    double scale_ = 2;
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    dlls::RenderApi api_;
    dlls::Scene scene_;
    dlls_light_params params_{};
};

TEST_F(ProgressiveAbi, NoShadowWorkWithoutRaisedObjects) {
    const dlls::Scene flat = api_.loadScene(kFlatScene.data(), kFlatScene.size());
    std::vector<float> out;
    dlls_image_view view;
    for (uint32_t q : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        const dlls_render_stats s = api_.render(flat, params_, nullptr, request(q, out, view));
        EXPECT_EQ(s.work.hard_passes, 0u);
        EXPECT_EQ(s.work.shadow_sweeps, 0u);
        EXPECT_EQ(s.work.shadow_rays, 0u);
        EXPECT_EQ(s.work.shadow_tiles, 0u);
        EXPECT_EQ(s.work.penumbra_pixels, 0u);
        EXPECT_EQ(s.work.rasterizations, 0u);  // nothing raised: no masks
        EXPECT_GT(s.work.tiles_shaded, 0u);
    }
}

TEST_F(ProgressiveAbi, ShadowWorkOnlyInsideTheShadowSweep) {
    std::vector<float> out;
    dlls_image_view view;
    const dlls_render_stats s =
        api_.render(scene_, params_, nullptr, request(DLLS_QUALITY_FINAL, out, view));
    // One small object in a corner: its sweep covers a small part of the canvas.
    EXPECT_GT(s.work.shadow_tiles, 0u);
    EXPECT_LT(s.work.shadow_tiles * 6, s.work.tiles_shaded);
    EXPECT_GT(s.work.hard_passes, 0u);
    EXPECT_GT(s.work.shadow_sweeps, 0u);
    // Per-pixel samples only in the penumbra, the level's count each.
    EXPECT_GT(s.work.penumbra_pixels, 0u);
    EXPECT_LT(s.work.penumbra_pixels * 20, uint64_t(w_) * h_);
    EXPECT_EQ(s.work.penumbra_samples, s.work.penumbra_pixels * 64);
    EXPECT_EQ(s.samples, 64u);
}

TEST_F(ProgressiveAbi, NothingOutsideTheFootprintAndNoBlurWorkWithoutBlur) {
    std::vector<float> out;
    dlls_image_view view;
    dlls_light_params p = params_;
    p.texture_rect = {120, 90, 60, 40};  // the lower right corner only
    p.blur_a = p.blur_b = 0;
    dlls_render_stats s = api_.render(scene_, p, nullptr, request(DLLS_QUALITY_PREVIEW, out, view));
    EXPECT_GT(s.work.tiles_skipped, s.work.tiles_shaded);
    EXPECT_EQ(s.work.gel_filterings, 1u);
    EXPECT_EQ(s.work.blur_filterings, 0u);
    EXPECT_EQ(out[0], 0.0f);                             // outside: exactly dark
    EXPECT_GT(out[(size_t(220) * w_ + 300) * 3], 0.5f);  // inside: lit
    p.blur_a = 2;
    s = api_.render(scene_, p, nullptr, request(DLLS_QUALITY_PREVIEW, out, view));
    EXPECT_EQ(s.work.blur_filterings, 1u);
}

TEST_F(ProgressiveAbi, GesturesInvalidateOnlyWhatTheyChange) {
    dlls::Accumulator acc(instance_);
    std::vector<float> out;
    std::vector<uint8_t> rgba;
    dlls_image_view view, compositeView;
    const dlls_render_request r = request(DLLS_QUALITY_PREVIEW, out, view, &rgba, &compositeView);
    dlls_render_stats s = acc.renderPass(scene_, params_, nullptr, r);
    EXPECT_GT(s.work.rasterizations, 0u);  // masks and art layers, once
    EXPECT_EQ(s.work.gel_filterings, 1u);

    // Shadow handle: new shadows, no SVG rasterized, no gel filtered.
    dlls_light_params p = params_;
    p.shadow_dir[1] = 0.8;
    p.alpha_s = 0.6;
    s = acc.renderPass(scene_, p, nullptr, r);
    EXPECT_EQ(s.work.rasterizations, 0u);
    EXPECT_EQ(s.work.gel_filterings, 0u);
    EXPECT_GT(s.work.hard_passes, 0u);

    // Blur: the gel is re-filtered, still no SVG.
    p.blur_a = 5;
    s = acc.renderPass(scene_, p, nullptr, r);
    EXPECT_EQ(s.work.rasterizations, 0u);
    EXPECT_EQ(s.work.gel_filterings, 1u);
    EXPECT_EQ(s.work.blur_filterings, 1u);

    // Texture rect under a distant emitter: shadows are kept, the gel term is redone.
    p.texture_rect = {10, 5, 180, 140};
    s = acc.renderPass(scene_, p, nullptr, r);
    EXPECT_EQ(s.work.hard_passes, 0u);
    EXPECT_EQ(s.work.shadow_sweeps, 0u);
    EXPECT_EQ(s.work.gel_filterings, 1u);

    // The same light again: nothing at all.
    s = acc.renderPass(scene_, p, nullptr, r);
    EXPECT_EQ(s.work.hard_passes, 0u);
    EXPECT_EQ(s.work.gel_filterings, 0u);
    EXPECT_EQ(s.work.rasterizations, 0u);
}

TEST_F(ProgressiveAbi, PassesRefineMonotonicallyAndConverge) {
    // A wide blur at twice the usual resolution: penumbrae large enough to take several passes
    // however fast the machine.
    params_.blur_a = 10;
    params_.blur_b = 6;
    w_ = 800;
    h_ = 600;
    scale_ = 4;
    std::vector<float> reference, out;
    dlls_image_view refView, view;
    dlls_render_request rr = request(DLLS_QUALITY_REFERENCE, reference, refView);
    rr.samples = 1024;
    api_.render(scene_, params_, nullptr, rr);

    dlls::Accumulator acc(instance_);
    const dlls_render_request r = request(DLLS_QUALITY_REFERENCE, out, view);
    double previous = 1e9;
    dlls_render_stats s{};
    uint32_t pass = 0;
    // Each pass does at least one unit of a fixed sequence: convergence is a matter of
    // passes, not of time, so a slow machine (or a sanitizer build) only needs more of them.
    while (!s.converged && pass < 100000) {
        s = acc.renderPass(scene_, params_, nullptr, r);
        EXPECT_EQ(s.pass, ++pass);
        double err = 0, sum = 0;
        for (size_t i = 0; i < out.size(); ++i) {
            ASSERT_GE(out[i], 0.0f);  // every pass writes the whole window
            err += (out[i] - reference[i]) * double(out[i] - reference[i]);
            sum += reference[i] * double(reference[i]);
        }
        const double e = std::sqrt(err / sum);
        EXPECT_LE(e, previous * 1.02 + 1e-5) << "pass " << pass;
        previous = std::min(previous, e);
    }
    EXPECT_TRUE(s.converged);
    EXPECT_GT(pass, 3u);
    EXPECT_LT(previous, 0.005);
    EXPECT_GT(s.penumbra_samples, 64u);
    EXPECT_GE(s.hard_passes, 16u);  // the classification passes
}

TEST_F(ProgressiveAbi, BadHandlesAndOldStats) {
    const auto &table = plugin_.require<dlls_progressive_v1>(DLLS_PROGRESSIVE_ID);
    std::vector<float> out;
    dlls_image_view view;
    const dlls_render_request r = request(DLLS_QUALITY_PREVIEW, out, view);
    EXPECT_EQ(
        table.render_pass(instance_.get(), nullptr, scene_.get(), &params_, nullptr, &r, nullptr),
        DLLS_ERR_INVALID_HANDLE);
    dlls_accumulator acc = nullptr;
    ASSERT_EQ(table.accumulator_create(instance_.get(), &acc), DLLS_OK);
    table.accumulator_destroy(acc);
    EXPECT_EQ(table.render_pass(instance_.get(), acc, scene_.get(), &params_, nullptr, &r, nullptr),
              DLLS_ERR_INVALID_HANDLE);
    table.accumulator_destroy(nullptr);  // ignored
    EXPECT_EQ(table.accumulator_create(instance_.get(), nullptr), DLLS_ERR_NULL_POINTER);

    // A host built against 1.0 passes the 1.0 stats layout: accepted, prefix written.
    struct StatsV10 {
        uint32_t struct_size, samples;
        uint64_t pixels;
        double gel_height;
        uint64_t canary;
    } old{};
    old.struct_size = 24;
    old.canary = 0x5a5a5a5a5a5a5a5aull;
    const auto &render = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
    ASSERT_EQ(render.render(instance_.get(), scene_.get(), &params_, nullptr, &r,
                            reinterpret_cast<dlls_render_stats *>(&old)),
              DLLS_OK);
    EXPECT_EQ(old.pixels, uint64_t(w_) * h_);
    EXPECT_EQ(old.canary, 0x5a5a5a5a5a5a5a5aull);
}

}  // namespace
