// The height fields of shaped tops (scene/relief.h) and the profile grammar
// (scene/height_profile.h), against brute force and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scene/height_profile.h"
#include "scene/relief.h"

namespace dlls {
namespace {

TEST(DistanceTransform, IsTheBruteForceDistanceToTheNearestOutsideCentre) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 20; ++trial) {
        const int w = 5 + int(random() % 40), h = 5 + int(random() % 40);
        std::vector<unsigned char> inside(size_t(w) * h);
        for (auto &c : inside) c = random() % 5 != 0;  // mostly inside, scattered holes
        const std::vector<float> d = distanceToOutside(inside, w, h);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                // Cells beyond the grid are outside: the nearest is at most the border's.
                double best = std::min({i + 1.0, j + 1.0, double(w - i), double(h - j)});
                for (int b = 0; b < h; ++b)
                    for (int a = 0; a < w; ++a)
                        if (!inside[size_t(b) * w + a])
                            best = std::min(best, std::hypot(a - i, b - j));
                if (!inside[size_t(j) * w + i]) best = 0;
                ASSERT_NEAR(d[size_t(j) * w + i], best, 1e-5) << trial << " " << i << " " << j;
            }
    }
}

TEST(ReliefField, ADomeOverADiscIsAHemisphereAndAPlaneIsExact) {
    // A disc of radius 20 sampled at 8 cells per unit: the dome's height at radius r is
    // sqrt(R^2 - r^2) within the grid's half cell of distance.
    const double scale = 8;
    const Rect bounds{-21, -21, 42, 42};
    HeightProfile dome;
    dome.kind = ProfileKind::Dome;
    const Relief cap(dome, 0, 20, bounds, scale,
                     [](Point2 p) { return p.x * p.x + p.y * p.y <= 400; });
    for (const double r : {0.0, 5.0, 10.0, 14.0})
        for (const double a : {0.0, 1.0, 2.5}) {
            const Point2 p{r * std::cos(a), r * std::sin(a)};
            EXPECT_NEAR(cap.heightAt(p), std::sqrt(400 - r * r), 0.2) << r << " " << a;
            const Vector2 g = cap.gradientAt(p);
            const double z = std::sqrt(400 - r * r);
            EXPECT_NEAR(g.x, -p.x / z, 0.05) << r << " " << a;
            EXPECT_NEAR(g.y, -p.y / z, 0.05) << r << " " << a;
        }
    HeightProfile plane;
    ASSERT_TRUE([&] {
        std::string why;
        return parseProfile("plane 0.5 90", plane, why);
    }());
    const Relief tilt(plane, 2, 4, {0, 0, 10, 20}, 1, [](Point2) { return true; });
    EXPECT_NEAR(tilt.heightAt({5, 10}), 6, 1e-12);  // the centre: elevation + height
    EXPECT_NEAR(tilt.heightAt({5, 14}), 8, 1e-12);  // rising toward +y
    EXPECT_NEAR(tilt.heightAt({5, 0}), 2 + std::max(0.0, -1.0), 1e-12);  // met its base
    EXPECT_NEAR(tilt.gradientAt({5, 14}).y, 0.5, 1e-12);
    EXPECT_EQ(tilt.gradientAt({5, 0}).y, 0);
}

TEST(HeightProfileText, ParsesFormatsAndRefuses) {
    for (const char *text : {"flat", "dome", "bevel 2.5", "round 0.125", "plane 0.25 -30"}) {
        HeightProfile p;
        std::string why;
        ASSERT_TRUE(parseProfile(text, p, why)) << text << ": " << why;
        EXPECT_EQ(formatProfile(p), text);
    }
    HeightProfile p;
    std::string why;
    EXPECT_TRUE(parseProfile("  bevel,3 ", p, why));
    EXPECT_EQ(p.width, 3);
    for (const char *bad : {"", "bevel", "bevel 0", "round -1", "round inf", "dome 1", "plane 1",
                            "plane -1 0", "plane 1 nan", "cone", "bevel 1 2"}) {
        EXPECT_FALSE(parseProfile(bad, p, why)) << bad;
        EXPECT_FALSE(why.empty());
    }
    // The fractions: straight, rounded, ends.
    EXPECT_DOUBLE_EQ(profileFraction(ProfileKind::Bevel, 1, 4), 0.25);
    EXPECT_DOUBLE_EQ(profileFraction(ProfileKind::Round, 4, 4), 1);
    EXPECT_NEAR(profileFraction(ProfileKind::Round, 1, 4), std::sqrt(1 - 0.75 * 0.75), 1e-15);
    EXPECT_EQ(profileFraction(ProfileKind::Bevel, 0, 4), 0);
    EXPECT_EQ(profileFraction(ProfileKind::Bevel, 9, 4), 1);
}

}  // namespace
}  // namespace dlls
