// Rendering through the ABI: tile, thread and scale invariance, cancel, buffers, errors.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 160 120'>"
    "<rect width='160' height='120' fill='#d0c8b0'/>"
    "<rect id='card' x='40' y='30' width='30' height='40' fill='#405070' data-height='15'/>"
    "<circle id='float' cx='110' cy='70' r='14' fill='#a03020' data-height='5' data-elevation='10' "
    "opacity='0.6'/>"
    "</svg>";

class RenderAbi : public ::testing::Test {
  protected:
    RenderAbi()
        : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_), light_(instance_), api_(instance_) {
        scene_ = api_.loadScene(kScene.data(), kScene.size());
        params_ = light_.defaults();
        params_.texture_rect = {0, 0, 160, 120};
        params_.shadow_dir[0] = 1;
        params_.shadow_dir[1] = 0.4;
        params_.alpha_s = 0.7;
        params_.blur_a = 6;
        params_.blur_b = 2;
        params_.blur_angle_deg = 20;
        params_.alpha_e = 0.3;
    }

    // Renders window [x0,x1) x [y0,y1) of the grid at `scale` into rows of `stride` floats.
    void render(std::vector<float> &out, int stride, int x0, int y0, int x1, int y1, double scale,
                uint32_t threads, uint32_t samples = 16,
                uint32_t quality = DLLS_QUALITY_REFERENCE) {
        dlls_image_view view{&out[(size_t(y0) * stride + x0) * 3],
                             int64_t(stride) * 12,
                             x1 - x0,
                             y1 - y0,
                             DLLS_PIXEL_RGB_F32,
                             0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.scale = scale;
        r.window = {x0, y0, x1, y1};
        r.samples = samples;
        r.quality = quality;
        r.threads = threads;
        r.seed = 42;
        r.irradiance = &view;
        api_.render(scene_, params_, nullptr, r);
    }

    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    dlls::RenderApi api_;
    dlls::Scene scene_;
    dlls_light_params params_{};
};

TEST_F(RenderAbi, BitIdenticalWhateverTheTilingAndThreads) {
    const int w = 160, h = 120;
    std::vector<float> whole(size_t(w) * h * 3), tiled(whole.size()), serial(whole.size());
    render(whole, w, 0, 0, w, h, 1, 2);
    render(serial, w, 0, 0, w, h, 1, 1);
    // Odd, uneven windows.
    const int xs[] = {0, 37, 101, 160}, ys[] = {0, 13, 77, 120};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) render(tiled, w, xs[a], ys[b], xs[a + 1], ys[b + 1], 1, 3);
    EXPECT_EQ(std::memcmp(whole.data(), tiled.data(), whole.size() * 4), 0);
    EXPECT_EQ(std::memcmp(whole.data(), serial.data(), whole.size() * 4), 0);
    // And the image is not trivial: shadows and light.
    float lo = 1e9f, hi = 0;
    for (float v : whole) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    EXPECT_LT(lo, 0.1f);
    EXPECT_GT(hi, 0.9f);
}

TEST_F(RenderAbi, ScaleInvariance) {
    // A render at scale 2, box-downsampled, matches a render at scale 1.
    std::vector<float> one(160 * 120 * 3), two(320 * 240 * 3);
    render(one, 160, 0, 0, 160, 120, 1, 2, 64);
    render(two, 320, 0, 0, 320, 240, 2, 2, 16);
    double err = 0, ref = 0;
    for (int j = 0; j < 120; ++j) {
        for (int i = 0; i < 160; ++i) {
            for (int c = 0; c < 3; ++c) {
                double down = 0;
                for (int dj = 0; dj < 2; ++dj)
                    for (int di = 0; di < 2; ++di)
                        down += two[((2 * j + dj) * 320 + 2 * i + di) * 3 + c] / 4.0;
                const double v = one[(j * 160 + i) * 3 + c];
                err += (down - v) * (down - v);
                ref += v * v;
            }
        }
    }
    EXPECT_LT(std::sqrt(err / ref), 0.02);
}

