// Through the ABI: a rotated gel (dlls_set_light.gel_rotation_deg). Yardsticks that share no
// code with the rotation: the same gel image turned by 90 degrees as pixels on an upright
// rectangle of swapped sides; the exact area of a rotated white rectangle; and continuity.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 160 120'>"
    "<rect width='160' height='120' fill='#fff'/>"
    "<rect id='post' x='70' y='50' width='12' height='16' fill='#333' data-height='10'/></svg>";
constexpr uint32_t kLevels[] = {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL,
                                DLLS_QUALITY_REFERENCE};

class GelRotation : public ::testing::Test {
  protected:
    GelRotation()
        : plugin_(DLLS_PLUGIN_PATH),
          instance_(plugin_),
          api_(instance_),
          gels_(plugin_.require<dlls_gel_v1>(DLLS_GEL_ID)) {
        scene_ = api_.loadScene(kScene.data(), kScene.size());
        params_ = dlls::LightApi(instance_).defaults();
        params_.alpha_s = 0.8;
        params_.shadow_dir[0] = 1;
        params_.shadow_dir[1] = 0.4;
    }

    // A gel from w x h RGBA float texels.
    dlls::Gel gel(const std::vector<float> &texels, int w, int h) const {
        const dlls_image_view view{
            const_cast<float *>(texels.data()), int64_t(w) * 16, w, h, DLLS_PIXEL_RGBA_F32, 0};
        dlls_gel handle = nullptr;
        instance_.check(gels_.create(instance_.get(), &view, &handle));
        return dlls::Gel(&gels_, handle);
    }

    std::vector<float> render(uint32_t quality, const dlls_light_params &p, double rotation,
                              dlls_gel gel) const {
        std::vector<float> out(size_t(w_) * h_ * 3, -1.0f);
        dlls_image_view view{out.data(), int64_t(w_) * 12, w_, h_, DLLS_PIXEL_RGB_F32, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = quality;
        r.scale = 1;
        r.window = {0, 0, w_, h_};
        r.seed = 3;
        r.samples = quality >= DLLS_QUALITY_FINAL ? 32 : 0;
        r.irradiance = &view;
        dlls::LightSet set;
        set.add(p, gel).gel_rotation_deg = rotation;
        api_.render(scene_, set, r);
        return out;
    }

    int w_ = 160, h_ = 120;
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::RenderApi api_;
    const dlls_gel_v1 &gels_;
    dlls::Scene scene_;
    dlls_light_params params_{};
};

double maxDifference(const std::vector<float> &a, const std::vector<float> &b) {
    double worst = 0;
    for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(double(a[k]) - b[k]));
    return worst;
}

TEST_F(GelRotation, AQuarterTurnIsThePreTurnedGelImage) {
    // An asymmetric gel (a gradient, a stripe, noise) of 12 x 8 texels on a 60 x 40 rectangle
    // turned by 90 degrees, against the texels turned as pixels (8 x 12) on an upright 40 x 60
    // rectangle with the same centre. A turn by +90 (from +x toward +y) maps the gel's x axis
    // onto the canvas's +y: turned texel (x', y') is the gel's (y', H - 1 - x').
    const int W = 12, H = 8;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.1f, 1.0f);
    std::vector<float> texels(size_t(W) * H * 4), turned(texels.size());
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            float *t = &texels[(size_t(y) * W + x) * 4];
            t[0] = 0.2f + 0.8f * float(x) / float(W - 1);
            t[1] = y == 2 ? 1.0f : 0.3f;
            t[2] = unit(random);
            t[3] = 1;
        }
    for (int y = 0; y < W; ++y)  // turned: H wide, W high
        for (int x = 0; x < H; ++x)
            for (int c = 0; c < 4; ++c)
                turned[(size_t(y) * H + x) * 4 + c] = texels[(size_t(H - 1 - x) * W + y) * 4 + c];
    const dlls::Gel original = gel(texels, W, H), pre = gel(turned, H, W);
    for (double blur : {0.0, 4.0})
        for (uint32_t q : kLevels) {
            dlls_light_params p = params_;
            p.blur_a = blur;
            p.blur_b = blur / 2;
            p.texture_rect = {50.5, 30.25, 60, 40};  // centre (80.5, 50.25)
            const std::vector<float> a = render(q, p, 90, original.get());
            p.texture_rect = {60.5, 20.25, 40, 60};
            const std::vector<float> b = render(q, p, 0, pre.get());
            // The blur's ellipse does not turn with the gel: the same kernel over both.
            EXPECT_LT(maxDifference(a, b), 2e-4) << "quality " << q << " blur " << blur;
            double lit = 0;
            for (float v : a) lit += v;
            EXPECT_GT(lit, 0.05 * double(a.size())) << "quality " << q;
        }
}

