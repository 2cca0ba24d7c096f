#include "light/light_params.h"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <functional>
#include <limits>

#include "core/error.h"
#include "light/light.h"
#include "light/light_fields.h"

namespace dlls {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Expects validation to fail with a message containing `needle`.
void expectRejected(const std::function<void(LightParams &)> &edit, const std::string &needle) {
    LightParams params;
    edit(params);
    try {
        validateLightParams(params);
        ADD_FAILURE() << "accepted; expected an error mentioning '" << needle << "'";
    } catch (const Error &e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

// A member added to LightParams without a row in light_fields.def changes its size.
TEST(LightFields, EveryMemberHasARowAndEachRowItsOwnMember) {
    const auto fields = lightFields();
    EXPECT_EQ(sizeof(LightParams), fields.size() * sizeof(double));
    const LightParams defaults;
    EXPECT_EQ(defaults.alphaS, 0.8);  // (the documented defaults, dlls_light.h)
    EXPECT_EQ(defaults.textureRect, (Rect{0, 0, 100, 100}));
    EXPECT_EQ(defaults.ambient, 0.2);
    EXPECT_EQ(defaults.normalization, Normalization::Exact);
    for (size_t k = 0; k < fields.size(); ++k) {
        LightParams p;
        fields[k].set(p, 1);
        if (fields[k].defaultValue == 1) fields[k].set(p, 0);
        EXPECT_NE(p, defaults) << fields[k].name << " changes a member";
        for (size_t other = 0; other < fields.size(); ++other) {
            if (other == k) continue;
            EXPECT_EQ(fields[other].get(p), fields[other].defaultValue)
                << fields[k].name << " also changed " << fields[other].name;
        }
    }
}

TEST(LightParams, DefaultsAreValid) {
    EXPECT_NO_THROW(validateLightParams(LightParams{}));
    const Light light = Light::derive(LightParams{});
    EXPECT_EQ(light.gelHeight, kDefaultGelHeight);
    EXPECT_TRUE(light.emitterAtInfinity());
    EXPECT_FALSE(light.emitterHasArea());
}

TEST(LightParams, RejectsEveryValueOutOfItsDomainByName) {
    expectRejected([](LightParams &p) { p.alphaS = kNaN; },
                   "alpha_s must be a finite number, got nan");
    expectRejected([](LightParams &p) { p.alphaS = 0; }, "alpha_s must be in (0, 1], got 0");
    expectRejected([](LightParams &p) { p.alphaS = -0.5; }, "alpha_s must be in (0, 1], got -0.5");
    expectRejected([](LightParams &p) { p.alphaS = 1.0000001; }, "alpha_s must be in (0, 1]");
    expectRejected([](LightParams &p) { p.alphaS = 1e-12; }, "alpha_s below 1e-09");
    expectRejected([](LightParams &p) { p.alphaE = 1; }, "alpha_e must be in [0, 1), got 1");
    expectRejected([](LightParams &p) { p.alphaE = -1e-3; }, "alpha_e must be in [0, 1)");
    expectRejected([](LightParams &p) { p.alphaE = kInf; },
                   "alpha_e must be a finite number, got inf");
    expectRejected([](LightParams &p) { p.blurA = -1; }, "blur_a must be >= 0, got -1");
    expectRejected([](LightParams &p) { p.blurB = kNaN; }, "blur_b must be a finite number");
    expectRejected([](LightParams &p) { p.blurAngleDeg = kInf; }, "blur_angle_deg");
    expectRejected([](LightParams &p) { p.textureRect.width = 0; },
                   "texture_rect.width must be > 0, got 0");
    expectRejected([](LightParams &p) { p.textureRect.height = -3; },
                   "texture_rect.height must be > 0, got -3");
    expectRejected([](LightParams &p) { p.textureRect.x = kNaN; }, "texture_rect.x");
    expectRejected(
        [](LightParams &p) {
            p.textureRect = {1.5e308, 0, 1.5e308, 1};
        },
        "texture_rect.x must be at most 1e+15");
    // One length domain for validate and derive: subnormal and absurd sizes, blurs, gel
    // heights and intensities are refused here rather than by derive or as inf downstream.
    expectRejected([](LightParams &p) { p.textureRect.width = 4.9e-324; },
                   "texture_rect.width must be in [1e-12, 1e+12]");
    expectRejected([](LightParams &p) { p.textureRect.height = 1e13; },
                   "texture_rect.height must be in [1e-12, 1e+12]");
    expectRejected([](LightParams &p) { p.gelHeight = 5.5e-13; },
                   "gel_height must be in [1e-12, 1e+12]");
    expectRejected([](LightParams &p) { p.gelHeight = 1e300; }, "gel_height must be in");
    expectRejected([](LightParams &p) { p.blurA = 1e155; }, "blur_a must be at most 1e+12");
    expectRejected([](LightParams &p) { p.blurB = 1.7e308; }, "blur_b must be at most 1e+12");
    expectRejected([](LightParams &p) { p.intensity = 1e308; }, "intensity must be at most 1e+30");
    expectRejected([](LightParams &p) { p.shadowDir = {0, 0}; }, "shadow_dir must not be zero");
    expectRejected([](LightParams &p) { p.shadowDir = {kNaN, 1}; }, "shadow_dir.x");
    expectRejected([](LightParams &p) { p.gelHeight = -5; }, "gel_height must be >= 0, got -5");
    expectRejected([](LightParams &p) { p.intensity = 0; }, "intensity must be > 0, got 0");
    expectRejected([](LightParams &p) { p.ambient = 1.5; }, "ambient must be in [0, 1], got 1.5");
    expectRejected([](LightParams &p) { p.normalization = static_cast<Normalization>(7); },
                   "normalization");
}

// validate and derive accept the same lights: corners of the domain, drawn at random, all
// derive to finite geometry and a finite, positive normalization.
TEST(LightParams, EveryValidatedLightDerivesFinite) {
    std::mt19937 random(11);
    auto pick = [&](std::initializer_list<double> values) {
        std::uniform_int_distribution<size_t> index(0, values.size() - 1);
        return *(values.begin() + index(random));
    };
    for (int trial = 0; trial < 300; ++trial) {
        LightParams p;
        p.textureRect = {pick({-1e15, 0.0, 1e15}), pick({-1e15, 0.0, 1e15}),
                         pick({1e-12, 1.0, 1e12}), pick({1e-12, 1.0, 1e12})};
        p.alphaS = pick({1e-9, 0.5, 1.0});
        p.shadowDir = {pick({1.0, -1e-300}), pick({0.0, 1e300})};
        p.blurA = pick({0.0, 1e-12, 1.0, 1e12});
        p.blurB = pick({0.0, 1e-12, 1.0, 1e12});
        p.blurAngleDeg = pick({0.0, 33.0, 1e300});
        p.alphaE = pick({0.0, 1e-300, 0.5, 1 - 1e-16});
        p.gelHeight = pick({0.0, 1e-12, 1.0, 1e12});
        p.intensity = pick({1e-300, 1.0, 1e30});
        validateLightParams(p);
        try {
            const Light l = Light::derive(p);
            EXPECT_TRUE(std::isfinite(l.centerIrradiancePaper) && l.centerIrradiancePaper > 0);
            EXPECT_TRUE(std::isfinite(l.normalizationFactor));
        } catch (const Error &e) {
            // The one refusal derive may add: geometry beyond double precision, named.
            EXPECT_NE(std::string(e.what()).find("overflows double precision"), std::string::npos)
                << e.what();
        }
    }
}

TEST(LightParams, ZeroShadowDirectionIsFineOverhead) {
    LightParams p;
    p.shadowDir = {0, 0};
    p.alphaS = 1;
    const Light light = Light::derive(p);
    EXPECT_EQ(light.tanTheta, 0);
    EXPECT_EQ(light.omegaL.z, 1);
    EXPECT_EQ(light.gelCenter.x, light.textureCenter.x);
}

TEST(ShadowHandle, LengthAndAlphaSRoundTrip) {
    for (double h : {0.5, 10.0, 250.0}) {
        for (double l : {0.0, 1e-6, 0.3, 7.0, 1e3, 1e6}) {
            const double a = alphaSFromShadowLength(l, h);
            EXPECT_DOUBLE_EQ(a, h / std::sqrt(l * l + h * h));
            // alpha_s near 1 resolves shadow lengths only down to ~sqrt(2 eps) h.
            EXPECT_NEAR(shadowLengthFromAlphaS(a, h), l, 1e-9 * l + 3e-8 * h);
        }
    }
    EXPECT_EQ(alphaSFromShadowLength(0, 10), 1.0);
    // A handle dragged to the horizon clamps to the longest supported shadow.
    EXPECT_EQ(alphaSFromShadowLength(1e300, 1), kMinAlphaS);
    EXPECT_THROW(alphaSFromShadowLength(-1, 1), Error);
    EXPECT_THROW(alphaSFromShadowLength(1, 0), Error);
    EXPECT_THROW(alphaSFromShadowLength(kNaN, 1), Error);
    EXPECT_THROW(shadowLengthFromAlphaS(0, 1), Error);
    EXPECT_THROW(shadowLengthFromAlphaS(0.5, kInf), Error);
}

TEST(ShadowHandle, TanThetaIsAccurateNearOverhead) {
    // 1 - a^2 formed as (1 - a)(1 + a): no cancellation for a just below 1.
    const double a = 1 - 1e-12;
    const long double d = 1.0L - a;  // exact (Sterbenz)
    const long double expected = std::sqrt(d * (2 - d)) / a;
    EXPECT_NEAR(static_cast<double>(tanThetaFromAlphaS(a) / expected), 1, 1e-15);
}

}  // namespace
}  // namespace dlls
