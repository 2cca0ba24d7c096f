// Extreme but accepted inputs through the ABI: every level gives finite values or a clear error,
// never NaN or a crash (these are the cases the sanitizer build found undefined behaviour in).
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include "irradiance_request.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

const std::string kScene =
    "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 64 48'>"
    "<rect width='64' height='48' fill='#d0c8b0'/>"
    "<rect x='20' y='14' width='16' height='14' fill='#405070' data-height='8'/>"
    "</svg>";

const uint32_t kLevels[] = {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL,
                            DLLS_QUALITY_REFERENCE};

class Extremes : public ::testing::Test {
  protected:
    Extremes() : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_), light_(instance_), api_(instance_) {
        scene_ = api_.loadScene(kScene.data(), kScene.size());
        params_ = light_.defaults();
        params_.texture_rect = {0, 0, 64, 48};
        params_.shadow_dir[0] = 0.6;
        params_.shadow_dir[1] = 0.3;
        params_.alpha_e = 0.2;
    }

    // Renders the window at `level`; returns the result code and checks every value is finite.
    dlls_result render(uint32_t level, double scale, double ox, double oy, dlls_rect_i window,
                       std::vector<float> &out, uint32_t threads = 0, dlls_gel gel = nullptr) {
        const int w = window.x1 - window.x0, h = window.y1 - window.y0;
        out.assign(size_t(w) * h * 3, -1.0f);
        dlls_image_view view{out.data(), int64_t(w) * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
        dlls_render_request r{};
        r.struct_size = sizeof r;
        r.quality = level;
        r.origin[0] = ox;
        r.origin[1] = oy;
        r.scale = scale;
        r.window = window;
        r.samples = level == DLLS_QUALITY_REFERENCE ? 8 : 0;
        r.seed = 3;
        r.threads = threads;
        r.irradiance = &view;
        dlls_render_stats stats{};
        stats.struct_size = sizeof stats;
        const auto &table = plugin_.require<dlls_render_v1>(DLLS_RENDER_ID);
        const dlls_result result =
            table.render(instance_.get(), scene_.get(), &params_, gel, &r, &stats);
        if (result == DLLS_OK) {
            for (float v : out) EXPECT_TRUE(std::isfinite(v) && v >= 0) << v;
        }
        return result;
    }

    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::LightApi light_;
    dlls::RenderApi api_;
    dlls::Scene scene_;
    dlls_light_params params_{};
};

TEST_F(Extremes, TinyAlphaEIsFiniteAndMatchesAParallelSunAtEveryLevel) {
    std::vector<float> sun, tiny;
    for (uint32_t level : kLevels) {
        params_.alpha_e = 0;
        ASSERT_EQ(render(level, 1, 0, 0, {0, 0, 64, 48}, sun), DLLS_OK);
        params_.alpha_e = 1e-300;
        ASSERT_EQ(render(level, 1, 0, 0, {0, 0, 64, 48}, tiny), DLLS_OK) << level;
        double worst = 0;
        for (size_t k = 0; k < sun.size(); ++k)
            worst = std::max(worst, double(std::abs(sun[k] - tiny[k])));
        EXPECT_LT(worst, level == DLLS_QUALITY_REFERENCE ? 0.2 : 1e-3) << "level " << level;
    }
}

TEST_F(Extremes, TinyScalesAndFarOriginsAreFiniteOrRefused) {
    std::vector<float> out;
    for (uint32_t level : kLevels) {
        for (double scale : {1e-300, 1e-12, 1e-3})
            EXPECT_EQ(render(level, scale, 0, 0, {0, 0, 4, 3}, out), DLLS_OK) << scale;
        for (double origin : {1e300, -1e300, 1e18, -1e18}) {
            EXPECT_EQ(render(level, 1, origin, origin, {0, 0, 8, 6}, out), DLLS_OK) << origin;
            for (float v : out) EXPECT_EQ(v, 0.0f) << "far from the light, nothing is lit";
        }
    }
}

