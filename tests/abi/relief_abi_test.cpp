// Through the ABI: raised objects with profiled tops (data-profile), at every level, against
// yardsticks that share none of the renderer: closed-form irradiance on a tilted plane and on
// a hemisphere (the surface's cosine against the light, the lamp's inverse square), the disc
// of a hemisphere's shadow found by testing the exact sphere along each pixel's ray, and a
// bevel's self-shadow line found by marching the profile's own formula along the ray.
#include <gtest/gtest.h>
#include <dlls/cpp/dlls.hpp>

#include "irradiance_request.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr uint32_t kLevels[] = {DLLS_QUALITY_DRAFT, DLLS_QUALITY_PREVIEW, DLLS_QUALITY_FINAL,
                                DLLS_QUALITY_REFERENCE};
const char *const kLevelNames[] = {"draft", "preview", "final", "reference"};
constexpr double kPi = 3.14159265358979323846;

class Relief : public ::testing::Test {
  protected:
    Relief() : plugin_(DLLS_PLUGIN_PATH), instance_(plugin_), api_(instance_), lights_(instance_) {
        params_ = lights_.defaults();
        params_.ambient = 0;
        // The gel reaches well past the canvas: elevated points see it shifted.
        params_.texture_rect = {-400, -400, 1000, 1000};
    }
    dlls::Scene load(const std::string &body, int w, int h) const {
        const std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 " +
                                std::to_string(w) + " " + std::to_string(h) + "'>" + body +
                                "</svg>";
        return api_.loadScene(svg.data(), svg.size());
    }
    // The art lit at its tops (white art, no ambient: the value is E there) and E on the
    // canvas, a w x h window at `scale`.
    struct Images {
        std::vector<float> lit, e;
    };
    // Rows [y0, y0 + h) of the grid.
    Images render(const dlls::Scene &scene, uint32_t quality, int w, int h, double scale,
                  int y0 = 0) const {
        dlls::LightSet set;
        set.ambient = {0, 0, 0};
        set.add(params_);
        Images out;
        out.lit.resize(size_t(w) * h * 4);
        dlls_image_view view;
        dlls_render_request r = dlls_test::irradianceRequest(
            out.e, view, w, h, quality, quality == DLLS_QUALITY_REFERENCE ? 64 : 0, scale);
        r.window = {0, y0, w, y0 + h};
        dlls_image_view composite{out.lit.data(), int64_t(w) * 16, w, h, DLLS_PIXEL_RGBA_F32, 0};
        r.composite = &composite;
        r.composite_mode = DLLS_COMPOSITE_LIGHT_ART;
        api_.render(scene, set, r);
        return out;
    }
    dlls::Plugin plugin_;
    dlls::Instance instance_;
    dlls::RenderApi api_;
    dlls::LightApi lights_;
    dlls_light_params params_{};
};

// A sun: shadows along s, tan(theta) = sqrt(1 - a^2) / a. Returns sigma = -s tan(theta), the
// horizontal displacement per unit height toward the light.
void sunSlope(double sx, double sy, double alphaS, double sigma[2]) {
    const double n = std::hypot(sx, sy), tau = std::sqrt((1 - alphaS) * (1 + alphaS)) / alphaS;
    sigma[0] = -sx / n * tau;
    sigma[1] = -sy / n * tau;
}

// E / I on a surface of gradient g under a sun of slope sigma: the light's cosine against the
// surface normal over its cosine against the canvas normal.
double sunOnSurface(double gx, double gy, const double sigma[2]) {
    const double nz = 1 / std::sqrt(1 + gx * gx + gy * gy);
    const double wz = 1 / std::sqrt(1 + sigma[0] * sigma[0] + sigma[1] * sigma[1]);
    const double cosine = (-gx * sigma[0] - gy * sigma[1] + 1) * nz * wz;
    return std::max(0.0, cosine) / wz;
}

