// SPDX-License-Identifier: MIT
// Several packs in one map: the sample cut into two boxes at its middle longitude (as
// `loamap-pack --bbox` cuts an input) and shown together matches the pack of the whole city
// from the same geodetic camera, no building is in both halves, and none is lost. Real data:
// the sample (© OpenStreetMap contributors, ODbL).
#include "RenderHarness.h"
#include "TestPacks.h"
#include "io/OsmReader.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <set>

using namespace loamap;

namespace {

constexpr int W = 320, H = 240;

class RegionsGLTest : public test::GlTest {};

std::shared_ptr<const pack::PackReader> monacoIn(std::array<double, 4> bbox) {
    prep::Settings s;
    s.bboxDeg = bbox;
    auto d = prep::readOsm(std::string(LOAMAP_TEST_DATA_DIR) + "/osm/monaco-latest.osm.pbf", s);
    EXPECT_TRUE(d) << d.error().describe();
    return d ? test::packFrom(std::move(*d), s) : nullptr;
}

std::set<std::int64_t> buildingOsmIds(const pack::Manifest &m) {
    std::set<std::int64_t> ids;
    for (const pack::Feature &f : m.features)
        if (f.kind == pack::FeatureKind::Building || f.kind == pack::FeatureKind::Landmark)
            ids.insert(f.osmId);
    return ids;
}

// Pixels whose colour differs by more than 48 in a channel.
double shareDiffering(const std::vector<std::uint8_t> &a, const std::vector<std::uint8_t> &b) {
    int n = 0;
    for (std::size_t i = 0; i < a.size(); i += 4)
        n += std::abs(a[i] - b[i]) > 48 || std::abs(a[i + 1] - b[i + 1]) > 48 ||
             std::abs(a[i + 2] - b[i + 2]) > 48;
    return double(n) / double(a.size() / 4);
}

Camera at(const pack::Manifest &m, double latDeg, double lonDeg, double distanceM) {
    const glm::dvec3 p = geodeticToEnu(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM, latDeg,
                                       lonDeg, m.origin.heightM);
    return Camera::lookAt(glm::dvec3(p.x, p.y, 0.0), distanceM, 50.0, 20.0);
}

} // namespace