TEST_F(RenderAbi, CancelAndProgress) {
    std::vector<float> out(160 * 120 * 3);
    dlls_image_view view{out.data(), 160 * 12, 160, 120, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.scale = 1;
    r.window = {0, 0, 160, 120};
    r.irradiance = &view;
    struct Counter {
        int calls = 0;
        double last = 0;
    } counter;
    r.quality = DLLS_QUALITY_REFERENCE;
    r.progress = [](void *user, double f) -> uint32_t {
        auto *c = static_cast<Counter *>(user);
        ++c->calls;
        c->last = f;
        return c->calls >= 3 ? 1u : 0u;  // cancel on the third report
    };
    r.progress_user = &counter;
    const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &r, nullptr),
              DLLS_ERR_CANCELLED);
    EXPECT_EQ(counter.calls, 3);
    EXPECT_LT(counter.last, 1.0);
}

// Progress never goes back, ends at 1, and the composite (the art and compositing, the last
// fifth) is reported in steps rather than as one jump from 0.8.
TEST_F(RenderAbi, ProgressRisesToOneWithoutTheCompositesJump) {
    std::vector<float> rgba(160 * 120 * 4);
    dlls_image_view composite{rgba.data(), 160 * 16, 160, 120, DLLS_PIXEL_RGBA_F32, 0};
    for (uint32_t level : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_FINAL}) {
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.scale = 1;
        r.quality = level;
        r.window = {0, 0, 160, 120};
        r.composite = &composite;
        std::vector<double> reports;
        r.progress = [](void *user, double f) -> uint32_t {
            static_cast<std::vector<double> *>(user)->push_back(f);
            return 0;
        };
        r.progress_user = &reports;
        const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
        ASSERT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &r, nullptr),
                  DLLS_OK);
        ASSERT_FALSE(reports.empty());
        EXPECT_EQ(reports.back(), 1.0);
        for (size_t k = 1; k < reports.size(); ++k) EXPECT_GE(reports[k], reports[k - 1]);
        EXPECT_NE(std::find_if(reports.begin(), reports.end(),
                               [](double f) { return f > 0.85 && f < 1; }),
                  reports.end())
            << "level " << level;
    }
}

// Any non-zero answer cancels, deterministically: at the last report (fraction 1), and at
// any report while other threads finish the remaining tiles (once lost in 40 runs).
TEST_F(RenderAbi, EveryNonZeroProgressAnswerCancelsAtEveryLevel) {
    std::vector<float> out(160 * 120 * 3);
    dlls_image_view view{out.data(), 160 * 12, 160, 120, DLLS_PIXEL_RGB_F32, 0};
    std::vector<float> rgba(160 * 120 * 4);
    dlls_image_view composite{rgba.data(), 160 * 16, 160, 120, DLLS_PIXEL_RGBA_F32, 0};
    struct Policy {
        int calls = 0, cancelAt = 0;  // cancel at this report (0: only at fraction 1)
    };
    auto answer = [](void *user, double f) -> uint32_t {
        auto *p = static_cast<Policy *>(user);
        ++p->calls;
        return (p->cancelAt == 0 ? f >= 1.0 : p->calls == p->cancelAt) ? 1u : 0u;
    };
    const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
    for (uint32_t quality :
         {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL, DLLS_QUALITY_REFERENCE})
        for (bool withComposite : {false, true})
            for (int cancelAt : {0, 1, 2, 5}) {
                for (int run = 0; run < (cancelAt == 2 ? 10 : 1); ++run) {
                    dlls_render_request r{};
                    r.struct_size = sizeof r;
                    r.quality = quality;
                    r.scale = 1;
                    r.window = {0, 0, 160, 120};
                    r.samples = quality == DLLS_QUALITY_REFERENCE ? 4 : 0;
                    r.threads = 3;
                    r.irradiance = &view;
                    r.composite = withComposite ? &composite : nullptr;
                    Policy policy;
                    policy.cancelAt = cancelAt;
                    r.progress = answer;
                    r.progress_user = &policy;
                    const dlls_result result =
                        table.render(instance_.get(), scene_.get(), &params_, nullptr, &r, nullptr);
                    // A render may report fewer times than cancelAt asks: then it completes.
                    if (cancelAt == 0 || policy.calls >= cancelAt)
                        EXPECT_EQ(result, DLLS_ERR_CANCELLED)
                            << "quality " << quality << " cancel at " << cancelAt << " of "
                            << policy.calls;
                    else
                        EXPECT_EQ(result, DLLS_OK);
                }
            }
}