TEST_F(Extremes, TheLengthDomainsCornersRenderFiniteAtEveryLevelAndBounded) {
    // Blur 1e12 (once 64 s and 9.3 GB at blur 1e5 for this 64 x 48 draft), gel height 1e-12
    // and 1e12, intensity 1e30 at grazing light: every value finite (saturating, never inf).
    std::vector<float> out;
    struct Case {
        double blurA, blurB, alphaS, alphaE, gelHeight, intensity;
    };
    for (const Case &c : {Case{1e12, 1e12, 0.8, 0.2, 0, 1}, Case{1e12, 0, 0.8, 0.2, 0, 1},
                          Case{1e5, 1e5, 0.5, 0.0, 0, 1}, Case{60, 0, 0.8, 0.2, 1e12, 1},
                          Case{3, 1, 1e-9, 0.5, 0, 1e30}, Case{0, 0, 1e-9, 0.0, 0, 1e30}})
        for (uint32_t level : kLevels) {
            params_.blur_a = c.blurA;
            params_.blur_b = c.blurB;
            params_.blur_angle_deg = 30;
            params_.alpha_s = c.alphaS;
            params_.alpha_e = c.alphaE;
            params_.gel_height = c.gelHeight;
            params_.intensity = c.intensity;
            EXPECT_EQ(render(level, 1, 0, 0, {0, 0, 64, 48}, out), DLLS_OK)
                << "blur " << c.blurA << " x " << c.blurB << " level " << level;
        }
}

TEST_F(Extremes, ColourTimesIntensityStaysFiniteOrIsRefused) {
    // Each within its documented range, their product may not be: colour x intensity beyond
    // 1e30 is refused naming both; at 1e30, under the brightest gel a texel may hold, every
    // level gives finite values (8652 were +inf at 1e60).
    std::vector<float> bright(size_t(4) * 3 * 4, 65504.0f);
    const dlls_image_view brightView{bright.data(), 4 * 16, 4, 3, DLLS_PIXEL_RGBA_F32, 0};
    const auto &gels = plugin_.require<dlls_gel_v1>(DLLS_GEL_ID);
    dlls_gel handle = nullptr;
    ASSERT_EQ(gels.create(instance_.get(), &brightView, &handle), DLLS_OK);
    const dlls::Gel gel(&gels, handle);
    const dlls::RenderApi api(instance_);
    params_.intensity = 1e30;
    dlls::LightSet refused;
    refused.add(params_, nullptr, {1, 1e30, 1});
    std::vector<float> out;
    dlls_image_view view;
    try {
        api.render(scene_, refused,
                   dlls_test::irradianceRequest(out, view, 64, 48, DLLS_QUALITY_PREVIEW));
        ADD_FAILURE() << "colour 1e30 x intensity 1e30 was accepted";
    } catch (const dlls::Failure &f) {
        EXPECT_EQ(f.code(), DLLS_ERR_INVALID_ARGUMENT);
        EXPECT_NE(std::string(f.what()).find("color[1] x intensity must be at most 1e+30"),
                  std::string::npos)
            << f.what();
    }
    params_.intensity = 1;
    for (int lights = 1; lights <= 16; lights += 15) {
        dlls::LightSet brightest;
        for (int k = 0; k < lights; ++k) brightest.add(params_, handle, {1e30, 1e30, 1e30});
        for (uint32_t level : kLevels) {
            api.render(scene_, brightest,
                       dlls_test::irradianceRequest(out, view, 64, 48, level,
                                                    level >= DLLS_QUALITY_FINAL ? 8 : 0));
            for (float v : out) ASSERT_TRUE(std::isfinite(v)) << "level " << level;
        }
    }
}

TEST_F(Extremes, BandsMaskAsOneCallWhereTheMaskBudgetBinds) {
    // A raised object larger than a band's share of the mask budget (16 cells a pixel, at least
    // 2^22): the masks follow the canvas at the render's scale, so 40-row bands of a print-sized
    // render give the bits of one call (they had been masked more coarsely: up to 3/255 off).
    const std::string big =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4000 3000'>"
        "<rect width='4000' height='3000' fill='#d0c8b0'/>"
        "<path d='M200 200 H3800 V2800 H200 Z M900 900 V2100 H3100 V900 Z' fill='#405070' "
        "data-height='60'/></svg>";
    scene_ = api_.loadScene(big.data(), big.size());
    params_.texture_rect = {0, 0, 4000, 3000};
    params_.blur_a = params_.blur_b = 0;
    const int w = 1000, h = 750, rows = 40;
    for (uint32_t level : {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW}) {
        std::vector<float> whole, band, banded(size_t(w) * h * 3, -1.0f);
        ASSERT_EQ(render(level, 0.25, 0, 0, {0, 0, w, h}, whole), DLLS_OK);
        for (int y = 0; y < h; y += rows) {
            const int y1 = std::min(h, y + rows);
            ASSERT_EQ(render(level, 0.25, 0, 0, {0, y, w, y1}, band), DLLS_OK);
            std::memcpy(&banded[size_t(y) * w * 3], band.data(), band.size() * 4);
        }
        size_t differing = 0;
        for (size_t k = 0; k < whole.size(); ++k) differing += whole[k] != banded[k];
        EXPECT_EQ(differing, 0u) << "level " << level;
    }
}

