// SPDX-License-Identifier: MIT
// Several packs in one map: the sample cut into two boxes at its middle longitude (as
// `loamap-pack --bbox` cuts an input) and shown together matches the pack of the whole city
// from the same geodetic camera, no building is in both halves, and none is lost. Real data:
// the sample (© OpenStreetMap contributors, ODbL).
#include "RegionPacks.h"
#include "RenderHarness.h"
#include "TestPacks.h"

#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>

#include <gtest/gtest.h>

#include <set>

using namespace loamap;
using loamap::test::at;
using loamap::test::carried;
using loamap::test::halves;

namespace {

constexpr int W = 320, H = 240;

class RegionsGLTest : public test::GlTest {};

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

bool overlap(const std::array<float, 4> &a, const std::array<float, 4> &b) {
    return a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
}

// The whole city's renderer and the halves' (the west pack with the east one added), labels
// and landmarks off: the comparison is of the packs' geometry.
struct WholeAndHalves {
    std::unique_ptr<MapRenderer> one, two;
};
WholeAndHalves wholeAndHalves() {
    const auto &[west, east] = halves();
    MapOptions opts;
    opts.labels.enabled = false;
    opts.landmarks.enabled = false;
    auto one = MapRenderer::create(test::monaco(), opts);
    auto two = MapRenderer::create(west, opts);
    EXPECT_TRUE(one && two);
    if (!one || !two) return {};
    EXPECT_TRUE((*two)->addPack(east));
    return {std::move(*one), std::move(*two)};
}

} // namespace

