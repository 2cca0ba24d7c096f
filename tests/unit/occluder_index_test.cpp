// The bin index that picks which objects a bundle of shadow rays can reach: against a brute
// force over every object (segments sampled densely in height), and the transmittance of many
// objects through it against the single-ray scan of every object, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <vector>

#include "scene/occluder_index.h"
#include "scene/occluders.h"
#include "test_scene.h"

namespace dlls {
namespace {

using testing::sceneFrom;

bool overlaps(const Rect &r, double x0, double x1, double y0, double y1) {
    return !(x1 < r.x || x0 > r.x + r.width || y1 < r.y || y0 > r.y + r.height);
}

// The objects some ray of the bundle meets, by brute force: the bundle's box at 2001 heights.
std::vector<uint32_t> bruteForce(const std::vector<Rect> &bounds, Point2 pMin, Point2 pMax,
                                 Vector2 sMin, Vector2 sMax, double zMax) {
    std::vector<uint32_t> hit;
    for (size_t k = 0; k < bounds.size(); ++k)
        for (int step = 0; step <= 2000; ++step) {
            const double z = zMax * step / 2000;
            if (overlaps(bounds[k], pMin.x + z * std::min(sMin.x, sMax.x),
                         pMax.x + z * std::max(sMin.x, sMax.x), pMin.y + z * std::min(sMin.y, sMax.y),
                         pMax.y + z * std::max(sMin.y, sMax.y))) {
                hit.push_back(uint32_t(k));
                break;
            }
        }
    return hit;
}

TEST(OccluderIndex, ListsEveryObjectABundleMeetsSortedOnce) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> position(0, 1000), size(0.5, 30), slope(-4, 4),
        spread(0, 3);
    std::vector<Rect> bounds;
    for (int k = 0; k < 1500; ++k) bounds.push_back({position(random), position(random),
                                                     size(random), size(random)});
    bounds.push_back({-200, 400, 1500, 20});  // one long object across many bins
    const OccluderIndex index(bounds);
    EXPECT_GT(index.bins(), 100u);
    EXPECT_LT(index.entries(), 12 * bounds.size());  // a few bins per object, not all of them
    size_t listed = 0, met = 0;
    for (int round = 0; round < 300; ++round) {
        const Point2 pMin{position(random), position(random)};
        const Point2 pMax{pMin.x + spread(random), pMin.y + spread(random)};
        Vector2 sMin{slope(random), slope(random)};
        // Long, grazing shadows now and then (alpha_s small: slopes of hundreds of units).
        if (round % 10 == 0) sMin = sMin * 60.0;
        const Vector2 sMax{sMin.x + spread(random) * 0.1, sMin.y + spread(random) * 0.1};
        const double zMax = 12;
        std::vector<uint32_t> found;
        ASSERT_TRUE(index.query(pMin, pMax, sMin, sMax, zMax, found));
        EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
        EXPECT_EQ(std::adjacent_find(found.begin(), found.end()), found.end());
        const std::vector<uint32_t> truth = bruteForce(bounds, pMin, pMax, sMin, sMax, zMax);
        EXPECT_TRUE(std::includes(found.begin(), found.end(), truth.begin(), truth.end()))
            << "round " << round;
        listed += found.size();
        met += truth.size();
    }
    // The bins cull: far fewer objects listed than there are, within a few times what rays meet.
    EXPECT_LT(listed, 300 * bounds.size() / 20);
    EXPECT_LT(listed, 6 * met + 300 * 8);
}

TEST(OccluderIndex, UnboundedOrEmptyQueries) {
    const OccluderIndex index({{0, 0, 10, 10}, {20, 0, 10, 10}});
    std::vector<uint32_t> found;
    EXPECT_TRUE(index.query({5, 5}, {5, 5}, {0, 0}, {0, 0}, 0, found));  // nothing above
    EXPECT_TRUE(found.empty());
    EXPECT_FALSE(index.query({5, 5}, {5, 5}, {1e308, 0}, {INFINITY, 0}, 1, found));
    EXPECT_FALSE(index.query({NAN, 5}, {5, 5}, {0, 0}, {0, 0}, 1, found));
    EXPECT_TRUE(index.query({5, 5}, {5, 5}, {0, 0}, {0, 0}, 1, found));
    EXPECT_EQ(found, std::vector<uint32_t>{0});
    EXPECT_TRUE(OccluderIndex(std::vector<Rect>{}).query({5, 5}, {5, 5}, {1, 1}, {1, 1}, 1, found));
}

TEST(OccluderIndex, ManyObjectsTransmitAsTheScanOfEveryObject) {
    // 400 objects (opaque, translucent, floating): far more than any bundle reaches.
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> position(0, 400), size(2, 12), height(1, 15),
        unit(0, 1);
    std::ostringstream svg;
    for (int k = 0; k < 400; ++k) {
        svg << "<rect x='" << position(random) << "' y='" << position(random) << "' width='"
            << size(random) << "' height='" << size(random) << "' data-height='" << height(random)
            << "'";
        if (k % 3 == 1) svg << " opacity='0.5'";
        if (k % 5 == 2) svg << " data-elevation='4'";
        svg << "/>";
    }
    const auto scene = sceneFrom(svg.str(), 420, 420);
    const OccluderSet set(*scene, 1.0);
    ASSERT_EQ(set.occluders().size(), 400u);
    std::uniform_real_distribution<double> slope(-3, 3);
    OccluderCandidates reach;
    size_t reached = 0, shadowed = 0;
    for (int round = 0; round < 400; ++round) {
        const Point2 centre{position(random), position(random)};
        const Vector2 s{slope(random), slope(random)};
        std::vector<double> x(16), y(16), sx(16), sy(16), v(16);
        std::array<bool, 16> active;
        active.fill(true);
        for (size_t k = 0; k < 16; ++k) {
            x[k] = centre.x + unit(random);
            y[k] = centre.y + unit(random);
            sx[k] = s.x + 0.05 * unit(random);
            sy[k] = s.y + 0.05 * unit(random);
        }
        const auto [xMin, xMax] = std::minmax_element(x.begin(), x.end());
        const auto [yMin, yMax] = std::minmax_element(y.begin(), y.end());
        const auto [sxMin, sxMax] = std::minmax_element(sx.begin(), sx.end());
        const auto [syMin, syMax] = std::minmax_element(sy.begin(), sy.end());
        const double receiverHeight = round % 4 == 0 ? 3.0 : 0.0;
        set.candidates({*xMin, *yMin}, {*xMax, *yMax}, {*sxMin, *syMin}, {*sxMax, *syMax},
                       receiverHeight, reach);
        ASSERT_FALSE(reach.all);
        reached += reach.index.size();
        set.transmittance(16, {x.data(), y.data(), sx.data(), sy.data(), active.data()},
                          receiverHeight, reach, v.data());
        for (size_t k = 0; k < 16; ++k) {
            EXPECT_EQ(v[k], set.transmittance({x[k], y[k]}, {sx[k], sy[k]}, receiverHeight));
            shadowed += v[k] < 1;
        }
    }
    EXPECT_LT(reached, 400u * 40);  // a bundle reaches tens of objects, not 400
    EXPECT_GT(shadowed, 200u);      // and the scene does shadow
}

}  // namespace
}  // namespace dlls