TEST_F(RenderAbi, CompositeAndErrors) {
    const int w = 160, h = 120;
    std::vector<uint8_t> rgba(size_t(w) * h * 4);
    dlls_image_view view{rgba.data(), w * 4, w, h, DLLS_PIXEL_RGBA8_SRGB, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.scale = 1;
    r.window = {0, 0, w, h};
    r.quality = DLLS_QUALITY_FINAL;
    r.composite = &view;
    const dlls_render_stats stats = api_.render(scene_, params_, nullptr, r);
    EXPECT_EQ(stats.samples, 64u);                 // final, area emitter
    EXPECT_DOUBLE_EQ(stats.gel_height, 1.5 * 15);  // automatic: 1.5 x tallest top
    // The card is painted unlit over the lit backdrop: its colour is the art's own.
    const uint8_t *card = &rgba[(50 * w + 55) * 4];
    EXPECT_NEAR(card[0], 0x40, 1);
    EXPECT_NEAR(card[2], 0x70, 1);
    // Shadowed backdrop right of the card is darker than lit backdrop far left.
    EXPECT_LT(rgba[(50 * w + 80) * 4], rgba[(50 * w + 10) * 4]);

    // Lighting the art: the card is multiplied by the irradiance at its own top (lit, < 1 off
    // the texture centre, > ambient), so its colour changes; the backdrop does not.
    std::vector<uint8_t> litArt(rgba.size());
    dlls_image_view litView{litArt.data(), w * 4, w, h, DLLS_PIXEL_RGBA8_SRGB, 0};
    dlls_render_request art = r;
    art.composite = &litView;
    art.composite_mode = DLLS_COMPOSITE_LIGHT_ART;
    api_.render(scene_, params_, nullptr, art);
    EXPECT_NE(litArt[(50 * w + 55) * 4 + 2], card[2]);
    EXPECT_EQ(litArt[(100 * w + 10) * 4], rgba[(100 * w + 10) * 4]);
    // A fully shadowed top would keep only `ambient` of the art; a lit one more than that.
    EXPECT_GT(litArt[(50 * w + 55) * 4 + 2], 0x70 / 2);

    const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
    dlls_render_request bad = r;
    bad.window = {0, 0, 20000, 10};
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_LIMIT);
    bad = r;
    bad.scale = std::nan("");
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("scale"), std::string::npos);
    bad = r;
    bad.composite = nullptr;
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    dlls_image_view small{rgba.data(), w * 4, w - 1, h, DLLS_PIXEL_RGBA8_SRGB, 0};
    bad = r;
    bad.composite = &small;
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(table.render(instance_.get(), nullptr, &params_, nullptr, &r, nullptr),
              DLLS_ERR_INVALID_HANDLE);
    // A gel below the tallest object is an error naming it.
    dlls_light_params low = params_;
    low.gel_height = 10;
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &low, nullptr, &r, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("\"card\""), std::string::npos) << instance_.lastError();
}

