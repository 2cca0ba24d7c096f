// Caches key by identity, never by address: a scene, object set or gel built where a freed one
// lived is a new one to every cache. The storage is recycled on purpose (an allocator may or
// may not hand the address back; these tests do not hope for it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/levels/quality_levels.h"
#include "render/scene_caches.h"
#include "render/state/render_state.h"
#include "test_scene.h"

// (GCC 12 reports the optional's payload as maybe uninitialized where it is constructed.)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace dlls {
namespace {

// One slot whose object is replaced in place: make() destroys the last one and builds the next
// at the same address, handing out non-owning pointers to it.
template <class T>
class Recycled {
  public:
    template <class... Args>
    std::shared_ptr<const T> make(Args &&...args) {
        slot_.reset();
        slot_.emplace(std::forward<Args>(args)...);
        return std::shared_ptr<const T>(&*slot_, [](const T *) {});
    }

  private:
    std::optional<T> slot_;
};

LightParams softSun() {
    LightParams p;
    p.textureRect = {0, 0, 160, 120};
    p.shadowDir = {1, 0.5};
    p.alphaS = 0.7;
    p.blurA = 2;
    p.blurB = 1;
    return p;
}

std::vector<float> render(const RenderInputs &in, Quality q, RenderState &state) {
    std::vector<float> e(size_t(in.window.x1 - in.window.x0) * (in.window.y1 - in.window.y0) * 3);
    WorkCounters work;
    renderLevel(state, in, q, e.data(), int64_t(in.window.x1 - in.window.x0) * 3, work);
    return e;
}

RenderInputs view() {
    RenderInputs in;
    in.light = Light::derive(softSun());
    in.grid = {{0, 0}, 1.0};
    in.window = {0, 0, 160, 120};
    in.threads = 2;
    in.seed = 3;
    return in;
}

TEST(CacheIdentity, AStateSeesTheObjectsBuiltAtAFreedSetsAddress) {
    // Scene A is rendered and freed; scene B's objects land at the same address. The kept
    // state must render B, as a fresh one does (keyed by address it kept A's shadows).
    const auto a =
        testing::sceneFrom("<rect x='30' y='30' width='40' height='30' data-height='20'/>");
    const auto b =
        testing::sceneFrom("<rect x='90' y='50' width='20' height='40' data-height='9'/>");
    for (Quality q : {Quality::Draft, Quality::Preview, Quality::Final}) {
        Recycled<OccluderSet> fine, coarse;
        RenderInputs in = view();
        in.occluders = fine.make(*a, 1.0, q >= Quality::Final);
        in.coarseOccluders = coarse.make(*a, 0.5, false);
        const OccluderSet *address = in.occluders.get();
        RenderState kept;
        render(in, q, kept);
        in.occluders = fine.make(*b, 1.0, q >= Quality::Final);
        in.coarseOccluders = coarse.make(*b, 0.5, false);
        ASSERT_EQ(in.occluders.get(), address);
        RenderState fresh;
        const std::vector<float> again = render(in, q, kept), first = render(in, q, fresh);
        EXPECT_EQ(std::memcmp(again.data(), first.data(), again.size() * 4), 0) << int(q);
    }
}

TEST(CacheIdentity, AStateSeesTheGelBuiltAtAFreedGelsAddress) {
    const auto scene =
        testing::sceneFrom("<rect x='30' y='30' width='40' height='30' data-height='20'/>");
    Recycled<Gel> gels;
    RenderInputs in = view();
    in.occluders = std::make_shared<OccluderSet>(*scene, 1.0);
    in.coarseOccluders = std::make_shared<OccluderSet>(*scene, 0.5);
    in.gel = gels.make(2, 1, std::vector<float>{1, 0.2f, 0.2f, 0.2f, 0.2f, 1});
    const Gel *address = in.gel.get();
    RenderState kept;
    render(in, Quality::Preview, kept);
    in.gel = gels.make(2, 1, std::vector<float>{0.2f, 1, 0.2f, 1, 1, 0.2f});
    ASSERT_EQ(in.gel.get(), address);
    RenderState fresh;
    const std::vector<float> again = render(in, Quality::Preview, kept),
                             first = render(in, Quality::Preview, fresh);
    EXPECT_EQ(std::memcmp(again.data(), first.data(), again.size() * 4), 0);
}

TEST(CacheIdentity, DerivedSetsFollowTheirSourceNotItsAddress) {
    // A channel (or subset) of a set freed and rebuilt at its address is derived anew.
    const auto scene = testing::sceneFrom(
        "<rect x='30' y='30' width='40' height='30' data-height='20' "
        "data-transmittance='#ff9040'/><rect x='90' y='50' width='20' height='20' "
        "data-height='9'/>");
    const SceneCaches caches(scene);
    Recycled<OccluderSet> sets;
    const std::vector<bool> second{false, true};
    auto set = sets.make(*scene, 1.0, false);
    EXPECT_EQ(caches.channelOccluders(set, 1)->maskScale(), 1.0);
    EXPECT_EQ(caches.subsetOccluders(set, second)->maskScale(), 1.0);
    set = sets.make(*scene, 2.0, false);
    EXPECT_EQ(caches.channelOccluders(set, 1)->maskScale(), 2.0);
    EXPECT_EQ(caches.subsetOccluders(set, second)->maskScale(), 2.0);
}

TEST(CacheIdentity, MaskSetsPerZoomAreBoundedAndEvicted) {
    // A zooming host asks for masks at ever new scales: the caches keep the most recent few
    // (each a full set of masks), not every zoom's (1800 frames had grown a host to 3.7 GB).
    const auto scene =
        testing::sceneFrom("<rect x='30' y='30' width='40' height='30' data-height='20'/>");
    const SceneCaches caches(scene);
    WorkCounters work;
    std::weak_ptr<const OccluderSet> first = caches.occluders(1.0, false, work);
    std::vector<std::weak_ptr<const OccluderSet>> recent;
    for (size_t k = 1; k <= SceneCaches::kMaskSets; ++k)
        recent.push_back(caches.occluders(1.0 + 0.25 * double(k), false, work));
    EXPECT_TRUE(first.expired());
    for (const auto &set : recent) EXPECT_FALSE(set.expired());
    // What is kept is reused; what was evicted is built again.
    WorkCounters again;
    caches.occluders(1.0 + 0.25 * double(SceneCaches::kMaskSets), false, again);
    EXPECT_EQ(again.rasterizations, 0u);
    caches.occluders(1.0, false, again);
    EXPECT_EQ(again.rasterizations, scene->objects().size());
}

}  // namespace
}  // namespace dlls