// The canvas against an exact shadow: every step-th pixel not skipped and at least `margin`
// units from the shadow's edge (dark(x, y) the same at 16 points that far around it) should be
// 0 where dark and lit(x, y) elsewhere, within 2 % (of at least 1). Returns {wrong, checked}.
template <class Dark, class Lit, class Skip>
std::pair<int, int> shadowMismatches(const std::vector<float> &e, int w, int h, double scale,
                                     int step, double margin, Dark &&dark, Lit &&lit, Skip &&skip) {
    int wrong = 0, checked = 0;
    for (int j = step / 2; j < h; j += step)
        for (int i = step / 2; i < w; i += step) {
            const double px = (i + 0.5) / scale, py = (j + 0.5) / scale;
            if (skip(px, py)) continue;
            const bool here = dark(px, py);
            bool edge = false;
            for (int k = 0; k < 16 && !edge; ++k)
                edge = dark(px + margin * std::cos(kPi * k / 8),
                            py + margin * std::sin(kPi * k / 8)) != here;
            if (edge) continue;
            ++checked;
            const double expected = here ? 0 : lit(px, py);
            wrong +=
                std::abs(e[(size_t(j) * w + i) * 3] - expected) > 0.02 * std::max(expected, 1.0);
        }
    return {wrong, checked};
}

TEST_F(Relief, ATiltedPlaneUnderASunGetsTheCosineOfItsNormal) {
    // Rising by 0.5 per unit toward +x (angle 0), 30 degrees off the shadow direction; the
    // white top at height 8 at its centre.
    const dlls::Scene scene = load(
        "<rect x='20' y='20' width='40' height='30' fill='#fff' data-height='12' "
        "data-profile='plane 0.5 0'/>",
        80, 70);
    const dlls_object_info info = api_.object(scene, 0);
    EXPECT_STREQ(info.profile, "plane 0.5 0");
    EXPECT_DOUBLE_EQ(info.top, 12 + 0.5 * 20);
    params_.shadow_dir[0] = std::cos(kPi / 6);
    params_.shadow_dir[1] = std::sin(kPi / 6);
    params_.alpha_s = 0.6;
    double sigma[2];
    sunSlope(params_.shadow_dir[0], params_.shadow_dir[1], params_.alpha_s, sigma);
    const double expected = sunOnSurface(0.5, 0, sigma);
    ASSERT_GT(expected, 1.2);  // facing the light: brighter than the canvas
    for (size_t q = 0; q < 4; ++q) {
        const Images out = render(scene, kLevels[q], 160, 140, 2);
        double worst = 0;
        for (int j = 44; j < 96; j += 3)
            for (int i = 44; i < 116; i += 3)
                worst = std::max(worst, std::abs(out.lit[(size_t(j) * 160 + i) * 4] - expected));
        EXPECT_LT(worst / expected, 1e-4) << kLevelNames[q];
        std::printf("[relief] plane under a sun, %s: largest relative error %.2e\n", kLevelNames[q],
                    worst / expected);
    }
}

// A plane that meets its base: the top 4 + 0.5 (x - 40) over [20, 60] x [20, 50] is a wedge
// from x = 32 on; left of it nothing stands, so the art there is lit like the canvas. The
// shadow is the wedge's, found by testing the exact solid along each pixel's ray.
TEST_F(Relief, ATiltedPlanesWedgeCastsItsOwnShadowAndItsFootStandsInTheLight) {
    const dlls::Scene scene = load(
        "<rect x='20' y='20' width='40' height='30' fill='#fff' data-height='4' "
        "data-profile='plane 0.5 0'/>",
        120, 70);
    params_.shadow_dir[0] = 1;
    params_.shadow_dir[1] = 0.5;
    params_.alpha_s = 0.6;
    double sigma[2];
    sunSlope(params_.shadow_dir[0], params_.shadow_dir[1], params_.alpha_s, sigma);
    auto solid = [](double x, double y, double z) {
        return x >= 20 && x <= 60 && y >= 20 && y <= 50 && z <= 4 + 0.5 * (x - 40);
    };
    auto dark = [&](double px, double py) {
        for (int k = 0; k <= 4000; ++k) {
            const double z = 24.0 * k / 4000;
            if (solid(px + sigma[0] * z, py + sigma[1] * z, z)) return true;
        }
        return false;
    };
    const double scale = 2;
    const int w = 240, h = 140;
    for (size_t q = 0; q < 4; ++q) {
        const Images out = render(scene, kLevels[q], w, h, scale);
        for (int j = 44; j < 96; j += 4)
            for (int i = 44; i < 60; i += 2)  // the foot: x in [22, 30]
                EXPECT_NEAR(out.lit[(size_t(j) * w + i) * 4], 1.0, 1e-4) << kLevelNames[q];
        const auto [wrong, checked] = shadowMismatches(
            out.e, w, h, scale, 3, 1.5, dark, [](double, double) { return 1.0; },
            [](double px, double py) { return px >= 19 && px <= 61 && py >= 19 && py <= 51; });
        EXPECT_GT(checked, 2000);
        EXPECT_EQ(wrong, 0) << kLevelNames[q];
    }
}