TEST_F(RegionsGLTest, TwoNeighbouringPacksShowWhatTheWholeCityShows) {
    tools::Headless *h = target(W, H);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const double cut = o.lonDeg; // the middle of the city's buildings
    const auto west = monacoIn({o.lonDeg - 1.0, o.latDeg - 1.0, cut, o.latDeg + 1.0});
    const auto east = monacoIn({cut, o.latDeg - 1.0, o.lonDeg + 1.0, o.latDeg + 1.0});
    ASSERT_TRUE(west && east);

    // The rule: a building belongs to the box holding its centre; none twice, none lost.
    const auto w = buildingOsmIds(west->manifest()), e = buildingOsmIds(east->manifest()),
               all = buildingOsmIds(whole->manifest());
    std::vector<std::int64_t> both;
    std::set_intersection(w.begin(), w.end(), e.begin(), e.end(), std::back_inserter(both));
    EXPECT_TRUE(both.empty()) << both.size() << " buildings in both packs";
    EXPECT_GT(w.size(), 100u);
    EXPECT_GT(e.size(), 100u);
    EXPECT_EQ(w.size() + e.size(), all.size());

    MapOptions opts;
    opts.labels.enabled = false; // placed per pack: compared below on the scene alone
    auto one = MapRenderer::create(whole, opts);
    auto two = MapRenderer::create(west, opts);
    ASSERT_TRUE(one && two);
    ASSERT_TRUE((*two)->addPack(east));
    EXPECT_EQ((*two)->packCount(), 2u);
    // Near the cut (the buildings of both packs in view) and from further out.
    for (const double distance : {500.0, 1500.0}) {
        (*one)->setCamera(at(whole->manifest(), o.latDeg, cut, distance));
        (*two)->setCamera(at(west->manifest(), o.latDeg, cut, distance));
        h->context.bindTarget();
        loamap::testing::inspect(**one).renderSettled(W, H);
        const std::vector<std::uint8_t> a = h->context.readRgba();
        h->context.bindTarget();
        const FrameStats st = loamap::testing::inspect(**two).renderSettled(W, H);
        const std::vector<std::uint8_t> b = h->context.readRgba();
        EXPECT_TRUE(st.complete);
        // Tolerance: the cells next to the cut are bounded by it in each half, so the blocks
        // and roads there are generalized a little differently; the buildings are the same.
        const double differ = shareDiffering(a, b);
        EXPECT_LT(differ, 0.04) << "at " << distance << " m";
        test::saveOutput("regions_whole_" + std::to_string(int(distance)), {W, H, a});
        test::saveOutput("regions_two_" + std::to_string(int(distance)), {W, H, b});
    }
    // Picks name the pack drawn under the pixel: across the frame both packs' buildings are hit,
    // and each hit's record is the building of that OSM id in that pack.
    std::set<std::uint32_t> packsHit;
    for (int y = H / 4; y < H; y += H / 8)
        for (int x = W / 8; x < W; x += W / 8) {
            const Hit hit = (*two)->hit(x, y, W, H);
            if (hit.kind != HitKind::Feature) continue;
            packsHit.insert(hit.pack);
            const auto info = (*two)->featureInfo(hit.id, hit.pack);
            ASSERT_TRUE(info) << "pack " << hit.pack << " id " << hit.id;
            if (info->kind == "building") {
                EXPECT_TRUE((hit.pack == 0 ? w : e).count(info->osmId)) << info->osmId;
            }
        }
    EXPECT_EQ(packsHit, (std::set<std::uint32_t>{0, 1}));
    EXPECT_FALSE((*two)->featureInfo(1, 2));

    // Routes cross the cut: the joined network routes from the west pack to the east pack as
    // the whole city's network does (the same roads, up to the node grid), and the route draws.
    const pack::RoadNetwork &net = (*two)->roadNetwork();
    EXPECT_GT(net.roads.size(), west->manifest().roads.roads.size());
    const auto toWhole = [&](const pack::Manifest &m, glm::dvec2 p) {
        const glm::dvec3 g =
            enuToGeodetic(m.origin.latDeg, m.origin.lonDeg, m.origin.heightM, glm::dvec3(p, 0.0));
        const glm::dvec3 q = geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, g.x, g.y, g.z);
        return glm::dvec2(q);
    };
    const auto fromWhole = [&](glm::dvec2 p) { // the whole pack's metres to the west pack's
        const glm::dvec3 g = enuToGeodetic(o.latDeg, o.lonDeg, o.heightM, glm::dvec3(p, 0.0));
        const auto &w0 = west->manifest().origin;
        return glm::dvec2(geodeticToEnu(w0.latDeg, w0.lonDeg, w0.heightM, g.x, g.y, g.z));
    };
    int crossing = 0;
    for (const auto &[a, b] : {std::pair{glm::dvec2(-600.0, -300.0), glm::dvec2(500.0, 400.0)},
                               std::pair{glm::dvec2(-400.0, 600.0), glm::dvec2(300.0, -500.0)}}) {
        const auto whole1 = shortestRoute(whole->manifest().roads, a, b);
        const auto split1 = shortestRoute(net, fromWhole(a), fromWhole(b));
        ASSERT_TRUE(whole1) << whole1.error().describe();
        ASSERT_TRUE(split1) << split1.error().describe();
        EXPECT_NEAR(split1->lengthM, whole1->lengthM, 0.03 * whole1->lengthM);
        bool west0 = false, east0 = false; // the route visits both sides of the cut
        for (const glm::dvec2 &p : split1->pointsM)
            (toWhole(west->manifest(), p).x < 0.0 ? west0 : east0) = true;
        crossing += west0 && east0;
        EXPECT_TRUE((*two)->setRoute(split1->pointsM));
    }
    EXPECT_EQ(crossing, 2);
    (*two)->clearRoute();

    // Without the east pack the frame loses what stands east of the cut.
    const std::vector<std::uint8_t> both2 = h->context.readRgba();
    ASSERT_TRUE((*two)->removePack(1));
    EXPECT_FALSE((*two)->removePack(1));
    EXPECT_EQ((*two)->packCount(), 1u);
    h->context.bindTarget();
    loamap::testing::inspect(**two).renderSettled(W, H);
    EXPECT_GT(shareDiffering(both2, h->context.readRgba()), 0.05);
}