TEST_F(GelRotation, ARotatedWhiteRectangleLightsExactlyItsArea) {
    // Overhead, no blur, white gel: E is the pixel's coverage by the rotated rectangle, so the
    // canvas receives exactly its area (energy through the gel = energy on the canvas), inside
    // it is 1 and beside it 0; the unrotated rectangle's corners are dark.
    const dlls::Scene flat =
        api_.loadScene("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 160 120'/>", 63);
    dlls_light_params p = params_;
    p.alpha_s = 1;
    p.texture_rect = {40.3, 30.1, 70, 44};  // centre (75.3, 52.1)
    for (double degrees : {30.0, -115.0, 200.0})
        for (uint32_t q : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
            std::vector<float> out(size_t(w_) * h_ * 3);
            dlls_image_view view{out.data(), int64_t(w_) * 12, w_, h_, DLLS_PIXEL_RGB_F32, 0};
            dlls_render_request r{};
            r.struct_size = sizeof r;
            r.quality = q;
            r.scale = 1;
            r.window = {0, 0, w_, h_};
            r.irradiance = &view;
            dlls::LightSet set;
            set.add(p).gel_rotation_deg = degrees;
            api_.render(flat, set, r);
            double energy = 0;
            for (size_t k = 0; k < out.size(); k += 3) energy += out[k];
            EXPECT_NEAR(energy, 70.0 * 44.0, 1e-3 * 70 * 44) << degrees << " q " << q;
            // Every pixel a pixel's diagonal inside the turned rectangle is lit, every one as far
            // beside it dark (its axes computed here, not by the plugin).
            const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
            int inside = 0, outside = 0;
            for (int j = 0; j < h_; ++j)
                for (int i = 0; i < w_; ++i) {
                    const double dx = i + 0.5 - 75.3, dy = j + 0.5 - 52.1;
                    const double x = std::abs(dx * c + dy * s), y = std::abs(-dx * s + dy * c);
                    const float e = out[(size_t(j) * w_ + i) * 3];
                    if (x < 35 - 0.75 && y < 22 - 0.75) {
                        ++inside;
                        ASSERT_NEAR(e, 1.0f, 1e-4) << i << "," << j << " at " << degrees;
                    } else if (x > 35 + 0.75 || y > 22 + 0.75) {
                        ++outside;
                        ASSERT_EQ(e, 0.0f) << i << "," << j << " at " << degrees;
                    }
                }
            EXPECT_GT(inside, 2500);
            EXPECT_GT(outside, 10000);
        }
}

TEST_F(GelRotation, ContinuousInTheAngleAndZeroIsUnrotated) {
    std::vector<float> texels(size_t(6) * 5 * 4);
    for (size_t k = 0; k < texels.size(); ++k) texels[k] = (k % 4 == 3) ? 1.0f : float(k % 7) / 7;
    const dlls::Gel g = gel(texels, 6, 5);
    dlls_light_params p = params_;
    p.texture_rect = {30, 20, 100, 80};
    p.blur_a = 2;
    p.blur_b = 1;
    for (uint32_t q : {DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL}) {
        const std::vector<float> zero = render(q, p, 0, g.get());
        // A whole turn and -0 are the unrotated gel, bit for bit.
        EXPECT_EQ(maxDifference(zero, render(q, p, 360, g.get())), 0.0);
        EXPECT_EQ(maxDifference(zero, render(q, p, -0.0, g.get())), 0.0);
        // Small turns change the image in proportion: 1e-6 degrees moves a texel edge by
        // ~1e-6 px at 60 px from the centre.
        EXPECT_LT(maxDifference(zero, render(q, p, 1e-6, g.get())), 1e-5);
        const double d1 = maxDifference(render(q, p, 10, g.get()), render(q, p, 10.01, g.get()));
        const double d2 = maxDifference(render(q, p, 10, g.get()), render(q, p, 10.1, g.get()));
        EXPECT_LT(d1, 0.02);
        EXPECT_LT(d1, d2 + 1e-6);
    }
}

TEST_F(GelRotation, BadAnglesAreClearErrors) {
    const dlls_render_v2 &table = plugin_.require<dlls_render_v2>(DLLS_RENDER_V2_ID);
    std::vector<float> out(size_t(w_) * h_ * 3);
    dlls_image_view view{out.data(), int64_t(w_) * 12, w_, h_, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.scale = 1;
    r.window = {0, 0, w_, h_};
    r.irradiance = &view;
    for (double bad : {double(NAN), double(INFINITY), 2e6}) {
        dlls::LightSet set;
        set.add(params_).gel_rotation_deg = bad;
        const dlls_light_set c = set.view();
        EXPECT_EQ(table.render(instance_.get(), scene_.get(), &c, &r, nullptr),
                  DLLS_ERR_INVALID_ARGUMENT);
        EXPECT_NE(instance_.lastError().find("lights[0]: gel_rotation_deg"), std::string::npos)
            << instance_.lastError();
    }
}

}  // namespace