// The light alone for a host that keeps the design as vectors (ABI 1.8): in float the linear
// light of a white design (1 on the lit canvas and on the card's unshadowed top, less in the
// card's shadow: the raised art is not darkened by the canvas's light); in sRGB bytes the
// factor an sRGB multiply of the design as drawn needs to give the lit design (light-art).
TEST_F(RenderAbi, ALightMapToMultiplyOverTheDesign) {
    const int w = 160, h = 120;
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.scale = 1;
    r.window = {0, 0, w, h};
    r.quality = DLLS_QUALITY_FINAL;
    auto render = [&](uint32_t mode, uint32_t format, void *pixels, int bytes) {
        dlls_image_view view{pixels, w * bytes, w, h, format, 0};
        dlls_render_request q = r;
        q.composite = &view;
        q.composite_mode = mode;
        api_.render(scene_, params_, nullptr, q);
    };
    std::vector<float> map(size_t(w) * h * 4);
    render(DLLS_COMPOSITE_LIGHT_MAP, DLLS_PIXEL_RGBA_F32, map.data(), 16);
    std::vector<float> e(size_t(w) * h * 3);
    dlls_image_view irradiance{e.data(), w * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request q = r;
    q.irradiance = &irradiance;
    api_.render(scene_, params_, nullptr, q);
    auto at = [&](int x, int y) { return map[(size_t(y) * w + x) * 4]; };
    const double a = params_.ambient;
    // The canvas: exactly ambient + (1 - ambient) E.
    for (const auto &[x, y] : {std::pair{10, 100}, {80, 50}})
        EXPECT_NEAR(at(x, y), a + (1 - a) * e[(size_t(y) * w + x) * 3], 1e-5) << x << "," << y;
    EXPECT_LT(at(80, 50), at(10, 100) - 0.1f);  // the card's shadow
    // The card's top: lit at its own height, brighter than the canvas in its shadow.
    EXPECT_GT(at(55, 50), at(80, 50) + 0.1f);
    EXPECT_EQ(map[(size_t(50) * w + 55) * 4 + 3], 1.0f);

    std::vector<uint8_t> factor(size_t(w) * h * 4), lit(factor.size()), design(factor.size());
    render(DLLS_COMPOSITE_LIGHT_MAP, DLLS_PIXEL_RGBA8_SRGB, factor.data(), 4);
    render(DLLS_COMPOSITE_LIGHT_ART, DLLS_PIXEL_RGBA8_SRGB, lit.data(), 4);
    dlls_light_params unlit = params_;
    unlit.ambient = 1;  // every light factor 1: the design as drawn
    {
        dlls_image_view view{design.data(), w * 4, w, h, DLLS_PIXEL_RGBA8_SRGB, 0};
        dlls_render_request d = r;
        d.composite = &view;
        api_.render(scene_, unlit, nullptr, d);
    }
    // A multiply only darkens: where the light is above 1 (this lamp's, off the texture centre)
    // the factor stops at 1, and the brightening map's color-dodge, d / (1 - b), does the rest.
    std::vector<uint8_t> dodge(factor.size());
    render(DLLS_COMPOSITE_LIGHT_BRIGHTEN, DLLS_PIXEL_RGBA8_SRGB, dodge.data(), 4);
    int worst = 0, brighter = 0;
    for (size_t k = 0; k < factor.size(); ++k) {
        if (k % 4 == 3) continue;
        const double multiplied = design[k] * factor[k] / 255.0;
        const double dodged = dodge[k] < 255 ? multiplied / (1 - dodge[k] / 255.0) : 255;
        if (lit[k] > design[k] + 1) {
            ++brighter;
            EXPECT_EQ(factor[k], 255);
        } else {
            EXPECT_LE(dodge[k], 3);  // (brighter by at most a level)
        }
        // (8-bit roundings of the factors, amplified by 1 / (1 - b) where it brightens)
        worst = std::max(worst, std::abs(int(std::min(255.0, dodged) + 0.5) - int(lit[k])));
    }
    EXPECT_GT(brighter, 0);
    EXPECT_LE(worst, 3);

    const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
    dlls_render_request bad = r;
    bad.composite_mode = DLLS_COMPOSITE_LIGHT_MAP;
    bad.irradiance = &irradiance;
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
    EXPECT_NE(instance_.lastError().find("composite buffer"), std::string::npos);
    bad.composite_mode = 3;
    EXPECT_EQ(table.render(instance_.get(), scene_.get(), &params_, nullptr, &bad, nullptr),
              DLLS_ERR_INVALID_ARGUMENT);
}

}  // namespace