// A hemisphere of radius R at (cx, cy): a circle with data-height R and a dome.
struct Hemisphere {
    double cx, cy, r;
    // The exact solid: whether the segment from canvas point p toward the light point L (at
    // height zL; or, zL infinite, along slope sigma) passes through it, tested at 4096 heights.
    bool shadows(double px, double py, const double light[3], bool sun) const {
        for (int k = 0; k <= 4096; ++k) {
            const double z = r * k / 4096.0;
            double x, y;
            if (sun) {
                x = px + light[0] * z;
                y = py + light[1] * z;
            } else {
                x = px + (light[0] - px) * z / light[2];
                y = py + (light[1] - py) * z / light[2];
            }
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) + z * z <= r * r) return true;
        }
        return false;
    }
};

TEST_F(Relief, AHemisphereUnderASunIsLitByItsCosineAndCastsItsShadow) {
    const Hemisphere sphere{40, 40, 20};
    const dlls::Scene scene =
        load("<circle cx='40' cy='40' r='20' fill='#fff' data-height='20' data-profile='dome'/>",
             120, 80);
    params_.shadow_dir[0] = 1;
    params_.shadow_dir[1] = 0.25;
    params_.alpha_s = 0.7;
    double sigma[2];
    sunSlope(params_.shadow_dir[0], params_.shadow_dir[1], params_.alpha_s, sigma);
    const double up[3] = {sigma[0], sigma[1], 0};  // toward the sun, per unit height
    const double scale = 4;
    const int w = 480, h = 320;
    for (size_t q = 0; q < 4; ++q) {
        const Images out = render(scene, kLevels[q], w, h, scale);
        // The cap: E / I = max(0, n . omega) / omega_z with n = (p - c, z) / R.
        double capWorst = 0, capSum = 0;
        int capCount = 0;
        for (int j = 0; j < h; j += 5)
            for (int i = 0; i < w; i += 5) {
                const double x = (i + 0.5) / scale - sphere.cx, y = (j + 0.5) / scale - sphere.cy;
                const double rr = std::hypot(x, y);
                if (rr > 0.7 * sphere.r) continue;
                const double z = std::sqrt(sphere.r * sphere.r - rr * rr);
                // The surface's gradient -(x, y) / z.
                const double expected = sunOnSurface(-x / z, -y / z, sigma);
                const double error = std::abs(out.lit[(size_t(j) * w + i) * 4] - expected);
                capWorst = std::max(capWorst, error);
                capSum += error;
                ++capCount;
            }
        // (The dome's heights come from the distance to the outline on a grid of cells: its
        // normals carry their facets, most where the cap steepens.)
        EXPECT_LT(capWorst, 0.06) << kLevelNames[q];
        EXPECT_LT(capSum / capCount, 0.01) << kLevelNames[q];
        // The canvas: dark where the exact sphere stands between a pixel and the sun, lit
        // elsewhere, away from the shadow's edge (the coarser levels blur it over a pixel or two).
        const auto [wrong, checked] = shadowMismatches(
            out.e, w, h, scale, 6, 1.0,
            [&](double px, double py) { return sphere.shadows(px, py, up, true); },
            [](double, double) { return 1.0; },
            [&](double px, double py) {
                return std::hypot(px - sphere.cx, py - sphere.cy) < sphere.r + 1;
            });
        EXPECT_GT(checked, 1000);
        EXPECT_EQ(wrong, 0) << kLevelNames[q];
        std::printf(
            "[relief] hemisphere under a sun, %s: cap error largest %.4f mean %.4f; "
            "%d of %d canvas pixels off the shadow's edge wrong\n",
            kLevelNames[q], capWorst, capSum / capCount, wrong, checked);
    }
}