namespace dlls {
namespace {

// A view's regions are drawn once for all the masks its lights need (from its second mask on)
// and composited as Cairo draws them: the same coverage as drawing them again, within Cairo's
// rounding of an antialiased edge.
TEST(RegionCoverage, ComposedRegionsCoverAsDrawnOnes) {
    std::string body = "<rect width='160' height='120' fill='#fff'/>";
    for (int k = 0; k < 40; ++k)
        body += "<circle cx='" + std::to_string(8 + 3.7 * k) + "' cy='" +
                std::to_string(20 + (k % 7) * 13.3) + "' r='" + std::to_string(4 + k % 5) +
                "' fill='#8a8' data-receives='l" + std::to_string(k % 3) + "'/>";
    body += "<rect x='50.5' y='40.25' width='30' height='20' data-height='4'/>";
    const auto scene = testing::sceneFrom(body);
    const PixelGrid grid{{0, 0}, 1.5};
    const TileWindow window{7, 5, 230, 170};
    const std::vector<bool> objects{true};
    auto mask = [](int skip) {
        std::vector<bool> r(40);
        for (int k = 0; k < 40; ++k) r[size_t(k)] = k % 3 != skip;
        return r;
    };
    const SceneCaches shared(scene);
    shared.coverage(grid, window, objects, mask(0));  // the view's first mask: drawn
    for (int skip : {1, 2}) {
        const auto composed = shared.coverage(grid, window, objects, mask(skip));
        const SceneCaches fresh(scene);
        const auto drawn = fresh.coverage(grid, window, objects, mask(skip));
        ASSERT_EQ(composed->size(), drawn->size());
        double worst = 0, total = 0;
        for (size_t p = 0; p < drawn->size(); ++p) {
            worst = std::max(worst, double(std::abs((*composed)[p] - (*drawn)[p])));
            total += (*drawn)[p];
        }
        EXPECT_LE(worst, 6 / 255.0) << skip;
        EXPECT_GT(total, 1000) << skip;  // (the regions do cover something)
    }
}

}  // namespace
}  // namespace dlls