TEST_F(Extremes, EveryLevelIsTheSameUnderRandomWindowSplitsAndBitIdenticalInThreads) {
    // Suns and lamps, hard and blurred; each image rendered whole and as random 3 x 3 splits
    // (their rows and columns cross shadows, penumbrae and the light's edge; windows far from
    // the grid origin), on 1-3 threads. Neither thread counts nor splits change a bit. The gel
    // is noise on a rectangle off the pixel grid: its filtered sums are not exact in floats.
    std::mt19937 random(7);
    const int w = 512, h = 384;
    std::vector<float> noise(size_t(37) * 29 * 4);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float &v : noise) v = unit(random);
    const dlls_image_view noiseView{noise.data(), 37 * 16, 37, 29, DLLS_PIXEL_RGBA_F32, 0};
    const auto &gels = plugin_.require<dlls_gel_v1>(DLLS_GEL_ID);
    dlls_gel handle = nullptr;
    ASSERT_EQ(gels.create(instance_.get(), &noiseView, &handle), DLLS_OK);
    const dlls::Gel gel(&gels, handle);
    params_.texture_rect = {1.3, 0.7, 61.9, 46.1};
    for (double alphaE : {0.0, 0.2})
        for (double blur : {0.0, 3.0, 11.0})
            for (uint32_t level : kLevels) {
                params_.alpha_e = alphaE;
                params_.blur_a = blur;
                params_.blur_b = blur / 2;
                std::vector<float> whole, serial, part;
                ASSERT_EQ(render(level, 8, 0, 0, {0, 0, w, h}, whole, 2, handle), DLLS_OK);
                ASSERT_EQ(render(level, 8, 0, 0, {0, 0, w, h}, serial, 1, handle), DLLS_OK);
                EXPECT_EQ(std::memcmp(whole.data(), serial.data(), whole.size() * 4), 0)
                    << "level " << level << ": 1 and 2 threads differ";
                for (int split = 0; split < 2; ++split) {
                    std::vector<float> tiled(size_t(w) * h * 3, -1.0f);
                    std::uniform_int_distribution<int> cutX(1, w - 1), cutY(1, h - 1),
                        threads(1, 3);
                    int xs[4] = {0, cutX(random), cutX(random), w},
                        ys[4] = {0, cutY(random), cutY(random), h};
                    std::sort(xs, xs + 4);
                    std::sort(ys, ys + 4);
                    for (int a = 0; a < 3; ++a)
                        for (int b = 0; b < 3; ++b) {
                            const dlls_rect_i window{xs[a], ys[b], xs[a + 1], ys[b + 1]};
                            if (window.x0 == window.x1 || window.y0 == window.y1) continue;
                            ASSERT_EQ(render(level, 8, 0, 0, window, part,
                                             uint32_t(threads(random)), handle),
                                      DLLS_OK);
                            const int pw = window.x1 - window.x0;
                            for (int j = window.y0; j < window.y1; ++j)
                                std::memcpy(&tiled[(size_t(j) * w + window.x0) * 3],
                                            &part[size_t(j - window.y0) * pw * 3], size_t(pw) * 12);
                        }
                    size_t differing = 0;
                    for (size_t k = 0; k < whole.size(); ++k) differing += whole[k] != tiled[k];
                    EXPECT_EQ(differing, 0u)
                        << "level " << level << ", alpha_e " << alphaE << ", blur " << blur
                        << ", split x " << xs[1] << "," << xs[2] << " y " << ys[1] << "," << ys[2];
                }
            }
}

}  // namespace
