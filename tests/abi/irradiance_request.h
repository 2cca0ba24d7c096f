// irradiance_request.h: what the ABI tests of light sets share: a request for a window's
// irradiance (linear RGB floats, tight rows), a window's lit art, and an accumulator run to
// convergence.
#pragma once

#include <dlls/cpp/dlls.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dlls_test {

// The w x h window at `scale` (canvas origin 0, 0) into out, which it sizes.
inline dlls_render_request irradianceRequest(std::vector<float> &out, dlls_image_view &view, int w,
                                             int h, uint32_t quality, uint32_t samples = 0,
                                             double scale = 1) {
    out.assign(size_t(w) * h * 3, -1.0f);
    view = {out.data(), int64_t(w) * 12, w, h, DLLS_PIXEL_RGB_F32, 0};
    dlls_render_request r{};
    r.struct_size = sizeof r;
    r.quality = quality;
    r.scale = scale;
    r.window = {0, 0, w, h};
    r.samples = samples;
    r.irradiance = &view;
    return r;
}

// The w x h window's lit art (DLLS_COMPOSITE_LIGHT_ART: the art lit at its own tops), linear
// RGBA floats, tight rows.
inline std::vector<float> litArt(const dlls::RenderApi &api, const dlls::Scene &scene,
                                 const dlls::LightSet &set, int w, int h, uint32_t quality) {
    std::vector<float> e, lit(size_t(w) * h * 4);
    dlls_image_view view;
    dlls_render_request r = irradianceRequest(e, view, w, h, quality);
    dlls_image_view composite{lit.data(), int64_t(w) * 16, w, h, DLLS_PIXEL_RGBA_F32, 0};
    r.composite = &composite;
    r.composite_mode = DLLS_COMPOSITE_LIGHT_ART;
    api.render(scene, set, r);
    return lit;
}

// A 100 x 60 scene under an overhead sun whose gel covers it: the setting where every pixel
// is fully lit or fully behind an object (the masks' and the glass's yardstick).
class SunOverScene : public ::testing::Test {
  protected:
    // finalSamples: penumbra samples per pixel at final and above.
    SunOverScene(const std::string &svg, uint32_t finalSamples)
        : plugin_(DLLS_PLUGIN_PATH),
          instance_(plugin_),
          api_(instance_),
          finalSamples_(finalSamples) {
        scene_ = api_.loadScene(svg.data(), svg.size());
        params_ = dlls::LightApi(instance_).defaults();
        params_.texture_rect = {0, 0, 100, 60};
        params_.alpha_s = 1;  // overhead: shadows straight down
    }
    std::vector<float> render(uint32_t quality, const dlls::LightSet &set) const {
        std::vector<float> out;
        dlls_image_view view;
        api_.render(scene_, set,
                    irradianceRequest(out, view, 100, 60, quality,
                                      quality >= DLLS_QUALITY_FINAL ? finalSamples_ : 0));
        return out;
    }
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::RenderApi api_;
    uint32_t finalSamples_;
    dlls::Scene scene_;
    dlls_light_params params_{};
};

// Passes until converged; then one more, whose stats are returned (the work a pass with nothing
// changed does).
inline dlls_render_stats passAfterConvergence(const dlls::Accumulator &acc,
                                              const dlls::Scene &scene, const dlls::LightSet &set,
                                              const dlls_render_request &r) {
    dlls_render_stats s{};
    for (int pass = 0; pass < 500 && !s.converged; ++pass) s = acc.renderPass(scene, set, r);
    EXPECT_TRUE(s.converged);
    return acc.renderPass(scene, set, r);
}

}  // namespace dlls_test