TEST_F(RegionsGLTest, TwoNeighbouringPacksShowWhatTheWholeCityShows) {
    tools::Headless *h = target(W, H);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const double cut = o.lonDeg; // the middle of the city's buildings
    const auto &[west, east] = halves();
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
    // Each box's extent is the whole input's within the box: both reach the whole city's
    // north and south edges (the east half's buildings stop short of the south one) and meet
    // at the cut.
    const auto &wb = west->manifest().origin.boundsM, &eb = east->manifest().origin.boundsM,
               &ab = whole->manifest().origin.boundsM;
    for (const auto &[m, b] : {std::pair{&west->manifest(), wb}, std::pair{&east->manifest(), eb}})
        for (const double y : {b[1], b[3]}) {
            const glm::dvec2 q =
                test::carried(*m, whole->manifest(), glm::dvec2(0.5 * (b[0] + b[2]), y));
            EXPECT_NEAR(q.y, y == b[1] ? ab[1] : ab[3], 3.0)
                << (m == &west->manifest() ? "west" : "east");
        }
    EXPECT_NEAR(test::carried(west->manifest(), whole->manifest(), glm::dvec2(wb[0], 0.0)).x, ab[0],
                3.0);
    EXPECT_NEAR(test::carried(east->manifest(), whole->manifest(), glm::dvec2(eb[2], 0.0)).x, ab[2],
                3.0);

    MapOptions opts;
    opts.labels.enabled = false; // compared below on the scene alone
    // Landmarks are enhanced per pack (each pack's hierarchy), and their displacement settles
    // frame by frame: off, so the comparison is of the packs' geometry.
    opts.landmarks.enabled = false;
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
        // Tolerance: each half derives its LOA ranges from what it reads (its box and the
        // context beyond it), and a cell larger than that context is each half's own part; the
        // buildings are the same.
        const double differ = shareDiffering(a, b);
        EXPECT_LT(differ, 0.04) << "at " << distance << " m";
        test::saveOutput("regions_whole_" + std::to_string(int(distance)), {W, H, a});
        test::saveOutput("regions_two_" + std::to_string(int(distance)), {W, H, b});
    }
    // Along the cut the two packs' surfaces overlap (kCutOverlapM): no hairline of the
    // background between them. Looking north, low, over the harbour and the park at the cut, at
    // 800 x 600 (the gap of surfaces that only meet is under a pixel): no pixel on the cut's
    // column stands out from the pixels 3 px either side of it while those two agree (what a
    // one-pixel seam does; the few edges of blocks and buildings that cross it do not).
    {
        constexpr int BW = 800, BH = 600;
        tools::Headless *big = target(BW, BH);
        const pack::Origin &wo = west->manifest().origin;
        const glm::dvec3 c =
            geodeticToEnu(wo.latDeg, wo.lonDeg, wo.heightM, o.latDeg - 0.0044, cut, wo.heightM);
        (*two)->setCamera(Camera::lookAt(glm::dvec3(c.x, c.y, 0.0), 600.0, 20.0, 0.0));
        big->context.bindTarget();
        loamap::testing::inspect(**two).renderSettled(BW, BH);
        const std::vector<std::uint8_t> img = big->context.readRgba();
        test::saveOutput("regions_cut_low", {BW, BH, img});
        const auto px = [&](int x, int y) { return &img[(std::size_t(y) * BW + x) * 4]; };
        const auto apart = [](const std::uint8_t *p, const std::uint8_t *q) {
            return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
        };
        const int x0 = int((*two)->camera().projectToPixel(glm::dvec3(c.x, c.y, 0.0), BW, BH).x);
        int seam = 0;
        for (int y = 0; y < BH; ++y)
            for (int x = x0 - 1; x <= x0 + 1; ++x)
                seam +=
                    apart(px(x - 3, y), px(x + 3, y)) < 12 && apart(px(x, y), px(x - 3, y)) > 36;
        EXPECT_LT(seam, BH / 20) << "a seam along the cut (" << seam << " of " << BH << " rows)";
        h = target(W, H);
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

// What the first pack holds for the whole frame reaches the other pack too: labels are placed
// once across both (none overlap at the cut, one corner lists the notices), a lens shows its
// LOA in the east pack as in the whole city, the user's position and the ground are found east
// of the cut, and a pick there names the east pack's feature with its footprint in the first
// pack's frame.
TEST_F(RegionsGLTest, LabelsLensesAndTheUserAcrossTheCut) {
    tools::Headless *h = target(W, H);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const auto &[west, east] = halves();
    ASSERT_TRUE(west && east);
    const pack::Manifest &wm = west->manifest();
    MapOptions opts;
    opts.landmarks.enabled = false;
    auto one = MapRenderer::create(whole, opts);
    auto two = MapRenderer::create(west, opts);
    ASSERT_TRUE(one && two);
    ASSERT_TRUE((*two)->addPack(east));
    const Camera near = at(wm, o.latDeg, o.lonDeg, 700.0);
    (*two)->setCamera(near);
    h->context.bindTarget();
    loamap::testing::inspect(**two).renderSettled(W, H);

    // Labels: both packs place some, no glyph of one lies on a glyph of the other.
    const auto labels = loamap::testing::inspect(**two).drawnLabels();
    std::array<int, 2> placed{};
    for (const auto &l : labels)
        ++placed[l.pack];
    EXPECT_GT(placed[0], 0);
    EXPECT_GT(placed[1], 0);
    int clashes = 0;
    for (const auto &a : labels)
        for (const auto &b : labels)
            if (a.pack == 0 && b.pack == 1)
                for (const auto &ga : a.glyphsPx)
                    for (const auto &gb : b.glyphsPx)
                        clashes += overlap(ga, gb);
    EXPECT_EQ(clashes, 0) << "glyphs of the two packs on one another";
    EXPECT_GT(loamap::testing::inspect(**two).attributionPx()[2], 0.0f);
    EXPECT_EQ((*two)->attribution(), whole->manifest().attribution); // one source: listed once

    // A lens east of the cut (full detail, LOA 0) changes the east pack's picture as it changes
    // the whole city's.
    MapOptions far = opts;
    far.labels.enabled = false;
    ASSERT_TRUE((*one)->setOptions(far) && (*two)->setOptions(far));
    const glm::dvec2 eastPoint(250.0, 0.0); // whole pack's metres: east of the cut
    (*one)->setCamera(at(whole->manifest(), o.latDeg, o.lonDeg, 1500.0));
    (*two)->setCamera(at(wm, o.latDeg, o.lonDeg, 1500.0));
    std::vector<std::uint8_t> plain[2], lensed[2];
    for (int pass = 0; pass < 2; ++pass)
        for (int k = 0; k < 2; ++k) {
            MapRenderer &m = k == 0 ? **one : **two;
            if (pass == 1) {
                GeneralizationLens lens;
                lens.centreM = k == 0 ? eastPoint : carried(whole->manifest(), wm, eastPoint);
                lens.radiusM = 200.0, lens.loa = 0;
                ASSERT_TRUE(m.addLens(lens));
            }
            h->context.bindTarget();
            loamap::testing::inspect(m).renderSettled(W, H);
            (pass == 0 ? plain : lensed)[k] = h->context.readRgba();
        }
    const double changedWhole = shareDiffering(plain[0], lensed[0]),
                 changedTwo = shareDiffering(plain[1], lensed[1]);
    EXPECT_GT(changedWhole, 0.005);
    EXPECT_GT(changedTwo, 0.5 * changedWhole) << "the lens reaches the east pack";
    EXPECT_LT(shareDiffering(lensed[0], lensed[1]), 0.04);
    test::saveOutput("regions_lens_two", {W, H, lensed[1]});

    // The user east of the cut: drawn there (not held at the west pack's edge), hit there, on
    // the east pack's ground.
    Location fix;
    const glm::dvec3 g = enuToGeodetic(o.latDeg, o.lonDeg, o.heightM, glm::dvec3(eastPoint, 0.0));
    fix.latDeg = g.x, fix.lonDeg = g.y, fix.headingDeg = 90.0;
    ASSERT_TRUE((*two)->setLocation(fix));
    const glm::dvec2 userM = carried(whole->manifest(), wm, eastPoint);
    EXPECT_GT(userM.x, wm.origin.boundsM[2]) << "the point is beyond the west pack";
    EXPECT_NEAR((*two)->groundHeight(userM),
                (*one)->groundHeight(eastPoint) +
                    (whole->manifest().origin.heightM - wm.origin.heightM),
                1.0);
    h->context.bindTarget();
    loamap::testing::inspect(**two).renderSettled(W, H);
    const glm::dvec3 px =
        (*two)->camera().projectToPixel(glm::dvec3(userM, (*two)->groundHeight(userM)), W, H);
    EXPECT_EQ((*two)->hit(int(px.x), int(px.y), W, H).kind, HitKind::Location);
    (*two)->clearLocation();

    // A pick east of the cut: the east pack's building, its footprint around the picked point.
    int found = 0;
    for (int y = H / 4; y < H && !found; y += 6)
        for (int x = W / 2; x < W && !found; x += 6) {
            const Hit hit = (*two)->hit(x, y, W, H);
            if (hit.kind != HitKind::Feature || hit.pack != 1) continue;
            const auto info = (*two)->featureInfo(hit.id, 1);
            ASSERT_TRUE(info);
            if (info->kind != "building") continue;
            const auto &b = info->boundsM;
            const glm::dvec3 centre(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
            const glm::dvec3 q =
                enuToGeodetic(wm.origin.latDeg, wm.origin.lonDeg, wm.origin.heightM, centre);
            EXPECT_NEAR(q.x, info->latDeg, 1e-5);
            EXPECT_NEAR(q.y, info->lonDeg, 1e-5);
            EXPECT_FALSE((*two)->queryRect(x - 2, y - 2, x + 3, y + 3, W, H, 1).empty());
            ++found;
        }
    EXPECT_EQ(found, 1);
}

// Both packs' labels are placed in one priority order: the place names the whole city shows
// show across the cut too (placed pack after pack, the west pack's street and fountain names
// kept "Monte-Carlo", east of the cut, off the screen at 1,500 m), and as many labels show.
TEST_F(RegionsGLTest, LabelsOfBothPacksRankAsTheWholeCitysDo) {
    constexpr int LW = 800, LH = 600;
    tools::Headless *h = target(LW, LH);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const auto &[west, east] = halves();
    ASSERT_TRUE(west && east);
    MapOptions opts;
    opts.landmarks.enabled = false; // each pack's own hierarchy: their names differ by design
    auto one = MapRenderer::create(whole, opts);
    auto two = MapRenderer::create(west, opts);
    ASSERT_TRUE(one && two);
    ASSERT_TRUE((*two)->addPack(east));
    int places = 0;
    for (double d : {700.0, 1500.0, 3000.0}) {
        std::multiset<std::string> shown[2];
        std::size_t count[2]{};
        for (int k = 0; k < 2; ++k) {
            MapRenderer &m = k == 0 ? **one : **two;
            m.setCamera(at(k == 0 ? whole->manifest() : west->manifest(), o.latDeg, o.lonDeg, d));
            h->context.bindTarget();
            loamap::testing::inspect(m).renderSettled(LW, LH);
            const auto drawn = loamap::testing::inspect(m).drawnLabels();
            count[k] = drawn.size();
            for (const auto &l : drawn)
                if (l.kind == pack::LabelKind::Place) shown[k].insert(l.text);
        }
        EXPECT_EQ(shown[0], shown[1]) << d << " m";
        EXPECT_NEAR(double(count[1]), double(count[0]), 0.1 * double(count[0])) << d << " m";
        places += int(shown[0].size());
    }
    EXPECT_GT(places, 0);
}

// The bird's-eye and pedestrian views bend the frame once: the east pack is bent with the first
// pack's bend (its arc over both packs' data), carried into its frame, and the gestures' probe
// projects with that bend.
TEST_F(RegionsGLTest, OneBendForTheFrameInThePedestrianView) {
    tools::Headless *h = target(W, H);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const auto &[west, east] = halves();
    ASSERT_TRUE(west && east);
    auto [one, two] = wholeAndHalves();
    ASSERT_TRUE(one && two);
    MapOptions opts = one->options();
    one->setCamera(at(whole->manifest(), o.latDeg, o.lonDeg, 500.0));
    two->setCamera(at(west->manifest(), o.latDeg, o.lonDeg, 500.0));
    MapOptions ped = opts;
    ped.view.mode = ViewMode::Pedestrian;
    ped.view.transitionSeconds = 0.0;
    ASSERT_TRUE(one->setOptions(ped) && two->setOptions(ped));
    std::vector<std::uint8_t> shots[2];
    for (int k = 0; k < 2; ++k) { // a low camera, as the view is for
        MapRenderer &m = k == 0 ? *one : *two;
        Camera low = m.camera();
        low = Camera::lookAt(low.targetEnu, 400.0, 12.0, 330.0);
        m.setCamera(low);
        h->context.bindTarget();
        loamap::testing::inspect(m).renderSettled(W, H);
        shots[k] = h->context.readRgba();
    }
    EXPECT_LT(shareDiffering(shots[0], shots[1]), 0.04) << "pedestrian view";
    test::saveOutput("regions_two_pedestrian", {W, H, shots[1]});
    // The east pack is bent with the frame's bend (the arc spans both packs' data): a
    // point far ahead is drawn where the first pack's bend puts it, within 0.5 m.
    const auto insp = loamap::testing::inspect(*two);
    const pack::Manifest &wm = west->manifest(), &em = east->manifest();
    for (const glm::dvec2 far : {glm::dvec2(-300.0, 900.0), glm::dvec2(400.0, 1200.0)}) {
        const glm::dvec3 drawn = bendPoint(insp.currentBend(0), glm::dvec3(far, 0.0));
        const glm::dvec3 inEast =
            bendPoint(insp.currentBend(1), glm::dvec3(carried(wm, em, far), 0.0));
        const glm::dvec3 back(carried(em, wm, glm::dvec2(inEast)), inEast.z);
        EXPECT_LT(glm::distance(drawn, back), 0.5) << far.x << "," << far.y;
        // The gestures' probe projects as the frame draws.
        const Camera &cam = two->camera();
        const glm::dvec3 probe = two->viewProbe().toScreen(cam, glm::dvec3(far, 0.0), {W, H});
        EXPECT_LT(glm::distance(glm::dvec2(probe), glm::dvec2(cam.projectToPixel(drawn, W, H))),
                  0.5);
    }
}

// Low over the city the land beyond the extents fills the band below the horizon. The two
// packs draw it as the whole city's pack does, fading from the box around both extents: each
// pack's own, fading from its own box, stepped where they crossed beyond the cut.
TEST_F(RegionsGLTest, TheLandBeyondFadesAsTheWholeCitysAcrossTheCut) {
    constexpr int BW = 640, BH = 480;
    tools::Headless *h = target(BW, BH);
    const auto &whole = test::monaco();
    const pack::Origin &o = whole->manifest().origin;
    const auto &[west, east] = halves();
    ASSERT_TRUE(west && east);
    auto [one, two] = wholeAndHalves();
    ASSERT_TRUE(one && two);
    for (const double heading : {0.0, 180.0}) {
        std::vector<std::uint8_t> shots[2];
        for (int k = 0; k < 2; ++k) {
            MapRenderer &m = k == 0 ? *one : *two;
            const Camera c =
                at(k == 0 ? whole->manifest() : west->manifest(), o.latDeg, o.lonDeg, 1500.0);
            m.setCamera(Camera::lookAt(c.targetEnu, 1500.0, 12.0, heading));
            h->context.bindTarget();
            loamap::testing::inspect(m).renderSettled(BW, BH);
            shots[k] = h->context.readRgba();
        }
        // The top 40 % of the frame: the sky, the land beyond and the city's far edge. The
        // fade is a few levels per pixel row, a step of it 10 or more summed over the channels.
        // Each pack's own rings differ on 0.9-1.1 % of the band (3.3 % with the sea a box
        // reaching beyond the input put on the land); the joined ring on 0.03-0.2 %.
        int differ = 0;
        const std::size_t band = std::size_t(BW) * std::size_t(BH) * 2 / 5;
        for (std::size_t i = 0; i < band; ++i) {
            const std::size_t p = 4 * i; // rows top-down
            differ += std::abs(shots[0][p] - shots[1][p]) +
                          std::abs(shots[0][p + 1] - shots[1][p + 1]) +
                          std::abs(shots[0][p + 2] - shots[1][p + 2]) >
                      9;
        }
        EXPECT_LT(double(differ) / double(band), 0.005) << "heading " << heading;
        test::saveOutput("regions_two_beyond_" + std::to_string(int(heading)), {BW, BH, shots[1]});
        test::saveOutput("regions_whole_beyond_" + std::to_string(int(heading)),
                         {BW, BH, shots[0]});
    }
}