TEST_F(Relief, AHemisphereUnderASmallLampFollowsTheInverseSquare) {
    const Hemisphere sphere{50, 40, 16};
    const dlls::Scene scene =
        load("<circle cx='50' cy='40' r='16' fill='#fff' data-height='16' data-profile='dome'/>",
             120, 80);
    // A lamp of tiny area (blur 0.2) at z_e = z_g / alpha_e over the canvas.
    params_.shadow_dir[0] = 1;
    params_.shadow_dir[1] = 0;
    params_.alpha_s = 0.8;
    params_.alpha_e = 0.5;
    params_.blur_a = params_.blur_b = 0.2;
    params_.texture_rect = {-20, -40, 160, 160};
    params_.gel_height = 100;  // (what the render uses: derive() alone knows no scene)
    const dlls_light_derived d = lights_.derive(params_);
    ASSERT_GT(d.z_e, 16);
    const double lamp[3] = {d.emitter_center[0], d.emitter_center[1], d.emitter_center[2]};
    // Exact normalization: E = I at the texture centre c_t on the canvas.
    const double ctx = params_.texture_rect.x + params_.texture_rect.width / 2;
    const double cty = params_.texture_rect.y + params_.texture_rect.height / 2;
    const double dc = std::sqrt((lamp[0] - ctx) * (lamp[0] - ctx) +
                                (lamp[1] - cty) * (lamp[1] - cty) + lamp[2] * lamp[2]);
    // E / I at a point (x, y, z) with normal n: (n . w) cos(emitter) / d^2, relative to c_t's.
    auto lampOn = [&](double x, double y, double z, const double n[3]) {
        const double v[3] = {lamp[0] - x, lamp[1] - y, lamp[2] - z};
        const double dist = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        const double cosine = (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / dist;
        const double emitter = v[2] / dist;
        const double centre = (lamp[2] / dc) * (lamp[2] / dc) / (dc * dc);
        return std::max(0.0, cosine) * emitter / (dist * dist) / centre;
    };
    const double scale = 4;
    const int w = 480, h = 320;
    for (size_t q = 0; q < 4; ++q) {
        const Images out = render(scene, kLevels[q], w, h, scale);
        double capWorst = 0;
        for (int j = 0; j < h; j += 5)
            for (int i = 0; i < w; i += 5) {
                const double x = (i + 0.5) / scale, y = (j + 0.5) / scale;
                const double rr = std::hypot(x - sphere.cx, y - sphere.cy);
                if (rr > 0.7 * sphere.r) continue;
                const double z = std::sqrt(sphere.r * sphere.r - rr * rr);
                const double n[3] = {(x - sphere.cx) / sphere.r, (y - sphere.cy) / sphere.r,
                                     z / sphere.r};
                const double expected = lampOn(x, y, z, n);
                capWorst =
                    std::max(capWorst, std::abs(out.lit[(size_t(j) * w + i) * 4] - expected) /
                                           std::max(expected, 0.25));
            }
        EXPECT_LT(capWorst, 0.06) << kLevelNames[q];
        const double flat[3] = {0, 0, 1};
        const auto [wrong, checked] = shadowMismatches(
            out.e, w, h, scale, 6, 1.0,
            [&](double px, double py) { return sphere.shadows(px, py, lamp, false); },
            [&](double px, double py) { return lampOn(px, py, 0, flat); },
            [&](double px, double py) {
                return std::hypot(px - sphere.cx, py - sphere.cy) < sphere.r + 1;
            });
        EXPECT_GT(checked, 1000);
        EXPECT_EQ(wrong, 0) << kLevelNames[q];
        std::printf(
            "[relief] hemisphere under a lamp, %s: cap relative error largest %.4f; "
            "%d of %d canvas pixels off the shadow's edge wrong\n",
            kLevelNames[q], capWorst, wrong, checked);
    }
}

// A square frame with a straight bevel of width 10 rising from both outlines of each bar
// (ridges at x = 30 and x = 70, height 20), under a grazing sun from -x: the left bar's ridge
// shadows the right bar's inner face from its foot (x = 60) up to the line where the ridge's
// ray meets it. The yardstick marches the bar's own formula, h = 20 min(d, 10) / 10, along
// each ray.
TEST_F(Relief, ABevelsNearRidgeShadowsItsFarFaceUpToTheLine) {
    const dlls::Scene scene = load(
        "<path fill='#fff' fill-rule='evenodd' data-height='20' data-profile='bevel 10' "
        "d='M20,0 H80 V100 H20 Z M40,20 V80 H60 V20 Z'/>",
        100, 100);
    params_.shadow_dir[0] = 1;
    params_.shadow_dir[1] = 0;
    params_.alpha_s = 1 / std::sqrt(17.0);  // tan(theta) = 4
    auto barHeight = [](double x) {         // the middle row's cross-section
        const double d = x < 50 ? std::min(x - 20, 40 - x) : std::min(x - 60, 80 - x);
        return d > 0 ? 20 * std::min(d, 10.0) / 10 : 0.0;
    };
    auto shadowed = [&](double x) {
        const double z = barHeight(x);
        for (int k = 1; k <= 100000; ++k) {
            const double back = k * 1e-3;  // toward the light, the ray rises 1/4 per unit
            if (barHeight(x - back) > z + back / 4) return true;
        }
        return false;
    };
    // The line: 20 - (x - 30) / 4 = 2 (x - 60), x = 65.56.
    double line = 60;
    while (shadowed(line + 1e-3)) line += 1e-3;
    ASSERT_NEAR(line, 590.0 / 9, 0.01);
    double sigma[2];
    sunSlope(1, 0, params_.alpha_s, sigma);
    const double lit = sunOnSurface(2, 0, sigma);  // the face's gradient: 2 toward +x
    const double scale = 8;
    for (size_t q = 0; q < 4; ++q) {
        const Images out = render(scene, kLevels[q], 800, 1, scale, 400);  // y = 50
        const int row = 0;
        // The line as rendered: the first pixel of the face past the shadow brighter than half.
        double rendered = -1;
        for (int i = 60 * 8; i < 70 * 8; ++i)
            if (out.lit[(size_t(row) * 800 + i) * 4] > 0.5 * lit) {
                rendered = i / scale;
                break;
            }
        EXPECT_NEAR(rendered, line, 0.25) << kLevelNames[q];
        // Dark before it, the face's cosine beyond it (away from the line and the ridge).
        for (int i = 60 * 8 + 2; i < int((line - 0.4) * scale); ++i)
            EXPECT_LT(out.lit[(size_t(row) * 800 + i) * 4], 0.02) << kLevelNames[q] << " " << i;
        for (int i = int((line + 0.5) * scale); i < 69 * 8; ++i)
            EXPECT_NEAR(out.lit[(size_t(row) * 800 + i) * 4], lit, 0.02 * lit)
                << kLevelNames[q] << " " << i;
        // The bar's far (right) face turns from the sun: dark without a cast shadow.
        for (int i = 71 * 8; i < 79 * 8; i += 4)
            EXPECT_LT(out.lit[(size_t(row) * 800 + i) * 4], 1e-6) << kLevelNames[q];
        std::printf("[relief] bevel's self-shadow line, %s: at x = %.3f (exact %.3f)\n",
                    kLevelNames[q], rendered, line);
    }
}

// A dome of coloured glass under two overhead suns, one of which it does not shadow
// (data-casts): under it the light is the glass's colour (decoded here by the sRGB formula) from
// the first sun plus the whole of the second, at every level; its own top receives both.
TEST_F(Relief, AShapedGlassObjectTintsOneLightAndLetsTheOtherPass) {
    const dlls::Scene scene = load(
        "<circle cx='30' cy='30' r='12' fill='#fff' data-height='12' data-profile='dome' "
        "data-transmittance='#ff8040' data-casts='key'/>",
        60, 60);
    auto linear = [](int byte) {
        const double v = byte / 255.0;
        return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    const double tint[3] = {linear(0xff), linear(0x80), linear(0x40)};
    params_.alpha_s = 1;  // overhead: every ray vertical
    params_.texture_rect = {0, 0, 60, 60};
    dlls::LightSet set;
    set.ambient = {0, 0, 0};
    set.add(params_, nullptr, {1, 1, 1}, "key");
    set.add(params_, nullptr, {1, 1, 1}, "fill");
    for (size_t q = 0; q < 4; ++q) {
        std::vector<float> e;
        dlls_image_view view;
        const dlls_render_request r = dlls_test::irradianceRequest(
            e, view, 60, 60, kLevels[q], kLevels[q] == DLLS_QUALITY_REFERENCE ? 16 : 0);
        api_.render(scene, set, r);
        for (int c = 0; c < 3; ++c) {
            // Inside the outline, away from its edge: the rays cross the glass's solid.
            for (const int i : {22, 30, 37})
                EXPECT_NEAR(e[(size_t(30) * 60 + i) * 3 + c], tint[c] + 1, 1e-4)
                    << kLevelNames[q] << " c " << c << " i " << i;
            EXPECT_NEAR(e[(size_t(5) * 60 + 5) * 3 + c], 2, 1e-4) << kLevelNames[q];
        }
    }
}

TEST_F(Relief, AFlatProfileIsTheFlatPrismBitForBit) {
    const std::string body =
        "<rect x='20' y='20' width='30' height='20' fill='#c33' data-height='8'%s/>"
        "<circle cx='70' cy='40' r='10' fill='#36c' data-height='5'/>";
    auto with = [&](const char *extra) {
        char text[512];
        std::snprintf(text, sizeof text, body.c_str(), extra);
        return load(text, 100, 60);
    };
    params_.blur_a = params_.blur_b = 2;
    for (const uint32_t q : kLevels) {
        const Images a = render(with(""), q, 100, 60, 1);
        const Images b = render(with(" data-profile='flat'"), q, 100, 60, 1);
        EXPECT_EQ(a.e, b.e);
        EXPECT_EQ(a.lit, b.lit);
    }
}

TEST_F(Relief, BadProfilesAreClearErrors) {
    const char *bad[] = {"bevel",      "bevel 0", "bevel -2", "round x", "plane 1",
                         "plane -1 0", "dome 3",  "wave 2",   "",        "plane nan 0"};
    for (const char *text : bad) {
        const std::string svg = std::string(
                                    "<svg xmlns='http://www.w3.org/2000/svg' "
                                    "viewBox='0 0 10 10'><rect width='5' height='5' "
                                    "data-height='2' data-profile='") +
                                text + "'/></svg>";
        try {
            api_.loadScene(svg.data(), svg.size());
            ADD_FAILURE() << "accepted '" << text << "'";
        } catch (const dlls::Failure &e) {
            EXPECT_EQ(e.code(), DLLS_ERR_PARSE) << text;
            EXPECT_NE(std::string(e.what()).find("data-profile"), std::string::npos) << e.what();
        }
    }
    // An override by id replaces the attribute; one naming no raised element is refused.
    const std::string svg =
        "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'><rect id='a' width='5' "
        "height='5' data-height='2' data-profile='wave'/><rect id='b' x='6' width='2' "
        "height='2'/></svg>";
    const std::vector<dlls_profile_override> dome = {{"a", "dome"}};
    const dlls::Scene scene = api_.loadScene(svg.data(), svg.size(), nullptr, nullptr, 0, {}, dome);
    EXPECT_STREQ(api_.object(scene, 0).profile, "dome");
    const std::string valid = std::string(svg).replace(svg.find("wave"), 4, "bevel 2");
    for (const std::vector<dlls_profile_override> &o :
         {std::vector<dlls_profile_override>{{"b", "dome"}},
          {{"a", "bevel 0"}},
          {{"zz", "dome"}}}) {
        try {
            api_.loadScene(valid.data(), valid.size(), nullptr, nullptr, 0, {}, o);
            ADD_FAILURE() << "accepted " << o[0].id << "=" << o[0].profile;
        } catch (const dlls::Failure &e) {
            EXPECT_EQ(e.code(), DLLS_ERR_INVALID_ARGUMENT) << e.what();
        }
    }
}

}  // namespace
